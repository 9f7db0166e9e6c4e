# fdcmac sweep plan (docs/sweeps.md): the runs of this sweep in order, written by `fdcmac run`
# and read by `fdcmac merge` to rebuild sweep.csv from the run directories.
format: 1
name: d3_gravity_model_prior
source: configs/beyond/d3_gravity_model_prior.yaml
overrides: []
keys: [plant.gravity, arm.payload, controller.gain]
runs:
  - {id: "gravity=0,payload=0,gain=0.5", config_hash: "bf2ac1e9e66a8104", values: ["0", "0", "0.5"]}
  - {id: "gravity=0,payload=0,gain=5", config_hash: "e449b9bace22c280", values: ["0", "0", "5"]}
  - {id: "gravity=0,payload=0.5,gain=0.5", config_hash: "8db3e4fa35572b6e", values: ["0", "0.5", "0.5"]}
  - {id: "gravity=0,payload=0.5,gain=5", config_hash: "78f0a72353e7836e", values: ["0", "0.5", "5"]}
  - {id: "gravity=0.1,payload=0,gain=0.5", config_hash: "1310762fd75c108f", values: ["0.1", "0", "0.5"]}
  - {id: "gravity=0.1,payload=0,gain=5", config_hash: "feb8e5cf66dbf41b", values: ["0.1", "0", "5"]}
  - {id: "gravity=0.1,payload=0.5,gain=0.5", config_hash: "938f2f2a7d37deed", values: ["0.1", "0.5", "0.5"]}
  - {id: "gravity=0.1,payload=0.5,gain=5", config_hash: "ca9950dcc787afc5", values: ["0.1", "0.5", "5"]}
  - {id: "gravity=0.3,payload=0,gain=0.5", config_hash: "7b0d2d633bcc8a97", values: ["0.3", "0", "0.5"]}
  - {id: "gravity=0.3,payload=0,gain=5", config_hash: "a9a5523575293dc3", values: ["0.3", "0", "5"]}
  - {id: "gravity=0.3,payload=0.5,gain=0.5", config_hash: "59be858fca2029d1", values: ["0.3", "0.5", "0.5"]}
  - {id: "gravity=0.3,payload=0.5,gain=5", config_hash: "a90b6d471583e3b9", values: ["0.3", "0.5", "5"]}
  - {id: "gravity=1,payload=0,gain=0.5", config_hash: "81260b9a057d9e0b", values: ["1", "0", "0.5"]}
  - {id: "gravity=1,payload=0,gain=5", config_hash: "15ffbf6af207aec7", values: ["1", "0", "5"]}
  - {id: "gravity=1,payload=0.5,gain=0.5", config_hash: "ec8d0403c00f26dd", values: ["1", "0.5", "0.5"]}
  - {id: "gravity=1,payload=0.5,gain=5", config_hash: "496a2a6fd8c5621d", values: ["1", "0.5", "5"]}
  - {id: "gravity=3,payload=0,gain=0.5", config_hash: "f59de07230f8a003", values: ["3", "0", "0.5"]}
  - {id: "gravity=3,payload=0,gain=5", config_hash: "2c3c6173a2da425f", values: ["3", "0", "5"]}
  - {id: "gravity=3,payload=0.5,gain=0.5", config_hash: "b86f92bc80416c11", values: ["3", "0.5", "0.5"]}
  - {id: "gravity=3,payload=0.5,gain=5", config_hash: "70a66a20d6939781", values: ["3", "0.5", "5"]}
  - {id: "gravity=9.81,payload=0,gain=0.5", config_hash: "6a23467d398dc629", values: ["9.81", "0", "0.5"]}
  - {id: "gravity=9.81,payload=0,gain=5", config_hash: "44e4d7cc749ede21", values: ["9.81", "0", "5"]}
  - {id: "gravity=9.81,payload=0.5,gain=0.5", config_hash: "af91859517a8b053", values: ["9.81", "0.5", "0.5"]}
  - {id: "gravity=9.81,payload=0.5,gain=5", config_hash: "99e7e1752182b6df", values: ["9.81", "0.5", "5"]}
