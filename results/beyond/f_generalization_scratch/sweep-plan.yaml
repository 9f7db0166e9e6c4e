# fdcmac sweep plan (docs/sweeps.md): the runs of this sweep in order, written by `fdcmac run`
# and read by `fdcmac merge` to rebuild sweep.csv from the run directories.
format: 1
name: f_generalization_scratch
source: configs/beyond/f_generalization_scratch.yaml
overrides: []
keys: [task, controller.type]
runs:
  - {id: "task=path_circle_radius_0.1414213562373095_start_angle_-2.356194490192345,type=forward_cmac", config_hash: "fac352f945e86a91", values: ["{path: circle, radius: 0.1414213562373095, start_angle: -2.356194490192345}", "forward_cmac"]}
  - {id: "task=path_circle_radius_0.1414213562373095_start_angle_-2.356194490192345,type=computed_torque", config_hash: "a06765730e901a61", values: ["{path: circle, radius: 0.1414213562373095, start_angle: -2.356194490192345}", "computed_torque"]}
  - {id: "task=path_figure_eight_center_0_1.1_start_angle_-1.5707963267948966,type=forward_cmac", config_hash: "4eedcf5e2a488a81", values: ["{path: figure_eight, center: [0, 1.1], start_angle: -1.5707963267948966}", "forward_cmac"]}
  - {id: "task=path_figure_eight_center_0_1.1_start_angle_-1.5707963267948966,type=computed_torque", config_hash: "dc9f1f985e4a1321", values: ["{path: figure_eight, center: [0, 1.1], start_angle: -1.5707963267948966}", "computed_torque"]}
  - {id: "task=path_random_seed_1_start_-0.1_1.1,type=forward_cmac", config_hash: "afddcbde9993af07", values: ["{path: random, seed: 1, start: [-0.1, 1.1]}", "forward_cmac"]}
  - {id: "task=path_random_seed_1_start_-0.1_1.1,type=computed_torque", config_hash: "5095e5e2521d8983", values: ["{path: random, seed: 1, start: [-0.1, 1.1]}", "computed_torque"]}
