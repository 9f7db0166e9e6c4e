# fdcmac sweep plan (docs/sweeps.md): the runs of this sweep in order, written by `fdcmac run`
# and read by `fdcmac merge` to rebuild sweep.csv from the run directories.
format: 1
name: d2_gravity_exact_model
source: configs/beyond/d2_gravity_exact_model.yaml
overrides: []
keys: [plant.gravity, controller.method, controller.gain]
runs:
  - {id: "gravity=0,method=2,gain=0.5", config_hash: "60830736ad4d3dcd", values: ["0", "2", "0.5"]}
  - {id: "gravity=0,method=2,gain=5", config_hash: "0288aa50ba19d5a9", values: ["0", "2", "5"]}
  - {id: "gravity=0,method=3,gain=0.5", config_hash: "fc3e154bb19d27eb", values: ["0", "3", "0.5"]}
  - {id: "gravity=0,method=3,gain=5", config_hash: "0167eeeeedae8e67", values: ["0", "3", "5"]}
  - {id: "gravity=0.1,method=2,gain=0.5", config_hash: "400ebce9a08e8de8", values: ["0.1", "2", "0.5"]}
  - {id: "gravity=0.1,method=2,gain=5", config_hash: "2d79e12b13610aec", values: ["0.1", "2", "5"]}
  - {id: "gravity=0.1,method=3,gain=0.5", config_hash: "2e9109b6c05cca4a", values: ["0.1", "3", "0.5"]}
  - {id: "gravity=0.1,method=3,gain=5", config_hash: "1bbe0d4b35ef2386", values: ["0.1", "3", "5"]}
  - {id: "gravity=0.3,method=2,gain=0.5", config_hash: "1f1a9f3634911888", values: ["0.3", "2", "0.5"]}
  - {id: "gravity=0.3,method=2,gain=5", config_hash: "990426c56a958dbc", values: ["0.3", "2", "5"]}
  - {id: "gravity=0.3,method=3,gain=0.5", config_hash: "1ccaa6359d5544fe", values: ["0.3", "3", "0.5"]}
  - {id: "gravity=0.3,method=3,gain=5", config_hash: "9c9c9fa4391ad19a", values: ["0.3", "3", "5"]}
  - {id: "gravity=1,method=2,gain=0.5", config_hash: "88d14b905ca60eb8", values: ["1", "2", "0.5"]}
  - {id: "gravity=1,method=2,gain=5", config_hash: "faeb5734eddcce4c", values: ["1", "2", "5"]}
  - {id: "gravity=1,method=3,gain=0.5", config_hash: "5bed239c5bd3e7d2", values: ["1", "3", "0.5"]}
  - {id: "gravity=1,method=3,gain=5", config_hash: "9771a467fc06d3fe", values: ["1", "3", "5"]}
  - {id: "gravity=3,method=2,gain=0.5", config_hash: "a15dd074bddc2228", values: ["3", "2", "0.5"]}
  - {id: "gravity=3,method=2,gain=5", config_hash: "438498e2e2feb28c", values: ["3", "2", "5"]}
  - {id: "gravity=3,method=3,gain=0.5", config_hash: "e59293b7c9788356", values: ["3", "3", "0.5"]}
  - {id: "gravity=3,method=3,gain=5", config_hash: "18a63dc020992be2", values: ["3", "3", "5"]}
  - {id: "gravity=9.81,method=2,gain=0.5", config_hash: "515c5b39facd74ea", values: ["9.81", "2", "0.5"]}
  - {id: "gravity=9.81,method=2,gain=5", config_hash: "5fc284c89662dfce", values: ["9.81", "2", "5"]}
  - {id: "gravity=9.81,method=3,gain=0.5", config_hash: "cd9c6dbe608bd35e", values: ["9.81", "3", "0.5"]}
  - {id: "gravity=9.81,method=3,gain=5", config_hash: "3f6b64eae46e2cc6", values: ["9.81", "3", "5"]}
