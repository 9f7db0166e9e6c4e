# Franka Emika Panda (configs/robots/franka_panda.urdf, chain to the flange panda_link8) with
# gravity: the forward CMAC (method 3) with the nominal model (the description without the
# 0.5 kg payload) as the networks' priors, the UR5's settings (ur5_forward_cmac.yaml). A
# Cartesian path on this 7-joint arm: franka_panda_vertical_circle.yaml.
name: franka_panda_forward_cmac
iterations: 3
arm: {description: ../robots/franka_panda.urdf, tip: panda_link8, payload: 0.5}
joint_task: {from: [0.0, -0.4, 0.0, -2.0, 0.0, 1.6, 0.8], to: [0.6, 0.2, 0.4, -1.5, 0.4, 2.0, 1.2], dwell: 1.0}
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
