# fdcmac sweep plan (docs/sweeps.md): the runs of this sweep in order, written by `fdcmac run`
# and read by `fdcmac merge` to rebuild sweep.csv from the run directories.
format: 1
name: ch6_compare
source: configs/thesis/ch6_compare.yaml
overrides: []
keys: [controller.type, controller.model, controller.gain]
runs:
  - {id: "type=forward_cmac,model=real,gain=0.5", config_hash: "aba8d62d352f72a2", values: ["forward_cmac", "real", "0.5"]}
  - {id: "type=computed_torque,model=real,gain=0.5", config_hash: "f8e21a2fe977e232", values: ["computed_torque", "real", "0.5"]}
  - {id: "type=computed_torque,model=real,gain=5", config_hash: "5d11939841dd1b02", values: ["computed_torque", "real", "5"]}
