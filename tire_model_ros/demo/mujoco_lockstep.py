"""
What ``mujoco_sim_node`` exchanges over DDS: the wheel states' lockstep, the chassis odometry.

Each step :class:`StateLockstep` publishes ``/clock``, then for every wheel W the state
``W/state`` (``nav_msgs/msg/Odometry``: ``header.frame_id`` the world frame, z up;
``child_frame_id`` the wheel link ``W_wheel``; pose = the wheel centre's position and
orientation in the world; twist = its linear and angular velocity in the wheel link
frame, REP 105), and takes every ``W/wrench`` of that stamp in the world frame or the
wheel link (:class:`WrongFrame` otherwise). :func:`chassis_odometry` publishes the
chassis on ``odom``.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from .lockstep import Lockstep, NS, stamp
from .mujoco_car import MujocoCar, require_mujoco
from .mujoco_run import StopRun
from ..core.wheels import FOUR_WHEELS
from ..io.cdr import OdometryWriter


class WrongFrame(RuntimeError):
    """A wrench came in a frame that is neither the world frame nor the wheel link."""


class StateLockstep(Lockstep):
    """Publishes one step's wheel states and collects the four wrenches (rclpy)."""

    program = 'mujoco_sim_node'
    stranger = 'take {w}/state'
    not_served = ("no tire node serves every wheel's state and wrench topics (are the tire "
                  'nodes running in input: state mode, in the same namespace?)')
    stopped = StopRun

    def __init__(self, node: Any, executor: Any, namespace: str, timeout: float,
                 world_frame: str) -> None:
        self.world_frame = world_frame
        self.links = [f'{w}_wheel' for w in FOUR_WHEELS]
        super().__init__(node, executor, namespace, timeout)
        self.frames: set[str] = set()
        self.raws: list[bytes] = []

    def create_inputs(self) -> None:
        """Publish ``W/state`` of every wheel."""
        from nav_msgs.msg import Odometry
        self.state_pub = [self.node.create_publisher(Odometry, f'{t}/state', self.qos)
                          for t in self.topics]
        self.inputs = self.watched = self.state_pub
        self.writers = [OdometryWriter(self.world_frame, link) for link in self.links]

    def __call__(self, t: float, states: Any) -> tuple[list[bytes], list[tuple[str, tuple]]]:
        """Serve one step: send the states, return them and each wheel's (frame, wrench)."""
        at = stamp(t)
        sec, nsec = divmod(at, NS)
        self.begin(at)
        self.raws = [w(sec, nsec, s.position, s.orientation, s.linear_velocity,
                       s.angular_velocity) for w, s in zip(self.writers, states)]
        for pub, raw in zip(self.state_pub, self.raws):
            pub.publish(raw)
        self.sent += 4
        return self.raws, self.exchange(t, at)

    def resend(self, i: int) -> None:
        """Send wheel ``i``'s state again."""
        self.state_pub[i].publish(self.raws[i])

    def accept(self, i: int, m: Any) -> tuple[str, tuple]:
        """Return the wrench as (frame, six numbers); :class:`WrongFrame` for another frame."""
        frame = m.header.frame_id
        if frame not in (self.world_frame, self.links[i]):
            raise WrongFrame(f'{self.topics[i]}/wrench: header.frame_id = {frame!r}: '
                             f'must be the world frame {self.world_frame!r} or the '
                             f'wheel link {self.links[i]!r}')
        self.frames.add(frame)
        f, q = m.wrench.force, m.wrench.torque
        return frame, (f.x, f.y, f.z, q.x, q.y, q.z)


def chassis_odometry(node: Any, world: str, log: list[tuple[int, tuple]]) -> Any:
    """Return a function publishing the chassis as nav_msgs/Odometry on ``odom`` (logged)."""
    from nav_msgs.msg import Odometry
    mj = require_mujoco()
    pub = node.create_publisher(Odometry, 'odom', 10)
    writer = OdometryWriter(world, 'base_link')
    vel = np.zeros(6)

    def publish(car: MujocoCar, stamp: int) -> None:
        d, b = car.data, car.chassis
        mj.mj_objectVelocity(car.model, d, mj.mjtObj.mjOBJ_XBODY, b, vel, 1)
        w, x, y, z = d.xquat[b].tolist()
        a0, a1, a2, v0, v1, v2 = vel.tolist()
        values = (*d.xpos[b].tolist(), x, y, z, w, v0, v1, v2, a0, a1, a2)
        log.append((stamp, values))
        sec, nsec = divmod(stamp, NS)
        pub.publish(writer(sec, nsec, values[:3], values[3:7], values[7:10], values[10:]))
    return publish
