motion_library:
  ros__parameters:
    robot: humanoid20
