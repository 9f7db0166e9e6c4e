# fdcmac sweep plan (docs/sweeps.md): the runs of this sweep in order, written by `fdcmac run`
# and read by `fdcmac merge` to rebuild sweep.csv from the run directories.
format: 1
name: d_gravity
source: configs/beyond/d_gravity.yaml
overrides: []
keys: [plant.gravity, controller.type, controller.gain, controller.cmac_f.e_modification]
runs:
  - {id: "gravity=0,type=forward_cmac,gain=0.5,e_modification=0", config_hash: "f3e134f5b6e58db0", values: ["0", "forward_cmac", "0.5", "0"]}
  - {id: "gravity=0,type=forward_cmac,gain=5,e_modification=0", config_hash: "6e2f10b17f4b9378", values: ["0", "forward_cmac", "5", "0"]}
  - {id: "gravity=0,type=forward_cmac,gain=0.5,e_modification=1", config_hash: "0b0b0503c9e1104e", values: ["0", "forward_cmac", "0.5", "1"]}
  - {id: "gravity=0,type=computed_torque,gain=0.5,e_modification=0", config_hash: "a71c2da8027a6d6c", values: ["0", "computed_torque", "0.5", "0"]}
  - {id: "gravity=0,type=computed_torque,gain=5,e_modification=0", config_hash: "f63a02bdf53f1bb8", values: ["0", "computed_torque", "5", "0"]}
  - {id: "gravity=0,type=slotine_li,gain=0.5,e_modification=0", config_hash: "1509fe596a9fca54", values: ["0", "slotine_li", "0.5", "0"]}
  - {id: "gravity=0.1,type=forward_cmac,gain=0.5,e_modification=0", config_hash: "26b3112a0d9818b5", values: ["0.1", "forward_cmac", "0.5", "0"]}
  - {id: "gravity=0.1,type=forward_cmac,gain=5,e_modification=0", config_hash: "6fa5018b19246e41", values: ["0.1", "forward_cmac", "5", "0"]}
  - {id: "gravity=0.1,type=forward_cmac,gain=0.5,e_modification=1", config_hash: "0de84457afcdd183", values: ["0.1", "forward_cmac", "0.5", "1"]}
  - {id: "gravity=0.1,type=computed_torque,gain=0.5,e_modification=0", config_hash: "082625c42428cb01", values: ["0.1", "computed_torque", "0.5", "0"]}
  - {id: "gravity=0.1,type=computed_torque,gain=5,e_modification=0", config_hash: "ab06461ee852c1ad", values: ["0.1", "computed_torque", "5", "0"]}
  - {id: "gravity=0.1,type=slotine_li,gain=0.5,e_modification=0", config_hash: "daeb56da484d6955", values: ["0.1", "slotine_li", "0.5", "0"]}
  - {id: "gravity=0.3,type=forward_cmac,gain=0.5,e_modification=0", config_hash: "f069ce524265dc41", values: ["0.3", "forward_cmac", "0.5", "0"]}
  - {id: "gravity=0.3,type=forward_cmac,gain=5,e_modification=0", config_hash: "ed9a699cf4ea5f4d", values: ["0.3", "forward_cmac", "5", "0"]}
  - {id: "gravity=0.3,type=forward_cmac,gain=0.5,e_modification=1", config_hash: "b97df1dbdcc74297", values: ["0.3", "forward_cmac", "0.5", "1"]}
  - {id: "gravity=0.3,type=computed_torque,gain=0.5,e_modification=0", config_hash: "de01e77125017b69", values: ["0.3", "computed_torque", "0.5", "0"]}
  - {id: "gravity=0.3,type=computed_torque,gain=5,e_modification=0", config_hash: "c61a2868d1360f45", values: ["0.3", "computed_torque", "5", "0"]}
  - {id: "gravity=0.3,type=slotine_li,gain=0.5,e_modification=0", config_hash: "11f1d68b00e4178d", values: ["0.3", "slotine_li", "0.5", "0"]}
  - {id: "gravity=1,type=forward_cmac,gain=0.5,e_modification=0", config_hash: "def5963de19392d9", values: ["1", "forward_cmac", "0.5", "0"]}
  - {id: "gravity=1,type=forward_cmac,gain=5,e_modification=0", config_hash: "5a1977351e87c335", values: ["1", "forward_cmac", "5", "0"]}
  - {id: "gravity=1,type=forward_cmac,gain=0.5,e_modification=1", config_hash: "1447b038b20c53bb", values: ["1", "forward_cmac", "0.5", "1"]}
  - {id: "gravity=1,type=computed_torque,gain=0.5,e_modification=0", config_hash: "b07c4bccc4ce2cd1", values: ["1", "computed_torque", "0.5", "0"]}
  - {id: "gravity=1,type=computed_torque,gain=5,e_modification=0", config_hash: "7a47ec0ab043b05d", values: ["1", "computed_torque", "5", "0"]}
  - {id: "gravity=1,type=slotine_li,gain=0.5,e_modification=0", config_hash: "8f294770ba360fc5", values: ["1", "slotine_li", "0.5", "0"]}
  - {id: "gravity=3,type=forward_cmac,gain=0.5,e_modification=0", config_hash: "d78f75c8de2a99c5", values: ["3", "forward_cmac", "0.5", "0"]}
  - {id: "gravity=3,type=forward_cmac,gain=5,e_modification=0", config_hash: "eacda80af5dac7a1", values: ["3", "forward_cmac", "5", "0"]}
  - {id: "gravity=3,type=forward_cmac,gain=0.5,e_modification=1", config_hash: "be7e7d8c1127091f", values: ["3", "forward_cmac", "0.5", "1"]}
  - {id: "gravity=3,type=computed_torque,gain=0.5,e_modification=0", config_hash: "93fe298fafa93e89", values: ["3", "computed_torque", "0.5", "0"]}
  - {id: "gravity=3,type=computed_torque,gain=5,e_modification=0", config_hash: "65115b3ffe499205", values: ["3", "computed_torque", "5", "0"]}
  - {id: "gravity=3,type=slotine_li,gain=0.5,e_modification=0", config_hash: "75d6e97962262d4d", values: ["3", "slotine_li", "0.5", "0"]}
  - {id: "gravity=9.81,type=forward_cmac,gain=0.5,e_modification=0", config_hash: "30a63f15f0491f7f", values: ["9.81", "forward_cmac", "0.5", "0"]}
  - {id: "gravity=9.81,type=forward_cmac,gain=5,e_modification=0", config_hash: "4702ee130ecd2bef", values: ["9.81", "forward_cmac", "5", "0"]}
  - {id: "gravity=9.81,type=forward_cmac,gain=0.5,e_modification=1", config_hash: "3f2336a562429f1f", values: ["9.81", "forward_cmac", "0.5", "1"]}
  - {id: "gravity=9.81,type=computed_torque,gain=0.5,e_modification=0", config_hash: "240bf6ef51504ba9", values: ["9.81", "computed_torque", "0.5", "0"]}
  - {id: "gravity=9.81,type=computed_torque,gain=5,e_modification=0", config_hash: "cf60e6c48a9cbeb9", values: ["9.81", "computed_torque", "5", "0"]}
  - {id: "gravity=9.81,type=slotine_li,gain=0.5,e_modification=0", config_hash: "9a0e3df7a4366b7f", values: ["9.81", "slotine_li", "0.5", "0"]}
