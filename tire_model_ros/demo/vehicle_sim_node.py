"""
``vehicle_sim_node``: a demonstration and test harness that closes the loop over DDS.

It drives the planar vehicle of :mod:`.vehicle` through a scripted maneuver,
in lockstep with the tire nodes, which must use ``axis_convention: iso`` (their default).
Each step it publishes ``/clock`` (sim time), then every wheel's ``W/load`` and
``W/kinematics`` (ISO axes), and waits for the four ``W/wrench`` answers with that step's
stamp. It then integrates and publishes ``odom``
(nav_msgs/Odometry).

DDS does not order messages across topics, so a kinematics message may overtake its
load. A wrench whose ``force.z`` is not the load just sent shows this, and its
kinematics are sent again, so every step uses the loads of that step. Inputs that get no
answer within 0.1 s (a best-effort subscription may drop them) are sent again too. At
the end the node prints a summary, writes a bag of the run (``bag``) and a PNG plot
(``plot``, needs matplotlib), and exits (status 0; 2 for bad parameters, 3 if the tire
nodes do not answer).
"""

from __future__ import annotations

import os
import sys
import time
from typing import Any

import numpy as np

from .drivers import MANEUVERS, simulate, summary
from .vehicle import VehicleParameters
from ..core.wheels import FOUR_WHEELS
from ..ros.parameters import program_parameters
from ..ros.runtime import program_node, run
from ..ros.shutdown import REQUEST

NS = 1_000_000_000
RETRY = 0.1  #: [s] an unanswered step's inputs are sent again after this


class NoAnswer(RuntimeError):
    """The tire nodes did not answer a step in time."""


class Stopped(RuntimeError):
    """A signal (SIGINT, SIGTERM) stopped the run."""


def _check_stop() -> None:
    if REQUEST.requested:
        raise Stopped(REQUEST.signal_name)


class Lockstep:
    """Publishes one step's wheel inputs and collects the four wrenches (rclpy)."""

    def __init__(self, node: Any, executor: Any, namespace: str, timeout: float) -> None:
        from geometry_msgs.msg import Vector3Stamped, WrenchStamped
        from rclpy.qos import QoSProfile, ReliabilityPolicy
        from rosgraph_msgs.msg import Clock
        qos = QoSProfile(depth=50, reliability=ReliabilityPolicy.RELIABLE)
        prefix = f"/{namespace.strip('/')}" if namespace.strip('/') else ''
        self.node, self.executor, self.timeout = node, executor, timeout
        self.kin_pub = [node.create_publisher(Vector3Stamped, f'{prefix}/{w}/kinematics', qos)
                        for w in FOUR_WHEELS]
        self.load_pub = [node.create_publisher(WrenchStamped, f'{prefix}/{w}/load', qos)
                         for w in FOUR_WHEELS]
        self.clock_pub = node.create_publisher(Clock, '/clock', 10)
        self.answers: list[dict[int, Any]] = [{} for _ in FOUR_WHEELS]
        self.subs = [node.create_subscription(
            WrenchStamped, f'{prefix}/{w}/wrench',
            lambda m, i=i: self.answers[i].__setitem__(
                m.header.stamp.sec * NS + m.header.stamp.nanosec, m), qos)
            for i, w in enumerate(FOUR_WHEELS)]
        self.kin = [Vector3Stamped() for _ in FOUR_WHEELS]
        self.load = [WrenchStamped() for _ in FOUR_WHEELS]
        self.clock = Clock()
        self.sent = self.received = self.resent = 0
        self.log: list[tuple[int, str, str, bytes]] = []

    def wait_for_tire_nodes(self, timeout: float = 30.0) -> None:
        """Wait until every wheel's topics are matched with a tire node."""
        end = time.monotonic() + timeout
        while time.monotonic() < end:
            _check_stop()
            if (all(p.get_subscription_count() for p in self.kin_pub + self.load_pub)
                    and all(s.get_publisher_count() for s in self.subs)):
                self.warn_about_strangers()
                return
            self.executor.spin_once(timeout_sec=0.05)
        raise NoAnswer('no tire node serves every wheel (are front_tires and rear_tires '
                       'running in the same namespace?)')

    def warn_about_strangers(self) -> None:
        """Warn if more than one tire node answers a wheel: another graph shares the domain."""
        extra = {w: p.get_subscription_count() for w, p in zip(FOUR_WHEELS, self.kin_pub)
                 if p.get_subscription_count() > 1}
        if extra:
            print('vehicle_sim_node: warning: ' + ', '.join(
                f'{n} tire nodes answer {w}/kinematics' for w, n in extra.items())
                + f' (expected 1): tire nodes this run did not start share ROS_DOMAIN_ID '
                f"{os.environ.get('ROS_DOMAIN_ID', '0')}, and their wrenches would mix in; "
                'give this run a ROS_DOMAIN_ID of its own', file=sys.stderr)

    def __call__(self, t: float, kappa: np.ndarray, alpha: np.ndarray, gamma: np.ndarray,
                 fz: np.ndarray) -> np.ndarray:
        """Serve one step: send the inputs, return the (4, 6) wrenches of this stamp."""
        stamp = int(round((t + 1.0) * NS))  # sim time starts at 1 s
        for answers in self.answers:  # late duplicates of earlier steps' re-sent inputs
            answers.clear()
        sec, nsec = divmod(stamp, NS)
        self.clock.clock.sec, self.clock.clock.nanosec = sec, nsec
        self.clock_pub.publish(self.clock)
        for i in range(4):
            ld = self.load[i]
            ld.header.stamp.sec, ld.header.stamp.nanosec = sec, nsec
            ld.wrench.force.z = float(fz[i])
            self.load_pub[i].publish(ld)
        for i in range(4):
            k = self.kin[i]
            k.header.stamp.sec, k.header.stamp.nanosec = sec, nsec
            k.vector.x, k.vector.y, k.vector.z = float(kappa[i]), float(alpha[i]), float(gamma[i])
            self.kin_pub[i].publish(k)
        self.sent += 8
        out = np.zeros((4, 6))
        done = [False] * 4
        now = time.monotonic()
        end, retry = now + self.timeout, now + RETRY
        while not all(done):
            _check_stop()
            now = time.monotonic()
            if now > end:
                raise NoAnswer(f'no wrench for t = {t:.3f} s within {self.timeout} s')
            if now > retry:  # best-effort links may drop: send what is unanswered again
                for i in range(4):
                    if not done[i]:
                        self.load_pub[i].publish(self.load[i])
                        self.kin_pub[i].publish(self.kin[i])
                        self.resent += 1
                retry = now + RETRY
            self.executor.spin_once(timeout_sec=0.01)
            for i in range(4):
                m = self.answers[i].pop(stamp, None)
                if done[i] or m is None:
                    continue
                self.received += 1
                f, q = m.wrench.force, m.wrench.torque
                if abs(f.z - max(float(fz[i]), 0.0)) > 1e-9 * max(1.0, abs(fz[i])):
                    self.kin_pub[i].publish(self.kin[i])  # it overtook its load: again
                    self.resent += 1
                    continue
                out[i] = (f.x, f.y, f.z, q.x, q.y, q.z)
                done[i] = True
        return out


def write_plot(log: dict[str, np.ndarray], path: str, title: str) -> None:
    """PNG: trajectory, speed and yaw rate, and every wheel's Fx and Fy over time."""
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(2, 2, figsize=(11, 8))
    ax[0, 0].plot(log['x'], log['y'])
    ax[0, 0].set(xlabel='x [m]', ylabel='y [m] (left)', title='trajectory')
    ax[0, 0].axis('equal')
    ax[0, 1].plot(log['t'], log['u'], label='u [m/s]')
    ax[0, 1].plot(log['t'], 10 * log['r'], label='yaw rate x 10 [rad/s]')
    ax[0, 1].set(xlabel='t [s]', title='speed and yaw rate')
    ax[0, 1].legend()
    for i, w in enumerate(FOUR_WHEELS):
        ax[1, 0].plot(log['t'], log['fx'][:, i], label=w)
        ax[1, 1].plot(log['t'], log['fy'][:, i], label=w)
    ax[1, 0].set(xlabel='t [s]', ylabel='Fx [N]', title='longitudinal tire forces (ISO)')
    ax[1, 1].set(xlabel='t [s]', ylabel='Fy [N]', title='lateral tire forces (ISO)')
    ax[1, 0].legend()
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)


#: topic, frame and child frame of the vehicle's odometry (live and in the bag)
ODOM_TOPIC, ODOM_FRAME, BASE_FRAME = '/odom', 'odom', 'base_link'


def odometry_rows(log: dict[str, np.ndarray]) -> np.ndarray:
    """
    Return the vehicle's state as Odometry doubles, one row a step (``cdr.encode_odometry``).

    Position (x, y, 0) in ``odom``, the yaw as a quaternion about z, the body velocities
    (u, v, 0) and yaw rate (0, 0, r) in ``base_link``: the state at each step's end.
    """
    n = len(log['t'])
    rows = np.zeros((n, 13))
    rows[:, 0], rows[:, 1] = log['x'], log['y']
    rows[:, 5], rows[:, 6] = np.sin(log['yaw'] / 2), np.cos(log['yaw'] / 2)
    rows[:, 7], rows[:, 8], rows[:, 12] = log['u'], log['v'], log['r']
    return rows


def write_bag(path: str, log: dict[str, np.ndarray]) -> int:
    """
    Write a bag of the run, sim-time stamps: every wheel's inputs and wrench, and odometry.

    Each step's kinematics, load and wrench carry the stamp they were exchanged with (the
    step's start, as the lockstep sent them); the vehicle's state after the step is
    ``/odom`` (nav_msgs/Odometry) at the step's end.
    """
    from ..io.bags import BagWriter, VECTOR3_STAMPED, WRENCH_STAMPED
    from ..io.cdr import encode_odometry, encode_stamped, ODOMETRY
    stamps = np.round((log['input_t'] + 1.0) * NS).astype(np.int64)
    ends = np.round((log['t'] + 1.0) * NS).astype(np.int64)
    rows = [(int(t), ODOM_TOPIC, ODOMETRY, raw) for t, raw in zip(
        ends, encode_odometry(ends, ODOM_FRAME, BASE_FRAME, odometry_rows(log)))]
    for i, w in enumerate(FOUR_WHEELS):
        kin = np.column_stack([log['kappa'][:, i], log['alpha'][:, i], np.zeros(len(stamps))])
        load = np.zeros((len(stamps), 6))
        load[:, 2] = log['fz'][:, i]
        wr = np.zeros((len(stamps), 6))
        wr[:, 0], wr[:, 1], wr[:, 2] = log['fx'][:, i], log['fy'][:, i], log['fz'][:, i]
        for topic, mt, raws in ((f'/{w}/load', WRENCH_STAMPED, encode_stamped(stamps, '', load)),
                                (f'/{w}/kinematics', VECTOR3_STAMPED,
                                 encode_stamped(stamps, '', kin)),
                                (f'/{w}/wrench', WRENCH_STAMPED,
                                 encode_stamped(stamps, f'{w}_tire', wr))):
            rows += [(int(t), topic, mt, raw) for t, raw in zip(stamps, raws)]
    rows.sort(key=lambda r: r[0])
    with BagWriter(path) as writer:
        writer.write_many(rows)
    return len(rows)


USAGE = """usage: vehicle_sim_node [-h] [--ros-args ...]

Drive the planar car through a maneuver in lockstep with the tire nodes (front_tires,
rear_tires; axis_convention iso) over DDS, then print a summary and exit.

parameters (-p NAME:=VALUE):
  maneuver (default step_steer): {maneuvers}
  vehicle_file (default ''): a YAML file with a vehicle: mapping (config/vehicle.yaml)
  dt (default 0.002): time step [s], 0 < dt <= 0.02
  duration (default 0: the maneuver's): simulated time [s]
  tire_namespace (default ''): namespace of the tire nodes
  bag (default ''): write a bag of the run here (a folder; no .bag suffix): every wheel's
      kinematics, load and wrench, and the vehicle's state as /odom (nav_msgs/Odometry)
  plot (default ''): write a PNG of the run here (needs matplotlib)
  step_timeout (default 2.0): seconds to wait for the tire nodes' answer to a step

example:
  vehicle_sim_node --ros-args -p maneuver:=braking_in_turn -p plot:=out/run.png

exit status: 0 done, 2 invalid parameters, 3 the tire nodes did not answer.
"""


PARAMETERS = (('maneuver', 'step_steer'), ('vehicle_file', ''), ('dt', 0.002),
              ('duration', 0.0), ('tire_namespace', ''), ('bag', ''), ('plot', ''),
              ('step_timeout', 2.0))


def usage() -> str:
    """Return the ``--help`` text."""
    return USAGE.format(maneuvers=', '.join(sorted(MANEUVERS)))


def main(args: list[str] | None = None) -> int:
    """Run one maneuver in closed loop with the tire nodes, then exit."""
    return run(program_node('vehicle_sim'), args, name='vehicle_sim_node', usage=usage,
               work=_run)


def _run(node: Any, executor: Any) -> int:
    """Check the parameters, run the maneuver, print the summary; return the status."""
    try:
        get = program_parameters(node, PARAMETERS)
        bag = get['bag']
        if bag and bag.rstrip('/').endswith('.bag'):
            raise ValueError(f'bag = {bag!r}: a rosbag2 bag is a folder, which readers take '
                             'for a ROS 1 file if it is named *.bag; give its name without '
                             'the suffix')
        if bag and os.path.exists(bag):
            raise ValueError(f'bag = {bag!r}: already exists')
        if get['maneuver'] not in MANEUVERS:
            raise ValueError(f"maneuver = {get['maneuver']!r}: must be one of "
                             f'{sorted(MANEUVERS)}')
        params = (VehicleParameters.from_yaml(get['vehicle_file']) if get['vehicle_file']
                  else VehicleParameters())
        if not 0.0 < get['dt'] <= 0.02:
            raise ValueError(f"dt = {get['dt']}: must satisfy 0 < dt <= 0.02")
        maneuver = MANEUVERS[get['maneuver']]()
        if get['duration'] > 0:
            from dataclasses import replace
            maneuver = replace(maneuver, duration=float(get['duration']))
    except Exception as exc:  # noqa: BLE001 - any bad parameter
        print(f'vehicle_sim_node: {exc}', file=sys.stderr)
        return 2
    step = Lockstep(node, executor, get['tire_namespace'], get['step_timeout'])
    publish_odometry = _odometry(node)
    try:
        step.wait_for_tire_nodes()
        wall = time.monotonic()

        log = simulate(params, maneuver, step, get['dt'], publish_odometry)
        wall = time.monotonic() - wall
        s = summary(log)
        print(f"maneuver {maneuver.name}: {s['duration_s']:.2f} s simulated in {wall:.2f} s "
              f"(real-time factor {s['duration_s'] / wall:.2f})")
        for key, value in s.items():
            print(f'  {key}: {value:.3f}')
        print(f'  messages exchanged: {step.sent} sent, {step.received} received, '
              f'{step.resent} re-sent (lost, or kinematics that overtook their load)')
        if get['bag']:
            n = write_bag(get['bag'], log)
            print(f"  bag: {get['bag']} ({n} messages)")
        if get['plot']:
            write_plot(log, get['plot'], f'{maneuver.name} with tire_force_node')
            print(f"  plot: {get['plot']}")
    except NoAnswer as exc:
        print(f'vehicle_sim_node: {exc}', file=sys.stderr)
        return 3
    except Stopped as exc:
        print(f'vehicle_sim_node: stopped by {exc}', file=sys.stderr)
    return 0


def _odometry(node: Any) -> Any:
    """Return a function publishing the vehicle state as nav_msgs/Odometry on ``odom``."""
    import math

    from nav_msgs.msg import Odometry
    pub, msg = node.create_publisher(Odometry, 'odom', 10), Odometry()
    msg.header.frame_id, msg.child_frame_id = ODOM_FRAME, BASE_FRAME

    def publish(car: Any) -> None:
        s = car.s
        msg.header.stamp.sec, msg.header.stamp.nanosec = divmod(int(round((s.t + 1.0) * NS)),
                                                                NS)
        msg.pose.pose.position.x, msg.pose.pose.position.y = s.x, s.y
        msg.pose.pose.orientation.z = math.sin(s.yaw / 2)
        msg.pose.pose.orientation.w = math.cos(s.yaw / 2)
        msg.twist.twist.linear.x, msg.twist.twist.linear.y = s.u, s.v
        msg.twist.twist.angular.z = s.r
        pub.publish(msg)
    return publish


if __name__ == '__main__':
    sys.exit(main())
