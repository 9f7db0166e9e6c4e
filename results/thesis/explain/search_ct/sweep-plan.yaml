# fdcmac sweep plan (docs/sweeps.md): the runs of this sweep in order, written by `fdcmac run`
# and read by `fdcmac merge` to rebuild sweep.csv from the run directories.
format: 1
name: search_ct
source: configs/thesis/explain/search_ct.yaml
overrides: []
keys: [controller.gain, controller.feedforward, arm.payload, sim.control_period]
runs:
  - {id: "gain=0.5,feedforward=true,payload=0,control_period=0.001", config_hash: "305ec60df7eee45d", values: ["0.5", "true", "0", "0.001"]}
  - {id: "gain=0.5,feedforward=true,payload=0,control_period=0.01", config_hash: "55db39d77af17de7", values: ["0.5", "true", "0", "0.01"]}
  - {id: "gain=0.5,feedforward=true,payload=0,control_period=0.05", config_hash: "873529126bab9eb7", values: ["0.5", "true", "0", "0.05"]}
  - {id: "gain=0.5,feedforward=true,payload=0.5,control_period=0.001", config_hash: "fd4c6ce8831f27d7", values: ["0.5", "true", "0.5", "0.001"]}
  - {id: "gain=0.5,feedforward=true,payload=0.5,control_period=0.01", config_hash: "1a7ab6dfa048d39b", values: ["0.5", "true", "0.5", "0.01"]}
  - {id: "gain=0.5,feedforward=true,payload=0.5,control_period=0.05", config_hash: "da922408b982c6ab", values: ["0.5", "true", "0.5", "0.05"]}
  - {id: "gain=0.5,feedforward=true,payload=1,control_period=0.001", config_hash: "4f8d4fbb2d1e77a7", values: ["0.5", "true", "1", "0.001"]}
  - {id: "gain=0.5,feedforward=true,payload=1,control_period=0.01", config_hash: "98df3a6970b4303f", values: ["0.5", "true", "1", "0.01"]}
  - {id: "gain=0.5,feedforward=true,payload=1,control_period=0.05", config_hash: "b4364198dfc0743f", values: ["0.5", "true", "1", "0.05"]}
  - {id: "gain=0.5,feedforward=false,payload=0,control_period=0.001", config_hash: "e3004b2f9284e137", values: ["0.5", "false", "0", "0.001"]}
  - {id: "gain=0.5,feedforward=false,payload=0,control_period=0.01", config_hash: "279d7af90ca65209", values: ["0.5", "false", "0", "0.01"]}
  - {id: "gain=0.5,feedforward=false,payload=0,control_period=0.05", config_hash: "7f053b190649e369", values: ["0.5", "false", "0", "0.05"]}
  - {id: "gain=0.5,feedforward=false,payload=0.5,control_period=0.001", config_hash: "a12f01880b1181f1", values: ["0.5", "false", "0.5", "0.001"]}
  - {id: "gain=0.5,feedforward=false,payload=0.5,control_period=0.01", config_hash: "b6623ffa37a36365", values: ["0.5", "false", "0.5", "0.01"]}
  - {id: "gain=0.5,feedforward=false,payload=0.5,control_period=0.05", config_hash: "4d9504c029c35eed", values: ["0.5", "false", "0.5", "0.05"]}
  - {id: "gain=0.5,feedforward=false,payload=1,control_period=0.001", config_hash: "52a508185b81d835", values: ["0.5", "false", "1", "0.001"]}
  - {id: "gain=0.5,feedforward=false,payload=1,control_period=0.01", config_hash: "f86af54d314927a1", values: ["0.5", "false", "1", "0.01"]}
  - {id: "gain=0.5,feedforward=false,payload=1,control_period=0.05", config_hash: "dfed0a6e062f4e31", values: ["0.5", "false", "1", "0.05"]}
  - {id: "gain=5,feedforward=true,payload=0,control_period=0.001", config_hash: "6316359e7ac0e691", values: ["5", "true", "0", "0.001"]}
  - {id: "gain=5,feedforward=true,payload=0,control_period=0.01", config_hash: "8ca5141e4a3d5bcf", values: ["5", "true", "0", "0.01"]}
  - {id: "gain=5,feedforward=true,payload=0,control_period=0.05", config_hash: "2b6eb159e146c147", values: ["5", "true", "0", "0.05"]}
  - {id: "gain=5,feedforward=true,payload=0.5,control_period=0.001", config_hash: "5e74bac128bfd957", values: ["5", "true", "0.5", "0.001"]}
  - {id: "gain=5,feedforward=true,payload=0.5,control_period=0.01", config_hash: "09dd296a2d6d97ab", values: ["5", "true", "0.5", "0.01"]}
  - {id: "gain=5,feedforward=true,payload=0.5,control_period=0.05", config_hash: "6dca835c6d25bff3", values: ["5", "true", "0.5", "0.05"]}
  - {id: "gain=5,feedforward=true,payload=1,control_period=0.001", config_hash: "a6619513d22a1747", values: ["5", "true", "1", "0.001"]}
  - {id: "gain=5,feedforward=true,payload=1,control_period=0.01", config_hash: "f1c53d0ccaead1ff", values: ["5", "true", "1", "0.01"]}
  - {id: "gain=5,feedforward=true,payload=1,control_period=0.05", config_hash: "a573e3c837eef1d7", values: ["5", "true", "1", "0.05"]}
  - {id: "gain=5,feedforward=false,payload=0,control_period=0.001", config_hash: "45cf97214ce3cb7f", values: ["5", "false", "0", "0.001"]}
  - {id: "gain=5,feedforward=false,payload=0,control_period=0.01", config_hash: "07be0c7df62e0eed", values: ["5", "false", "0", "0.01"]}
  - {id: "gain=5,feedforward=false,payload=0,control_period=0.05", config_hash: "6fea2e0f4d7a7385", values: ["5", "false", "0", "0.05"]}
  - {id: "gain=5,feedforward=false,payload=0.5,control_period=0.001", config_hash: "a8a1e98c1f4ee9c5", values: ["5", "false", "0.5", "0.001"]}
  - {id: "gain=5,feedforward=false,payload=0.5,control_period=0.01", config_hash: "ee6d630c25efa6b1", values: ["5", "false", "0.5", "0.01"]}
  - {id: "gain=5,feedforward=false,payload=0.5,control_period=0.05", config_hash: "7a721f126e7d99a1", values: ["5", "false", "0.5", "0.05"]}
  - {id: "gain=5,feedforward=false,payload=1,control_period=0.001", config_hash: "8dcf86fddea9a629", values: ["5", "false", "1", "0.001"]}
  - {id: "gain=5,feedforward=false,payload=1,control_period=0.01", config_hash: "4d63950bb17ad63d", values: ["5", "false", "1", "0.01"]}
  - {id: "gain=5,feedforward=false,payload=1,control_period=0.05", config_hash: "772763bb28c636f5", values: ["5", "false", "1", "0.05"]}
