"""A node's process: init, spin until Ctrl-C or shutdown, clean up, as every node's main does."""

from __future__ import annotations

import gc
from collections.abc import Callable
from typing import Any


def run(make_node: Callable[[], Any], args: list[str] | None = None, on_exit: Callable[[Any], None] | None = None,
        threads: int = 1) -> None:
    """Initialise rclpy, make the node, spin it (on ``threads`` threads: a node whose callbacks
    block, as an action's goals do, needs more than one); ``on_exit(node)`` before it is destroyed."""
    import rclpy
    import rclpy.executors

    rclpy.init(args=args)
    node = make_node()
    # what start-up made (modules, a robot's model) goes to the collector's permanent generation:
    # a full collection while the node runs then scans only what came after (a driver's control
    # loop waits out every collection)
    gc.collect()
    gc.freeze()
    try:
        if threads > 1:
            executor = rclpy.executors.MultiThreadedExecutor(num_threads=threads)
            executor.add_node(node)
            executor.spin()
        else:
            rclpy.spin(node)
    except (KeyboardInterrupt, rclpy.executors.ExternalShutdownException):
        pass
    finally:
        if on_exit is not None:
            on_exit(node)
        node.destroy_node()
        rclpy.try_shutdown()
