# How the CMAC sizes of configs/thesis/method*.yaml were chosen (docs/cmac-sizing.md): the
# three methods over cells per input × layers, both networks alike, 2^16-row hashed tables.
#   fdcmac run configs/studies/cmac_sizing.yaml --out results/studies
name: cmac_sizing
iterations: 50
controller:
  type: forward_cmac
  gain: 0.5
  model: nominal
output: {trace_iterations: [1], trace_stride: 100}
sweep:
  controller.method: [1, 2, 3]
  zip:
    - controller.cmac_m.cells: [4, 8, 16, 32]
      controller.cmac_f.cells: [4, 8, 16, 32]
    - controller.cmac_m.layers: [8, 16, 32]
      controller.cmac_f.layers: [8, 16, 32]
