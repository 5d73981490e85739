dance_planner:
  ros__parameters:
    robot: humanoid20
    solver: auto
    lead_time: 3.0            # s from publishing the plan to the music's start
    trajectory_rate_hz: 50.0
    motion_graph_clips: 0     # > 0: also offer clips composed on the motion graph
    execution: topic          # topic (latched) or action (ExecuteTrajectory with feedback and outcome)
    weights:
      beat: 1.0
      repetition: 1.0
      intensity: 1.0
      transition: 1.0
      connectivity: 1.0
