# fdcmac sweep plan (docs/sweeps.md): the runs of this sweep in order, written by `fdcmac run`
# and read by `fdcmac merge` to rebuild sweep.csv from the run directories.
format: 1
name: ch6_payload
source: configs/thesis/ch6_payload.yaml
overrides: []
keys: [arm.payload, controller.gain, controller.type]
runs:
  - {id: "payload=0,gain=0.5,type=forward_cmac", config_hash: "f4932c0674ffee98", values: ["0", "0.5", "forward_cmac"]}
  - {id: "payload=0,gain=0.5,type=computed_torque", config_hash: "a4f08c67913b09ee", values: ["0", "0.5", "computed_torque"]}
  - {id: "payload=0,gain=1,type=forward_cmac", config_hash: "038577b2c68adc14", values: ["0", "1", "forward_cmac"]}
  - {id: "payload=0,gain=1,type=computed_torque", config_hash: "bbd0761e524f132a", values: ["0", "1", "computed_torque"]}
  - {id: "payload=0,gain=5,type=forward_cmac", config_hash: "fba700f1cb9b084c", values: ["0", "5", "forward_cmac"]}
  - {id: "payload=0,gain=5,type=computed_torque", config_hash: "0673517e1781fd82", values: ["0", "5", "computed_torque"]}
  - {id: "payload=0.25,gain=0.5,type=forward_cmac", config_hash: "d34d85ec7fbd8d6a", values: ["0.25", "0.5", "forward_cmac"]}
  - {id: "payload=0.25,gain=0.5,type=computed_torque", config_hash: "d29ae3eade0af00a", values: ["0.25", "0.5", "computed_torque"]}
  - {id: "payload=0.25,gain=1,type=forward_cmac", config_hash: "e33e01113e287f22", values: ["0.25", "1", "forward_cmac"]}
  - {id: "payload=0.25,gain=1,type=computed_torque", config_hash: "f03caf0f8521028e", values: ["0.25", "1", "computed_torque"]}
  - {id: "payload=0.25,gain=5,type=forward_cmac", config_hash: "741726038625278a", values: ["0.25", "5", "forward_cmac"]}
  - {id: "payload=0.25,gain=5,type=computed_torque", config_hash: "61644b16811fcb5e", values: ["0.25", "5", "computed_torque"]}
  - {id: "payload=0.5,gain=0.5,type=forward_cmac", config_hash: "ca3add9b37b45142", values: ["0.5", "0.5", "forward_cmac"]}
  - {id: "payload=0.5,gain=0.5,type=computed_torque", config_hash: "3d921d6d75b31a1a", values: ["0.5", "0.5", "computed_torque"]}
  - {id: "payload=0.5,gain=1,type=forward_cmac", config_hash: "ff96b1d42a1859da", values: ["0.5", "1", "forward_cmac"]}
  - {id: "payload=0.5,gain=1,type=computed_torque", config_hash: "bc948c9b318a787e", values: ["0.5", "1", "computed_torque"]}
  - {id: "payload=0.5,gain=5,type=forward_cmac", config_hash: "bbbfbae1ac3cb03a", values: ["0.5", "5", "forward_cmac"]}
  - {id: "payload=0.5,gain=5,type=computed_torque", config_hash: "edc299d11816b016", values: ["0.5", "5", "computed_torque"]}
  - {id: "payload=0.75,gain=0.5,type=forward_cmac", config_hash: "3abae6649addd05e", values: ["0.75", "0.5", "forward_cmac"]}
  - {id: "payload=0.75,gain=0.5,type=computed_torque", config_hash: "bdb11b36bb18e0c4", values: ["0.75", "0.5", "computed_torque"]}
  - {id: "payload=0.75,gain=1,type=forward_cmac", config_hash: "add58517e58b7cfa", values: ["0.75", "1", "forward_cmac"]}
  - {id: "payload=0.75,gain=1,type=computed_torque", config_hash: "1b9b71c2a4883fb8", values: ["0.75", "1", "computed_torque"]}
  - {id: "payload=0.75,gain=5,type=forward_cmac", config_hash: "f9f0a24adb27f18a", values: ["0.75", "5", "forward_cmac"]}
  - {id: "payload=0.75,gain=5,type=computed_torque", config_hash: "7fad2638f396d120", values: ["0.75", "5", "computed_torque"]}
  - {id: "payload=1,gain=0.5,type=forward_cmac", config_hash: "c8417cd6ef80aede", values: ["1", "0.5", "forward_cmac"]}
  - {id: "payload=1,gain=0.5,type=computed_torque", config_hash: "c725d42cea14b0fe", values: ["1", "0.5", "computed_torque"]}
  - {id: "payload=1,gain=1,type=forward_cmac", config_hash: "3071657f2ebaa0be", values: ["1", "1", "forward_cmac"]}
  - {id: "payload=1,gain=1,type=computed_torque", config_hash: "e356730079f00e9a", values: ["1", "1", "computed_torque"]}
  - {id: "payload=1,gain=5,type=forward_cmac", config_hash: "37b9c4777063cc26", values: ["1", "5", "forward_cmac"]}
  - {id: "payload=1,gain=5,type=computed_torque", config_hash: "250fef0837de544a", values: ["1", "5", "computed_torque"]}
  - {id: "payload=1.25,gain=0.5,type=forward_cmac", config_hash: "4142405b88433b56", values: ["1.25", "0.5", "forward_cmac"]}
  - {id: "payload=1.25,gain=0.5,type=computed_torque", config_hash: "5022082b3b66faec", values: ["1.25", "0.5", "computed_torque"]}
  - {id: "payload=1.25,gain=1,type=forward_cmac", config_hash: "e9c672912b5d6cd2", values: ["1.25", "1", "forward_cmac"]}
  - {id: "payload=1.25,gain=1,type=computed_torque", config_hash: "6fadcfc3decb6cc8", values: ["1.25", "1", "computed_torque"]}
  - {id: "payload=1.25,gain=5,type=forward_cmac", config_hash: "b6a75042617d53ba", values: ["1.25", "5", "forward_cmac"]}
  - {id: "payload=1.25,gain=5,type=computed_torque", config_hash: "9c63c14baebd62c8", values: ["1.25", "5", "computed_torque"]}
  - {id: "payload=1.5,gain=0.5,type=forward_cmac", config_hash: "5840d999afd7fa3c", values: ["1.5", "0.5", "forward_cmac"]}
  - {id: "payload=1.5,gain=0.5,type=computed_torque", config_hash: "1a990bdce51617d6", values: ["1.5", "0.5", "computed_torque"]}
  - {id: "payload=1.5,gain=1,type=forward_cmac", config_hash: "960189619e9c9620", values: ["1.5", "1", "forward_cmac"]}
  - {id: "payload=1.5,gain=1,type=computed_torque", config_hash: "fd1a60a2e28bd922", values: ["1.5", "1", "computed_torque"]}
  - {id: "payload=1.5,gain=5,type=forward_cmac", config_hash: "3ed700f583c66120", values: ["1.5", "5", "forward_cmac"]}
  - {id: "payload=1.5,gain=5,type=computed_torque", config_hash: "f24cb9855339feda", values: ["1.5", "5", "computed_torque"]}
  - {id: "payload=1.75,gain=0.5,type=forward_cmac", config_hash: "c9a43e2cd342485a", values: ["1.75", "0.5", "forward_cmac"]}
  - {id: "payload=1.75,gain=0.5,type=computed_torque", config_hash: "cde4e6a5b6170ad2", values: ["1.75", "0.5", "computed_torque"]}
  - {id: "payload=1.75,gain=1,type=forward_cmac", config_hash: "8116c877d85c941a", values: ["1.75", "1", "forward_cmac"]}
  - {id: "payload=1.75,gain=1,type=computed_torque", config_hash: "b5543593fd10c68e", values: ["1.75", "1", "computed_torque"]}
  - {id: "payload=1.75,gain=5,type=forward_cmac", config_hash: "c706974e23a1132a", values: ["1.75", "5", "forward_cmac"]}
  - {id: "payload=1.75,gain=5,type=computed_torque", config_hash: "1c52baea8bed9d46", values: ["1.75", "5", "computed_torque"]}
  - {id: "payload=2,gain=0.5,type=forward_cmac", config_hash: "8f6e33cc767571e0", values: ["2", "0.5", "forward_cmac"]}
  - {id: "payload=2,gain=0.5,type=computed_torque", config_hash: "e181b70890d0d3da", values: ["2", "0.5", "computed_torque"]}
  - {id: "payload=2,gain=1,type=forward_cmac", config_hash: "55490b98a8af34e4", values: ["2", "1", "forward_cmac"]}
  - {id: "payload=2,gain=1,type=computed_torque", config_hash: "d15f208e6f2e2dc6", values: ["2", "1", "computed_torque"]}
  - {id: "payload=2,gain=5,type=forward_cmac", config_hash: "aee07a4275cfd624", values: ["2", "5", "forward_cmac"]}
  - {id: "payload=2,gain=5,type=computed_torque", config_hash: "190c284f009a0aee", values: ["2", "5", "computed_torque"]}
