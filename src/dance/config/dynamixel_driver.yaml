dynamixel_driver:
  ros__parameters:
    robot: humanoid20
    config: humanoid20_dynamixel   # servo_driver/config/<name>.yaml, or a path (robotis_op3 ships too)
    port: ""                       # empty: the config's; set by the launch argument port
    baudrate: 0                    # 0: the config's; set by the launch argument baudrate
    control_rate: 100.0
    autostart: true                # configure and activate without a lifecycle manager
