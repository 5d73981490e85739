# XM430-W210: ROBOTIS e-Manual, Protocol 2.0 control table (the entries this driver uses)
model: XM430-W210
model_number: 1030
protocol: 2.0
position: {resolution: 4096, range_deg: 360.0, center: 2048, max: 4095}
units:
  velocity_rpm: 0.229         # rpm per velocity unit
  stall_torque: 3.0        # N m at 12 V
  current_a: 0.00269         # A per current unit
  torque_per_ampere: 1.78    # N m / A (the XM430-W350's at 12 V: 4.1 N m at 2.3 A)
control_table:        # name: [address, bytes]
  model_number: [0, 2]
  firmware_version: [6, 1]
  id: [7, 1]
  baud_rate: [8, 1]
  return_delay_time: [9, 1]      # x 2 us
  operating_mode: [11, 1]        # 3: position control
  temperature_limit: [31, 1]
  max_voltage_limit: [32, 2]
  min_voltage_limit: [34, 2]
  velocity_limit: [44, 4]
  max_position_limit: [48, 4]
  min_position_limit: [52, 4]
  shutdown: [63, 1]
  torque_enable: [64, 1]
  led: [65, 1]
  status_return_level: [68, 1]
  hardware_error_status: [70, 1]
  position_p_gain: [84, 2]
  profile_acceleration: [108, 4]
  profile_velocity: [112, 4]
  goal_position: [116, 4]
  present_current: [126, 2]
  present_velocity: [128, 4]
  present_position: [132, 4]
  present_input_voltage: [144, 2]
  present_temperature: [146, 1]
table_size: 147
baud_rates: {9600: 0, 57600: 1, 115200: 2, 1000000: 3, 2000000: 4, 3000000: 5, 4000000: 6, 4500000: 7}
hardware_errors:      # bit of hardware_error_status: name
  0: input_voltage
  2: overheating
  3: motor_encoder
  4: electrical_shock
  5: overload
set_up:               # written with torque off at configure, in order; null: the bus config's value
  - [torque_enable, 0]
  - [return_delay_time, null]
  - [operating_mode, 3]
  - [profile_acceleration, 0]
  - [profile_velocity, 0]
state:                # read every cycle, one block: field: [unit, sign]
  present_current: [current, twos_complement]
  present_velocity: [velocity, twos_complement]
  present_position: [position, unsigned]
health:               # polled round robin, one block
  present_input_voltage: [decivolt, unsigned]
  present_temperature: [celsius, unsigned]
errors: hardware_error_status   # where the error bits are: a register, or status_byte
