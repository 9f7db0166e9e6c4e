# The sweep tests/slurm/run_test.sh runs on a real Slurm as 4 shards: 2 controllers x 2 gains x
# 2 payloads = 8 runs of 2 short laps (a few hundredths of a second each).
name: slurm_sweep
iterations: 2
task: {center: [0.0, 1.2], side: 0.05, section_time: 0.1}
sim: {dt: 0.001}
controller: {method: 3, model: nominal}
sweep:
  controller.type: [forward_cmac, computed_torque]
  controller.gain: [1, 5]
  arm.payload: [0, 0.5]
