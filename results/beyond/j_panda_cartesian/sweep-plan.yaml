# fdcmac sweep plan (docs/sweeps.md): the runs of this sweep in order, written by `fdcmac run`
# and read by `fdcmac merge` to rebuild sweep.csv from the run directories.
format: 1
name: j_panda_cartesian
source: configs/beyond/j_panda_cartesian.yaml
overrides: []
keys: [arm.payload, controller.type, replicate]
runs:
  - {id: "payload=0,type=computed_torque,replicate=0", config_hash: "1fbcafbb008b088b", values: ["0", "computed_torque", "0"]}
  - {id: "payload=0,type=computed_torque,replicate=1", config_hash: "46ee011e7832f2fa", values: ["0", "computed_torque", "1"]}
  - {id: "payload=0,type=computed_torque,replicate=2", config_hash: "5f6d300dcbacefa7", values: ["0", "computed_torque", "2"]}
  - {id: "payload=0,type=forward_cmac,replicate=0", config_hash: "e766951e2cbd49cd", values: ["0", "forward_cmac", "0"]}
  - {id: "payload=0,type=forward_cmac,replicate=1", config_hash: "7f9d439d4789a5ee", values: ["0", "forward_cmac", "1"]}
  - {id: "payload=0,type=forward_cmac,replicate=2", config_hash: "a6b5859a0bec470d", values: ["0", "forward_cmac", "2"]}
  - {id: "payload=0,type=ilc,replicate=0", config_hash: "ca611727a0fc6eb4", values: ["0", "ilc", "0"]}
  - {id: "payload=0,type=ilc,replicate=1", config_hash: "20b20dd42579d0f5", values: ["0", "ilc", "1"]}
  - {id: "payload=0,type=ilc,replicate=2", config_hash: "3f39504ca4b95f78", values: ["0", "ilc", "2"]}
  - {id: "payload=0,type=slotine_li,replicate=0", config_hash: "14fa4071e2496450", values: ["0", "slotine_li", "0"]}
  - {id: "payload=0,type=slotine_li,replicate=1", config_hash: "3407b180483c2f31", values: ["0", "slotine_li", "1"]}
  - {id: "payload=0,type=slotine_li,replicate=2", config_hash: "69977134ef4473b4", values: ["0", "slotine_li", "2"]}
  - {id: "payload=1.5,type=computed_torque,replicate=0", config_hash: "40fde1ac898986d7", values: ["1.5", "computed_torque", "0"]}
  - {id: "payload=1.5,type=computed_torque,replicate=1", config_hash: "d4c0f119603566f6", values: ["1.5", "computed_torque", "1"]}
  - {id: "payload=1.5,type=computed_torque,replicate=2", config_hash: "a72b3cb2442cd8bb", values: ["1.5", "computed_torque", "2"]}
  - {id: "payload=1.5,type=forward_cmac,replicate=0", config_hash: "4ef2d1ac8fe0de2d", values: ["1.5", "forward_cmac", "0"]}
  - {id: "payload=1.5,type=forward_cmac,replicate=1", config_hash: "33bfae44054b16ae", values: ["1.5", "forward_cmac", "1"]}
  - {id: "payload=1.5,type=forward_cmac,replicate=2", config_hash: "f4257ce9965026ad", values: ["1.5", "forward_cmac", "2"]}
  - {id: "payload=1.5,type=ilc,replicate=0", config_hash: "549835de42e8f938", values: ["1.5", "ilc", "0"]}
  - {id: "payload=1.5,type=ilc,replicate=1", config_hash: "127896608b40a569", values: ["1.5", "ilc", "1"]}
  - {id: "payload=1.5,type=ilc,replicate=2", config_hash: "b2cefc50e1b27e14", values: ["1.5", "ilc", "2"]}
  - {id: "payload=1.5,type=slotine_li,replicate=0", config_hash: "81f1c2a7fb2aa90c", values: ["1.5", "slotine_li", "0"]}
  - {id: "payload=1.5,type=slotine_li,replicate=1", config_hash: "c4618e6254c49c8d", values: ["1.5", "slotine_li", "1"]}
  - {id: "payload=1.5,type=slotine_li,replicate=2", config_hash: "ee65dcd355f9ce78", values: ["1.5", "slotine_li", "2"]}
  - {id: "payload=3,type=computed_torque,replicate=0", config_hash: "3ca60368b9b2ad05", values: ["3", "computed_torque", "0"]}
  - {id: "payload=3,type=computed_torque,replicate=1", config_hash: "f20ae645d5bf3e64", values: ["3", "computed_torque", "1"]}
  - {id: "payload=3,type=computed_torque,replicate=2", config_hash: "05338cd3caba461d", values: ["3", "computed_torque", "2"]}
  - {id: "payload=3,type=forward_cmac,replicate=0", config_hash: "c562d130b164ff15", values: ["3", "forward_cmac", "0"]}
  - {id: "payload=3,type=forward_cmac,replicate=1", config_hash: "052c4a338a332a86", values: ["3", "forward_cmac", "1"]}
  - {id: "payload=3,type=forward_cmac,replicate=2", config_hash: "9e5dae2913060045", values: ["3", "forward_cmac", "2"]}
  - {id: "payload=3,type=ilc,replicate=0", config_hash: "4f1a7aa283372d3e", values: ["3", "ilc", "0"]}
  - {id: "payload=3,type=ilc,replicate=1", config_hash: "55586924435e2667", values: ["3", "ilc", "1"]}
  - {id: "payload=3,type=ilc,replicate=2", config_hash: "a55aa7a1252f6ace", values: ["3", "ilc", "2"]}
  - {id: "payload=3,type=slotine_li,replicate=0", config_hash: "49336c3d65d628dc", values: ["3", "slotine_li", "0"]}
  - {id: "payload=3,type=slotine_li,replicate=1", config_hash: "9e3556d9c23a57ed", values: ["3", "slotine_li", "1"]}
  - {id: "payload=3,type=slotine_li,replicate=2", config_hash: "5f456123dd7c5718", values: ["3", "slotine_li", "2"]}
