# fdcmac sweep plan (docs/sweeps.md): the runs of this sweep in order, written by `fdcmac run`
# and read by `fdcmac merge` to rebuild sweep.csv from the run directories.
format: 1
name: a1_friction
source: configs/beyond/a1_friction.yaml
overrides: []
keys: [plant.friction.coulomb, controller.type, controller.gain, controller.cmac_f.e_modification]
runs:
  - {id: "coulomb=0,type=forward_cmac,gain=0.5,e_modification=0", config_hash: "8903c59612dfac19", values: ["0", "forward_cmac", "0.5", "0"]}
  - {id: "coulomb=0,type=forward_cmac,gain=5,e_modification=0", config_hash: "c35a32b9d4340579", values: ["0", "forward_cmac", "5", "0"]}
  - {id: "coulomb=0,type=forward_cmac,gain=0.5,e_modification=1", config_hash: "9567819dd038b123", values: ["0", "forward_cmac", "0.5", "1"]}
  - {id: "coulomb=0,type=computed_torque,gain=0.5,e_modification=0", config_hash: "2f7e086f749725e1", values: ["0", "computed_torque", "0.5", "0"]}
  - {id: "coulomb=0,type=computed_torque,gain=5,e_modification=0", config_hash: "fa201c06b8449fb1", values: ["0", "computed_torque", "5", "0"]}
  - {id: "coulomb=0,type=slotine_li,gain=0.5,e_modification=0", config_hash: "b3914bb7f1d57a1d", values: ["0", "slotine_li", "0.5", "0"]}
  - {id: "coulomb=0.01,type=forward_cmac,gain=0.5,e_modification=0", config_hash: "3423c0b4c121023c", values: ["0.01", "forward_cmac", "0.5", "0"]}
  - {id: "coulomb=0.01,type=forward_cmac,gain=5,e_modification=0", config_hash: "29f418dc997c3bf0", values: ["0.01", "forward_cmac", "5", "0"]}
  - {id: "coulomb=0.01,type=forward_cmac,gain=0.5,e_modification=1", config_hash: "55ac637e97ceb82a", values: ["0.01", "forward_cmac", "0.5", "1"]}
  - {id: "coulomb=0.01,type=computed_torque,gain=0.5,e_modification=0", config_hash: "ac9aa8fb3c948de8", values: ["0.01", "computed_torque", "0.5", "0"]}
  - {id: "coulomb=0.01,type=computed_torque,gain=5,e_modification=0", config_hash: "68e9cc0356161070", values: ["0.01", "computed_torque", "5", "0"]}
  - {id: "coulomb=0.01,type=slotine_li,gain=0.5,e_modification=0", config_hash: "bd4196a1137fe518", values: ["0.01", "slotine_li", "0.5", "0"]}
  - {id: "coulomb=0.02,type=forward_cmac,gain=0.5,e_modification=0", config_hash: "858d382bde90d4d7", values: ["0.02", "forward_cmac", "0.5", "0"]}
  - {id: "coulomb=0.02,type=forward_cmac,gain=5,e_modification=0", config_hash: "755102b7f2bc6e17", values: ["0.02", "forward_cmac", "5", "0"]}
  - {id: "coulomb=0.02,type=forward_cmac,gain=0.5,e_modification=1", config_hash: "30e5db1213370659", values: ["0.02", "forward_cmac", "0.5", "1"]}
  - {id: "coulomb=0.02,type=computed_torque,gain=0.5,e_modification=0", config_hash: "13cbdfec55b5fb83", values: ["0.02", "computed_torque", "0.5", "0"]}
  - {id: "coulomb=0.02,type=computed_torque,gain=5,e_modification=0", config_hash: "b927063df9bc8ef3", values: ["0.02", "computed_torque", "5", "0"]}
  - {id: "coulomb=0.02,type=slotine_li,gain=0.5,e_modification=0", config_hash: "cb3b7fab07b084d7", values: ["0.02", "slotine_li", "0.5", "0"]}
  - {id: "coulomb=0.04,type=forward_cmac,gain=0.5,e_modification=0", config_hash: "9ff2f87867f90251", values: ["0.04", "forward_cmac", "0.5", "0"]}
  - {id: "coulomb=0.04,type=forward_cmac,gain=5,e_modification=0", config_hash: "b5861bee9b83f551", values: ["0.04", "forward_cmac", "5", "0"]}
  - {id: "coulomb=0.04,type=forward_cmac,gain=0.5,e_modification=1", config_hash: "2389170517463b13", values: ["0.04", "forward_cmac", "0.5", "1"]}
  - {id: "coulomb=0.04,type=computed_torque,gain=0.5,e_modification=0", config_hash: "2036cef308e5ea49", values: ["0.04", "computed_torque", "0.5", "0"]}
  - {id: "coulomb=0.04,type=computed_torque,gain=5,e_modification=0", config_hash: "c8f9b3c61b7b4939", values: ["0.04", "computed_torque", "5", "0"]}
  - {id: "coulomb=0.04,type=slotine_li,gain=0.5,e_modification=0", config_hash: "2a1703e19d51bac5", values: ["0.04", "slotine_li", "0.5", "0"]}
  - {id: "coulomb=0.08,type=forward_cmac,gain=0.5,e_modification=0", config_hash: "9a23b210eb11ad65", values: ["0.08", "forward_cmac", "0.5", "0"]}
  - {id: "coulomb=0.08,type=forward_cmac,gain=5,e_modification=0", config_hash: "48bc595261454635", values: ["0.08", "forward_cmac", "5", "0"]}
  - {id: "coulomb=0.08,type=forward_cmac,gain=0.5,e_modification=1", config_hash: "d31d2e542eb6366f", values: ["0.08", "forward_cmac", "0.5", "1"]}
  - {id: "coulomb=0.08,type=computed_torque,gain=0.5,e_modification=0", config_hash: "e70cba9a6e77cfcd", values: ["0.08", "computed_torque", "0.5", "0"]}
  - {id: "coulomb=0.08,type=computed_torque,gain=5,e_modification=0", config_hash: "3546ad4764dde71d", values: ["0.08", "computed_torque", "5", "0"]}
  - {id: "coulomb=0.08,type=slotine_li,gain=0.5,e_modification=0", config_hash: "14daf63e13ada811", values: ["0.08", "slotine_li", "0.5", "0"]}
