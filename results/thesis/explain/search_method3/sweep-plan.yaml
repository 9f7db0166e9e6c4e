# fdcmac sweep plan (docs/sweeps.md): the runs of this sweep in order, written by `fdcmac run`
# and read by `fdcmac merge` to rebuild sweep.csv from the run directories.
format: 1
name: search_method3
source: configs/thesis/explain/search_method3.yaml
overrides: []
keys: [controller.feedforward, arm.payload, sim.control_period, controller.projection]
runs:
  - {id: "feedforward=true,payload=0,control_period=0.001,projection=pd", config_hash: "37ac52e8f24024e5", values: ["true", "0", "0.001", "pd"]}
  - {id: "feedforward=true,payload=0,control_period=0.001,projection=invertible", config_hash: "be64cbb06a04e152", values: ["true", "0", "0.001", "invertible"]}
  - {id: "feedforward=true,payload=0,control_period=0.001,projection=none", config_hash: "2dc103084443ec46", values: ["true", "0", "0.001", "none"]}
  - {id: "feedforward=true,payload=0,control_period=0.01,projection=pd", config_hash: "0d8a2eccef1228dd", values: ["true", "0", "0.01", "pd"]}
  - {id: "feedforward=true,payload=0,control_period=0.01,projection=invertible", config_hash: "8ce865b3fbd5381a", values: ["true", "0", "0.01", "invertible"]}
  - {id: "feedforward=true,payload=0,control_period=0.01,projection=none", config_hash: "7dd1d8654558b0c2", values: ["true", "0", "0.01", "none"]}
  - {id: "feedforward=true,payload=0,control_period=0.05,projection=pd", config_hash: "48020e8d6c686ead", values: ["true", "0", "0.05", "pd"]}
  - {id: "feedforward=true,payload=0,control_period=0.05,projection=invertible", config_hash: "2a884fd75181db32", values: ["true", "0", "0.05", "invertible"]}
  - {id: "feedforward=true,payload=0,control_period=0.05,projection=none", config_hash: "b74d47bcb7984f52", values: ["true", "0", "0.05", "none"]}
  - {id: "feedforward=true,payload=0.5,control_period=0.001,projection=pd", config_hash: "c00294e23e3a316f", values: ["true", "0.5", "0.001", "pd"]}
  - {id: "feedforward=true,payload=0.5,control_period=0.001,projection=invertible", config_hash: "7ada40bea4d103c0", values: ["true", "0.5", "0.001", "invertible"]}
  - {id: "feedforward=true,payload=0.5,control_period=0.001,projection=none", config_hash: "0f122bb768620e14", values: ["true", "0.5", "0.001", "none"]}
  - {id: "feedforward=true,payload=0.5,control_period=0.01,projection=pd", config_hash: "baf3923cfc395589", values: ["true", "0.5", "0.01", "pd"]}
  - {id: "feedforward=true,payload=0.5,control_period=0.01,projection=invertible", config_hash: "99779a7da8425926", values: ["true", "0.5", "0.01", "invertible"]}
  - {id: "feedforward=true,payload=0.5,control_period=0.01,projection=none", config_hash: "7f0040fd0b12bc16", values: ["true", "0.5", "0.01", "none"]}
  - {id: "feedforward=true,payload=0.5,control_period=0.05,projection=pd", config_hash: "e06bf62efe8bb271", values: ["true", "0.5", "0.05", "pd"]}
  - {id: "feedforward=true,payload=0.5,control_period=0.05,projection=invertible", config_hash: "8038c40e04d80976", values: ["true", "0.5", "0.05", "invertible"]}
  - {id: "feedforward=true,payload=0.5,control_period=0.05,projection=none", config_hash: "23cb434df9c8564e", values: ["true", "0.5", "0.05", "none"]}
  - {id: "feedforward=true,payload=1,control_period=0.001,projection=pd", config_hash: "6ccfe96a5accfa33", values: ["true", "1", "0.001", "pd"]}
  - {id: "feedforward=true,payload=1,control_period=0.001,projection=invertible", config_hash: "5012a4076ee8a1dc", values: ["true", "1", "0.001", "invertible"]}
  - {id: "feedforward=true,payload=1,control_period=0.001,projection=none", config_hash: "859c36ad6f669c78", values: ["true", "1", "0.001", "none"]}
  - {id: "feedforward=true,payload=1,control_period=0.01,projection=pd", config_hash: "3410b5c30ab6762d", values: ["true", "1", "0.01", "pd"]}
  - {id: "feedforward=true,payload=1,control_period=0.01,projection=invertible", config_hash: "3b359cdb05b584b2", values: ["true", "1", "0.01", "invertible"]}
  - {id: "feedforward=true,payload=1,control_period=0.01,projection=none", config_hash: "14267fd657261d5a", values: ["true", "1", "0.01", "none"]}
  - {id: "feedforward=true,payload=1,control_period=0.05,projection=pd", config_hash: "ecda8af636d5686d", values: ["true", "1", "0.05", "pd"]}
  - {id: "feedforward=true,payload=1,control_period=0.05,projection=invertible", config_hash: "786c426dfd09034a", values: ["true", "1", "0.05", "invertible"]}
  - {id: "feedforward=true,payload=1,control_period=0.05,projection=none", config_hash: "afbff12096d90d6a", values: ["true", "1", "0.05", "none"]}
  - {id: "feedforward=false,payload=0,control_period=0.001,projection=pd", config_hash: "cff1a29832659a93", values: ["false", "0", "0.001", "pd"]}
  - {id: "feedforward=false,payload=0,control_period=0.001,projection=invertible", config_hash: "9117896d9ee2fcdc", values: ["false", "0", "0.001", "invertible"]}
  - {id: "feedforward=false,payload=0,control_period=0.001,projection=none", config_hash: "358fad75cc3747b4", values: ["false", "0", "0.001", "none"]}
  - {id: "feedforward=false,payload=0,control_period=0.01,projection=pd", config_hash: "158a9b34640750d3", values: ["false", "0", "0.01", "pd"]}
  - {id: "feedforward=false,payload=0,control_period=0.01,projection=invertible", config_hash: "f07ff1d54e5aed44", values: ["false", "0", "0.01", "invertible"]}
  - {id: "feedforward=false,payload=0,control_period=0.01,projection=none", config_hash: "613a451c46fff7c4", values: ["false", "0", "0.01", "none"]}
  - {id: "feedforward=false,payload=0,control_period=0.05,projection=pd", config_hash: "2014dd05913ca3d3", values: ["false", "0", "0.05", "pd"]}
  - {id: "feedforward=false,payload=0,control_period=0.05,projection=invertible", config_hash: "eb18b227a264026c", values: ["false", "0", "0.05", "invertible"]}
  - {id: "feedforward=false,payload=0,control_period=0.05,projection=none", config_hash: "706735858e306bc4", values: ["false", "0", "0.05", "none"]}
  - {id: "feedforward=false,payload=0.5,control_period=0.001,projection=pd", config_hash: "30c68b5476d3b54d", values: ["false", "0.5", "0.001", "pd"]}
  - {id: "feedforward=false,payload=0.5,control_period=0.001,projection=invertible", config_hash: "7e117ec1fda0060a", values: ["false", "0.5", "0.001", "invertible"]}
  - {id: "feedforward=false,payload=0.5,control_period=0.001,projection=none", config_hash: "bf27212ed2a8e58a", values: ["false", "0.5", "0.001", "none"]}
  - {id: "feedforward=false,payload=0.5,control_period=0.01,projection=pd", config_hash: "bc8e4f748bbf3df7", values: ["false", "0.5", "0.01", "pd"]}
  - {id: "feedforward=false,payload=0.5,control_period=0.01,projection=invertible", config_hash: "84d6a35b93ec80b0", values: ["false", "0.5", "0.01", "invertible"]}
  - {id: "feedforward=false,payload=0.5,control_period=0.01,projection=none", config_hash: "8a99e90954dd2568", values: ["false", "0.5", "0.01", "none"]}
  - {id: "feedforward=false,payload=0.5,control_period=0.05,projection=pd", config_hash: "0fb8fb0bed8eed27", values: ["false", "0.5", "0.05", "pd"]}
  - {id: "feedforward=false,payload=0.5,control_period=0.05,projection=invertible", config_hash: "0e905f316bcce5d8", values: ["false", "0.5", "0.05", "invertible"]}
  - {id: "feedforward=false,payload=0.5,control_period=0.05,projection=none", config_hash: "55bffa9a53d49388", values: ["false", "0.5", "0.05", "none"]}
  - {id: "feedforward=false,payload=1,control_period=0.001,projection=pd", config_hash: "17a9d57f349f8805", values: ["false", "1", "0.001", "pd"]}
  - {id: "feedforward=false,payload=1,control_period=0.001,projection=invertible", config_hash: "c0862ebeccf8dd8a", values: ["false", "1", "0.001", "invertible"]}
  - {id: "feedforward=false,payload=1,control_period=0.001,projection=none", config_hash: "dcfcb6f4e68a5122", values: ["false", "1", "0.001", "none"]}
  - {id: "feedforward=false,payload=1,control_period=0.01,projection=pd", config_hash: "a53cc980ea163f83", values: ["false", "1", "0.01", "pd"]}
  - {id: "feedforward=false,payload=1,control_period=0.01,projection=invertible", config_hash: "fa0b5de45c02acdc", values: ["false", "1", "0.01", "invertible"]}
  - {id: "feedforward=false,payload=1,control_period=0.01,projection=none", config_hash: "f5099a42a3a5508c", values: ["false", "1", "0.01", "none"]}
  - {id: "feedforward=false,payload=1,control_period=0.05,projection=pd", config_hash: "ab05ada0762d3343", values: ["false", "1", "0.05", "pd"]}
  - {id: "feedforward=false,payload=1,control_period=0.05,projection=invertible", config_hash: "ca50bc2f3f1157c4", values: ["false", "1", "0.05", "invertible"]}
  - {id: "feedforward=false,payload=1,control_period=0.05,projection=none", config_hash: "323bfd0112273b5c", values: ["false", "1", "0.05", "none"]}
