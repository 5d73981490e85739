"""Node dynamixel_driver, a lifecycle node with mujoco_sim's ROS interface.

configure: open the port, ping every servo, set them up (a bad port or a missing servo fails
the transition with the reason and leaves nothing running); activate: torque on where the
robot stands, then a slow move to the rest pose; deactivate: a slow move back to rest, then
torque off; cleanup: close the port. With ``autostart`` (default) it configures and activates
itself, so a plain launch needs no lifecycle manager.
"""

from __future__ import annotations

import time

from rclpy.lifecycle import Node as LifecycleNode
from rclpy.lifecycle import State, TransitionCallbackReturn

from dance_description import load_robot
from dance_nodes.parameters import DYNAMIXEL_DRIVER
from dance_nodes.schema import ParameterError, declare
from dance_nodes.spin import run
from servo_driver.controller import rest_and_torque_off, to_rest
from servo_driver.driver_node import THREADS, DriverInterface
from servo_driver.dynamixel.backend import DynamixelBackend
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
        self.backend: DynamixelBackend | None = None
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
            robot = load_robot(self.get_parameter("robot").value)
            bus = load_bus_config(self.get_parameter("config").value, port=self.get_parameter("port").value or None,
                                  baudrate=int(self.get_parameter("baudrate").value) or None)
            backend = DynamixelBackend(robot, bus)
            backend.connect()
            backend.configure()
        except (BackendError, ValueError) as error:
            self.get_logger().error(f"configure failed: {error}")
            return TransitionCallbackReturn.FAILURE
        for warning in backend.warnings:
            self.get_logger().warning(warning)
        self.robot, self.backend = robot, backend
        self.get_logger().info(f"{len(bus.servos)} servos answer on {bus.port} at {bus.baudrate} baud")
        return TransitionCallbackReturn.SUCCESS

    def on_activate(self, state: State) -> TransitionCallbackReturn:
        assert self.backend is not None
        try:
            self.backend.set_torque(True)
        except BackendError as error:
            self.get_logger().error(f"activate failed: {error}")
            return TransitionCallbackReturn.FAILURE
        self.interface = DriverInterface(self, self.backend, self.robot, float(self.get_parameter("control_rate").value))
        self.interface.executor.submit(to_rest(self.robot, self.interface.executor.command), self.interface.now())
        return super().on_activate(state)

    def _rest_then_torque_off(self) -> None:
        """Torque goes off only from the rest pose: move there first, slowly."""
        interface, backend = self.interface, self.backend
        if interface is None or backend is None:
            return
        with interface.lock:  # the control loop must not command meanwhile
            if interface.stopped:
                try:
                    backend.set_torque(False)
                except BackendError as error:
                    self.get_logger().error(f"torque off failed: {error}")
                return
            for fault in rest_and_torque_off(interface.loop, self.robot, interface.now, time.sleep):
                self.get_logger().error(f"moving to rest: {fault.message}")

    def _drop_interface(self) -> None:
        if self.interface is not None:  # its control loop stops before the publishers it uses go
            self.interface.destroy()
            self.interface = None

    def on_deactivate(self, state: State) -> TransitionCallbackReturn:
        self._rest_then_torque_off()
        self._drop_interface()
        return super().on_deactivate(state)

    def on_cleanup(self, state: State) -> TransitionCallbackReturn:
        if self.backend is not None:
            self.backend.close()
            self.backend = None
        return TransitionCallbackReturn.SUCCESS

    def on_shutdown(self, state: State) -> TransitionCallbackReturn:
        if self.interface is not None:
            self._rest_then_torque_off()
            self._drop_interface()
        if self.backend is not None:
            self.backend.close()
        return TransitionCallbackReturn.SUCCESS

    def destroy_node(self) -> None:
        self._drop_interface()
        super().destroy_node()


def main(args: list[str] | None = None) -> None:
    run(DynamixelDriverNode, args, threads=THREADS)
