"""Node dynamixel_driver, a lifecycle node with mujoco_sim's ROS interface.

configure: start the control loop's process (control_process.py), which opens the port, pings
every servo and sets them up (a bad port or a missing servo fails the transition with the reason
and leaves nothing running); activate: torque on where the robot stands, then a slow move to the
rest pose; deactivate: a slow move back to rest, then torque off; cleanup: close the port and
end the process. With ``autostart`` (default) it configures and activates
itself, so a plain launch needs no lifecycle manager.
"""

from __future__ import annotations

import functools

from rclpy.lifecycle import Node as LifecycleNode
from rclpy.lifecycle import State, TransitionCallbackReturn

from dance_description import load_robot
from dance_nodes.parameters import DYNAMIXEL_DRIVER
from dance_nodes.schema import ParameterError, declare
from dance_nodes.spin import run
from servo_driver.control_process import ControlProcess, dynamixel_backend
from servo_driver.driver_node import THREADS, DriverInterface
from servo_driver.dynamixel.config import load_bus_config
from servo_driver.errors import BackendError

AUTOSTART_RETRY = 2.0  # s between configure attempts
AUTOSTART_TRIES = 15


class DynamixelDriverNode(LifecycleNode):
    def __init__(self) -> None:
        super().__init__("dynamixel_driver")
        try:
            declare(self, DYNAMIXEL_DRIVER)
        except ParameterError as error:
            raise SystemExit(str(error)) from None
        self.control: ControlProcess | None = None
        self.interface: DriverInterface | None = None
        self.start_attempts = 0
        if self.get_parameter("autostart").value:
            self.autostart_timer = self.create_timer(0.1, self._autostart)

    def _autostart(self) -> None:
        """Configure and activate; a failed configure (servos still powering up, a busy bus) is
        retried every AUTOSTART_RETRY s, up to AUTOSTART_TRIES times, each failure logged."""
        self.start_attempts += 1
        self.autostart_timer.timer_period_ns = int(AUTOSTART_RETRY * 1e9)
        if self.trigger_configure() == TransitionCallbackReturn.SUCCESS:
            self.destroy_timer(self.autostart_timer)
            self.trigger_activate()
        elif self.start_attempts >= AUTOSTART_TRIES:
            self.destroy_timer(self.autostart_timer)
            self.get_logger().error(f"giving up after {self.start_attempts} attempts; configure by hand once it is fixed")

    def on_configure(self, state: State) -> TransitionCallbackReturn:
        try:
            name = self.get_parameter("robot").value
            self.robot = load_robot(name)
            bus = load_bus_config(self.get_parameter("config").value, port=self.get_parameter("port").value or None,
                                  baudrate=int(self.get_parameter("baudrate").value) or None)
            self.control = ControlProcess.start(functools.partial(dynamixel_backend, name, bus), name,
                                                float(self.get_parameter("control_rate").value))
        except (BackendError, ValueError) as error:
            self.get_logger().error(f"configure failed: {error}")
            return TransitionCallbackReturn.FAILURE
        for warning in self.control.warnings:
            self.get_logger().warning(warning)
        self.get_logger().info(f"{len(bus.servos)} servos answer on {bus.port} at {bus.baudrate} baud")
        return TransitionCallbackReturn.SUCCESS

    def on_activate(self, state: State) -> TransitionCallbackReturn:
        assert self.control is not None
        try:
            self.control.activate(rest=True)
        except BackendError as error:
            self.get_logger().error(f"activate failed: {error}")
            return TransitionCallbackReturn.FAILURE
        self.interface = DriverInterface(self, self.control, self.control.reports, self.robot)
        return super().on_activate(state)

    def _rest_then_torque_off(self) -> None:
        """Torque goes off only from the rest pose: the loop moves there first, slowly."""
        if self.interface is None or self.control is None:
            return
        try:
            for message in self.control.deactivate(rest=True):
                self.get_logger().error(f"moving to rest: {message}")
        except BackendError as error:
            self.get_logger().error(f"moving to rest: {error}")

    def _drop_interface(self) -> None:
        if self.interface is not None:  # its publishing stops before the publishers it uses go
            self.interface.destroy()
            self.interface = None

    def on_deactivate(self, state: State) -> TransitionCallbackReturn:
        self._rest_then_torque_off()
        self._drop_interface()
        return super().on_deactivate(state)

    def _close(self) -> None:
        if self.control is not None:
            self.control.close()
            self.control = None

    def on_cleanup(self, state: State) -> TransitionCallbackReturn:
        self._close()
        return TransitionCallbackReturn.SUCCESS

    def on_shutdown(self, state: State) -> TransitionCallbackReturn:
        self._rest_then_torque_off()
        self._drop_interface()
        self._close()
        return TransitionCallbackReturn.SUCCESS

    def destroy_node(self) -> None:
        self._drop_interface()
        self._close()
        super().destroy_node()


def main(args: list[str] | None = None) -> None:
    run(DynamixelDriverNode, args, threads=THREADS)
