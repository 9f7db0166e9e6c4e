# Kinova Gen3, 7 joints (configs/robots/kinova_gen3_7dof.urdf) with gravity: the forward CMAC
# (method 3) with the nominal model (the description without the 0.5 kg payload) as the
# networks' priors, the settings that make method 3 work on the UR5 (ur5_forward_cmac.yaml,
# docs/BEYOND.md (g)): both networks start from the model, C_F without leakage, C_F's inputs the
# joint angles (its residual is the payload's gravity). C_M learns the 28 entries of M⁻¹'s upper
# triangle, C_F the 7 of −M⁻¹(V + G). A Cartesian path on this 7-joint arm:
# kinova_gen3_7dof_vertical_circle.yaml.
name: kinova_gen3_7dof_forward_cmac
iterations: 3
arm: {description: ../robots/kinova_gen3_7dof.urdf, payload: 0.5}
joint_task: {from: [0.0, 0.3, 0.0, 1.8, 0.0, 0.8, 0.0], to: [0.6, 0.7, 0.4, 1.2, 0.5, 1.2, 0.6], dwell: 1.0}
plant: {gravity: 9.81}
sim: {dt: 0.001, control_period: 0.001}
controller:
  type: forward_cmac
  method: 3
  gain: 1
  model: nominal
  feedforward: true
  cmac_m_prior: model
  cmac_f_prior: model
  beta: [0.05, 0.05, 0.05, 5000, 5000]
  nu: 0
  cmac_f: {inputs: [q1, q2, q3, q4, q5, q6, q7]}
output: {trace_iterations: [-1], trace_stride: 10}
