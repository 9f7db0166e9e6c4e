# fdcmac sweep plan (docs/sweeps.md): the runs of this sweep in order, written by `fdcmac run`
# and read by `fdcmac merge` to rebuild sweep.csv from the run directories.
format: 1
name: f_generalization_payload
source: configs/beyond/f_generalization_payload.yaml
overrides: []
keys: [controller.learning_until]
runs:
  - {id: "learning_until=0", config_hash: "df99a7f8e71281e3", values: ["0"]}
  - {id: "learning_until=50", config_hash: "33163365b83a78f8", values: ["50"]}
