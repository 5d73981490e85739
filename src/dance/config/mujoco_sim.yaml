mujoco_sim:
  ros__parameters:
    robot: humanoid20
    control_rate: 100.0
    publish_clock: false      # true: the simulated time on /clock, for nodes run with use_sim_time:=true
    viewer: false             # MuJoCo's interactive viewer (needs a display)
