# fdcmac sweep plan (docs/sweeps.md): the runs of this sweep in order, written by `fdcmac run`
# and read by `fdcmac merge` to rebuild sweep.csv from the run directories.
format: 1
name: j_panda_cartesian
source: configs/beyond/j_panda_cartesian.yaml
overrides: []
keys: [arm.payload, controller.type, replicate]
runs:
  - {id: "payload=0,type=computed_torque,replicate=0", config_hash: "163733308ed95adc", values: ["0", "computed_torque", "0"]}
  - {id: "payload=0,type=computed_torque,replicate=1", config_hash: "3b750756925468bf", values: ["0", "computed_torque", "1"]}
  - {id: "payload=0,type=computed_torque,replicate=2", config_hash: "cdb95fbefa10fba6", values: ["0", "computed_torque", "2"]}
  - {id: "payload=0,type=forward_cmac,replicate=0", config_hash: "fef4bbc4e7b9fa90", values: ["0", "forward_cmac", "0"]}
  - {id: "payload=0,type=forward_cmac,replicate=1", config_hash: "bcbed59bc88c5e51", values: ["0", "forward_cmac", "1"]}
  - {id: "payload=0,type=forward_cmac,replicate=2", config_hash: "fbb34b60d2be409e", values: ["0", "forward_cmac", "2"]}
  - {id: "payload=0,type=ilc,replicate=0", config_hash: "4dcdb5d470ca10e7", values: ["0", "ilc", "0"]}
  - {id: "payload=0,type=ilc,replicate=1", config_hash: "c69c8b55bc138e18", values: ["0", "ilc", "1"]}
  - {id: "payload=0,type=ilc,replicate=2", config_hash: "4e38a00710c962a9", values: ["0", "ilc", "2"]}
  - {id: "payload=0,type=slotine_li,replicate=0", config_hash: "fa97a77ce5069317", values: ["0", "slotine_li", "0"]}
  - {id: "payload=0,type=slotine_li,replicate=1", config_hash: "db5c3f452ca0421c", values: ["0", "slotine_li", "1"]}
  - {id: "payload=0,type=slotine_li,replicate=2", config_hash: "f375103a1b1e90d5", values: ["0", "slotine_li", "2"]}
  - {id: "payload=1.5,type=computed_torque,replicate=0", config_hash: "4360467e2f16cf10", values: ["1.5", "computed_torque", "0"]}
  - {id: "payload=1.5,type=computed_torque,replicate=1", config_hash: "2214a174691810a3", values: ["1.5", "computed_torque", "1"]}
  - {id: "payload=1.5,type=computed_torque,replicate=2", config_hash: "786f502c05d295a2", values: ["1.5", "computed_torque", "2"]}
  - {id: "payload=1.5,type=forward_cmac,replicate=0", config_hash: "84f4c64e90ed9c48", values: ["1.5", "forward_cmac", "0"]}
  - {id: "payload=1.5,type=forward_cmac,replicate=1", config_hash: "341aa736f2903a99", values: ["1.5", "forward_cmac", "1"]}
  - {id: "payload=1.5,type=forward_cmac,replicate=2", config_hash: "811d4e972a1ff0a6", values: ["1.5", "forward_cmac", "2"]}
  - {id: "payload=1.5,type=ilc,replicate=0", config_hash: "a04cc5b0925fddd3", values: ["1.5", "ilc", "0"]}
  - {id: "payload=1.5,type=ilc,replicate=1", config_hash: "c13ed1101cf92a34", values: ["1.5", "ilc", "1"]}
  - {id: "payload=1.5,type=ilc,replicate=2", config_hash: "d7b1c0e1511dc15d", values: ["1.5", "ilc", "2"]}
  - {id: "payload=1.5,type=slotine_li,replicate=0", config_hash: "5ed3d746469f4d1b", values: ["1.5", "slotine_li", "0"]}
  - {id: "payload=1.5,type=slotine_li,replicate=1", config_hash: "0893ad25df825c50", values: ["1.5", "slotine_li", "1"]}
  - {id: "payload=1.5,type=slotine_li,replicate=2", config_hash: "e90b0d6c60f8a631", values: ["1.5", "slotine_li", "2"]}
  - {id: "payload=3,type=computed_torque,replicate=0", config_hash: "d0f3ee499781495e", values: ["3", "computed_torque", "0"]}
  - {id: "payload=3,type=computed_torque,replicate=1", config_hash: "02e9502bda878639", values: ["3", "computed_torque", "1"]}
  - {id: "payload=3,type=computed_torque,replicate=2", config_hash: "70835841b69cfa94", values: ["3", "computed_torque", "2"]}
  - {id: "payload=3,type=forward_cmac,replicate=0", config_hash: "1ab761826405bc60", values: ["3", "forward_cmac", "0"]}
  - {id: "payload=3,type=forward_cmac,replicate=1", config_hash: "51d86461e2eaf8a1", values: ["3", "forward_cmac", "1"]}
  - {id: "payload=3,type=forward_cmac,replicate=2", config_hash: "394b3131ca8fa94e", values: ["3", "forward_cmac", "2"]}
  - {id: "payload=3,type=ilc,replicate=0", config_hash: "45f0e674d0827771", values: ["3", "ilc", "0"]}
  - {id: "payload=3,type=ilc,replicate=1", config_hash: "ba500b36d94f2cd2", values: ["3", "ilc", "1"]}
  - {id: "payload=3,type=ilc,replicate=2", config_hash: "bd17685c24b4540f", values: ["3", "ilc", "2"]}
  - {id: "payload=3,type=slotine_li,replicate=0", config_hash: "baf20a7a5db5d86b", values: ["3", "slotine_li", "0"]}
  - {id: "payload=3,type=slotine_li,replicate=1", config_hash: "35f46db2a287ca30", values: ["3", "slotine_li", "1"]}
  - {id: "payload=3,type=slotine_li,replicate=2", config_hash: "3a87b1ffa36dd551", values: ["3", "slotine_li", "2"]}
