# fdcmac sweep plan (docs/sweeps.md): the runs of this sweep in order, written by `fdcmac run`
# and read by `fdcmac merge` to rebuild sweep.csv from the run directories.
format: 1
name: f_generalization
source: configs/beyond/f_generalization.yaml
overrides: []
keys: [task.path_schedule, controller.learning_until]
runs:
  - {id: "path_schedule=from_iteration_51_path_circle_radius_0.1414213562373095_start_angle_-2.356194490192345,learning_until=0", config_hash: "fc0ce1a0cfe7077a", values: ["[{from_iteration: 51, path: circle, radius: 0.1414213562373095, start_angle: -2.356194490192345}]", "0"]}
  - {id: "path_schedule=from_iteration_51_path_circle_radius_0.1414213562373095_start_angle_-2.356194490192345,learning_until=50", config_hash: "256ce7fc450a5c95", values: ["[{from_iteration: 51, path: circle, radius: 0.1414213562373095, start_angle: -2.356194490192345}]", "50"]}
  - {id: "path_schedule=from_iteration_51_path_figure_eight_center_0_1.1_start_angle_-1.5707963267948966,learning_until=0", config_hash: "883db770730506e2", values: ["[{from_iteration: 51, path: figure_eight, center: [0, 1.1], start_angle: -1.5707963267948966}]", "0"]}
  - {id: "path_schedule=from_iteration_51_path_figure_eight_center_0_1.1_start_angle_-1.5707963267948966,learning_until=50", config_hash: "bee069518f05eaa9", values: ["[{from_iteration: 51, path: figure_eight, center: [0, 1.1], start_angle: -1.5707963267948966}]", "50"]}
  - {id: "path_schedule=from_iteration_51_path_random_seed_1_start_-0.1_1.1,learning_until=0", config_hash: "5f6377ceb41ddb08", values: ["[{from_iteration: 51, path: random, seed: 1, start: [-0.1, 1.1]}]", "0"]}
  - {id: "path_schedule=from_iteration_51_path_random_seed_1_start_-0.1_1.1,learning_until=50", config_hash: "e5daac4980825be5", values: ["[{from_iteration: 51, path: random, seed: 1, start: [-0.1, 1.1]}]", "50"]}
