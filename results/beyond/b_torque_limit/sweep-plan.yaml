# fdcmac sweep plan (docs/sweeps.md): the runs of this sweep in order, written by `fdcmac run`
# and read by `fdcmac merge` to rebuild sweep.csv from the run directories.
format: 1
name: b_torque_limit
source: configs/beyond/b_torque_limit.yaml
overrides: []
keys: [plant.torque_limit, controller.type, controller.gain, controller.cmac_f.e_modification]
runs:
  - {id: "torque_limit=0.13,type=forward_cmac,gain=0.5,e_modification=0", config_hash: "0ea072900bec398a", values: ["0.13", "forward_cmac", "0.5", "0"]}
  - {id: "torque_limit=0.13,type=forward_cmac,gain=5,e_modification=0", config_hash: "f28185d80b8cdcea", values: ["0.13", "forward_cmac", "5", "0"]}
  - {id: "torque_limit=0.13,type=forward_cmac,gain=0.5,e_modification=1", config_hash: "2440cefb453d8be2", values: ["0.13", "forward_cmac", "0.5", "1"]}
  - {id: "torque_limit=0.13,type=computed_torque,gain=0.5,e_modification=0", config_hash: "6fca96f596c4fdca", values: ["0.13", "computed_torque", "0.5", "0"]}
  - {id: "torque_limit=0.13,type=computed_torque,gain=5,e_modification=0", config_hash: "265a1c4563073fbe", values: ["0.13", "computed_torque", "5", "0"]}
  - {id: "torque_limit=0.13,type=slotine_li,gain=0.5,e_modification=0", config_hash: "feffa151c52f42c2", values: ["0.13", "slotine_li", "0.5", "0"]}
  - {id: "torque_limit=0.12,type=forward_cmac,gain=0.5,e_modification=0", config_hash: "8b787067571de271", values: ["0.12", "forward_cmac", "0.5", "0"]}
  - {id: "torque_limit=0.12,type=forward_cmac,gain=5,e_modification=0", config_hash: "d6d55c1cb7c74889", values: ["0.12", "forward_cmac", "5", "0"]}
  - {id: "torque_limit=0.12,type=forward_cmac,gain=0.5,e_modification=1", config_hash: "9e0ab4292b34f2c1", values: ["0.12", "forward_cmac", "0.5", "1"]}
  - {id: "torque_limit=0.12,type=computed_torque,gain=0.5,e_modification=0", config_hash: "e9a9f7a66e2a2131", values: ["0.12", "computed_torque", "0.5", "0"]}
  - {id: "torque_limit=0.12,type=computed_torque,gain=5,e_modification=0", config_hash: "caae0e3d115e0d39", values: ["0.12", "computed_torque", "5", "0"]}
  - {id: "torque_limit=0.12,type=slotine_li,gain=0.5,e_modification=0", config_hash: "1996d0a2565caf6d", values: ["0.12", "slotine_li", "0.5", "0"]}
  - {id: "torque_limit=0.11,type=forward_cmac,gain=0.5,e_modification=0", config_hash: "e9e4cb86ed2d0cf0", values: ["0.11", "forward_cmac", "0.5", "0"]}
  - {id: "torque_limit=0.11,type=forward_cmac,gain=5,e_modification=0", config_hash: "ef4af1c0eca9f6c0", values: ["0.11", "forward_cmac", "5", "0"]}
  - {id: "torque_limit=0.11,type=forward_cmac,gain=0.5,e_modification=1", config_hash: "b5adf26356f444e0", values: ["0.11", "forward_cmac", "0.5", "1"]}
  - {id: "torque_limit=0.11,type=computed_torque,gain=0.5,e_modification=0", config_hash: "5536f533d6a95064", values: ["0.11", "computed_torque", "0.5", "0"]}
  - {id: "torque_limit=0.11,type=computed_torque,gain=5,e_modification=0", config_hash: "7d9287bf833a4638", values: ["0.11", "computed_torque", "5", "0"]}
  - {id: "torque_limit=0.11,type=slotine_li,gain=0.5,e_modification=0", config_hash: "f68bee77d394124c", values: ["0.11", "slotine_li", "0.5", "0"]}
  - {id: "torque_limit=0.1,type=forward_cmac,gain=0.5,e_modification=0", config_hash: "7253f19dd747ac5b", values: ["0.1", "forward_cmac", "0.5", "0"]}
  - {id: "torque_limit=0.1,type=forward_cmac,gain=5,e_modification=0", config_hash: "c1db32f99887357f", values: ["0.1", "forward_cmac", "5", "0"]}
  - {id: "torque_limit=0.1,type=forward_cmac,gain=0.5,e_modification=1", config_hash: "30d9e3a1af26e223", values: ["0.1", "forward_cmac", "0.5", "1"]}
  - {id: "torque_limit=0.1,type=computed_torque,gain=0.5,e_modification=0", config_hash: "3d920b2af857ceff", values: ["0.1", "computed_torque", "0.5", "0"]}
  - {id: "torque_limit=0.1,type=computed_torque,gain=5,e_modification=0", config_hash: "878564bbe034d4a3", values: ["0.1", "computed_torque", "5", "0"]}
  - {id: "torque_limit=0.1,type=slotine_li,gain=0.5,e_modification=0", config_hash: "fd0cb0ce13159a0b", values: ["0.1", "slotine_li", "0.5", "0"]}
  - {id: "torque_limit=0.08,type=forward_cmac,gain=0.5,e_modification=0", config_hash: "608c973f2bc46c6a", values: ["0.08", "forward_cmac", "0.5", "0"]}
  - {id: "torque_limit=0.08,type=forward_cmac,gain=5,e_modification=0", config_hash: "60e150dc8f703342", values: ["0.08", "forward_cmac", "5", "0"]}
  - {id: "torque_limit=0.08,type=forward_cmac,gain=0.5,e_modification=1", config_hash: "77fdd5c370d7d94a", values: ["0.08", "forward_cmac", "0.5", "1"]}
  - {id: "torque_limit=0.08,type=computed_torque,gain=0.5,e_modification=0", config_hash: "de7a724ace57dbba", values: ["0.08", "computed_torque", "0.5", "0"]}
  - {id: "torque_limit=0.08,type=computed_torque,gain=5,e_modification=0", config_hash: "dd8387e18147a7b6", values: ["0.08", "computed_torque", "5", "0"]}
  - {id: "torque_limit=0.08,type=slotine_li,gain=0.5,e_modification=0", config_hash: "8d4e350e31940e7a", values: ["0.08", "slotine_li", "0.5", "0"]}
  - {id: "torque_limit=0.06,type=forward_cmac,gain=0.5,e_modification=0", config_hash: "3829906faebaeea0", values: ["0.06", "forward_cmac", "0.5", "0"]}
  - {id: "torque_limit=0.06,type=forward_cmac,gain=5,e_modification=0", config_hash: "1e98f9df46bb9b58", values: ["0.06", "forward_cmac", "5", "0"]}
  - {id: "torque_limit=0.06,type=forward_cmac,gain=0.5,e_modification=1", config_hash: "3fcc7d42a14e8198", values: ["0.06", "forward_cmac", "0.5", "1"]}
  - {id: "torque_limit=0.06,type=computed_torque,gain=0.5,e_modification=0", config_hash: "80c80c8dd30b5e54", values: ["0.06", "computed_torque", "0.5", "0"]}
  - {id: "torque_limit=0.06,type=computed_torque,gain=5,e_modification=0", config_hash: "966b35e0be37e4e0", values: ["0.06", "computed_torque", "5", "0"]}
  - {id: "torque_limit=0.06,type=slotine_li,gain=0.5,e_modification=0", config_hash: "ccb9988e84ab3c14", values: ["0.06", "slotine_li", "0.5", "0"]}
