dynamixel_driver:
  ros__parameters:
    robot: humanoid20
    control_rate: 100.0
    port: /dev/ttyUSB0
    baudrate: 1000000
