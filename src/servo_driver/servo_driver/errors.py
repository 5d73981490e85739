"""The errors of servo_driver (no imports: the CLI sorts errors with it at start-up)."""


class ServoDriverError(RuntimeError):
    """A driver configuration, port or robot the driver cannot use; the message names it."""


class BackendError(ServoDriverError):
    """A backend that cannot connect or talk to its servos; the message says which and why."""


class TrajectoryRejected(ValueError):
    """A trajectory the executor will not run; the message is the reason (a caller's input, not a fault)."""
