mujoco_sim:
  ros__parameters:
    robot: humanoid20
    control_rate: 100.0
