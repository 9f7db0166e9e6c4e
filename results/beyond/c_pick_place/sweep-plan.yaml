# fdcmac sweep plan (docs/sweeps.md): the runs of this sweep in order, written by `fdcmac run`
# and read by `fdcmac merge` to rebuild sweep.csv from the run directories.
format: 1
name: c_pick_place
source: configs/beyond/c_pick_place.yaml
overrides: []
keys: [plant.payload_schedule.mass, controller.type, controller.gain, controller.cmac_f.e_modification]
runs:
  - {id: "mass=0,type=forward_cmac,gain=0.5,e_modification=0", config_hash: "88d251039039ce2f", values: ["0", "forward_cmac", "0.5", "0"]}
  - {id: "mass=0,type=forward_cmac,gain=5,e_modification=0", config_hash: "ad6dfb3dddbbc313", values: ["0", "forward_cmac", "5", "0"]}
  - {id: "mass=0,type=forward_cmac,gain=0.5,e_modification=1", config_hash: "d57937021ca7a6bd", values: ["0", "forward_cmac", "0.5", "1"]}
  - {id: "mass=0,type=computed_torque,gain=0.5,e_modification=0", config_hash: "13c57bc9abc9ff49", values: ["0", "computed_torque", "0.5", "0"]}
  - {id: "mass=0,type=computed_torque,gain=5,e_modification=0", config_hash: "3ac5fa088e0f147d", values: ["0", "computed_torque", "5", "0"]}
  - {id: "mass=0,type=slotine_li,gain=0.5,e_modification=0", config_hash: "7ab632390c817d0b", values: ["0", "slotine_li", "0.5", "0"]}
  - {id: "mass=0.5,type=forward_cmac,gain=0.5,e_modification=0", config_hash: "d344d29c9f9d85c2", values: ["0.5", "forward_cmac", "0.5", "0"]}
  - {id: "mass=0.5,type=forward_cmac,gain=5,e_modification=0", config_hash: "c46b8eb0010645b6", values: ["0.5", "forward_cmac", "5", "0"]}
  - {id: "mass=0.5,type=forward_cmac,gain=0.5,e_modification=1", config_hash: "0bc04c1a61eac28c", values: ["0.5", "forward_cmac", "0.5", "1"]}
  - {id: "mass=0.5,type=computed_torque,gain=0.5,e_modification=0", config_hash: "a691e1b40cb5b9c0", values: ["0.5", "computed_torque", "0.5", "0"]}
  - {id: "mass=0.5,type=computed_torque,gain=5,e_modification=0", config_hash: "65d657e6fb4279e8", values: ["0.5", "computed_torque", "5", "0"]}
  - {id: "mass=0.5,type=slotine_li,gain=0.5,e_modification=0", config_hash: "3894bc3df3fa92de", values: ["0.5", "slotine_li", "0.5", "0"]}
  - {id: "mass=1,type=forward_cmac,gain=0.5,e_modification=0", config_hash: "e08f60c8bd2d772e", values: ["1", "forward_cmac", "0.5", "0"]}
  - {id: "mass=1,type=forward_cmac,gain=5,e_modification=0", config_hash: "c2501a54cd94edf2", values: ["1", "forward_cmac", "5", "0"]}
  - {id: "mass=1,type=forward_cmac,gain=0.5,e_modification=1", config_hash: "7d8119a5d9d33ecc", values: ["1", "forward_cmac", "0.5", "1"]}
  - {id: "mass=1,type=computed_torque,gain=0.5,e_modification=0", config_hash: "750dc401625f4198", values: ["1", "computed_torque", "0.5", "0"]}
  - {id: "mass=1,type=computed_torque,gain=5,e_modification=0", config_hash: "01ec0e0c1d826b60", values: ["1", "computed_torque", "5", "0"]}
  - {id: "mass=1,type=slotine_li,gain=0.5,e_modification=0", config_hash: "d717bbfb8e2c5e8e", values: ["1", "slotine_li", "0.5", "0"]}
  - {id: "mass=1.5,type=forward_cmac,gain=0.5,e_modification=0", config_hash: "c6ed4bb023d4574e", values: ["1.5", "forward_cmac", "0.5", "0"]}
  - {id: "mass=1.5,type=forward_cmac,gain=5,e_modification=0", config_hash: "7a39eb7d9a2ed8b2", values: ["1.5", "forward_cmac", "5", "0"]}
  - {id: "mass=1.5,type=forward_cmac,gain=0.5,e_modification=1", config_hash: "5a7a72391d323988", values: ["1.5", "forward_cmac", "0.5", "1"]}
  - {id: "mass=1.5,type=computed_torque,gain=0.5,e_modification=0", config_hash: "1edb3d9fcd9696a6", values: ["1.5", "computed_torque", "0.5", "0"]}
  - {id: "mass=1.5,type=computed_torque,gain=5,e_modification=0", config_hash: "87b624c51df7ba0e", values: ["1.5", "computed_torque", "5", "0"]}
  - {id: "mass=1.5,type=slotine_li,gain=0.5,e_modification=0", config_hash: "0020724c0d546322", values: ["1.5", "slotine_li", "0.5", "0"]}
  - {id: "mass=2,type=forward_cmac,gain=0.5,e_modification=0", config_hash: "6dc6e2085f68892e", values: ["2", "forward_cmac", "0.5", "0"]}
  - {id: "mass=2,type=forward_cmac,gain=5,e_modification=0", config_hash: "31f01ec1d0527582", values: ["2", "forward_cmac", "5", "0"]}
  - {id: "mass=2,type=forward_cmac,gain=0.5,e_modification=1", config_hash: "657b8e79971515d4", values: ["2", "forward_cmac", "0.5", "1"]}
  - {id: "mass=2,type=computed_torque,gain=0.5,e_modification=0", config_hash: "710d470a644eb8d6", values: ["2", "computed_torque", "0.5", "0"]}
  - {id: "mass=2,type=computed_torque,gain=5,e_modification=0", config_hash: "b5c8d15adefa9b6e", values: ["2", "computed_torque", "5", "0"]}
  - {id: "mass=2,type=slotine_li,gain=0.5,e_modification=0", config_hash: "979f8b6d2ae35ce2", values: ["2", "slotine_li", "0.5", "0"]}
