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
from .lockstep import Lockstep, NoAnswer, NS, stamp, Stopped
from .vehicle import VehicleParameters
from ..io.demo_bags import BASE_FRAME, ODOM_FRAME, write_vehicle_bag
from ..plots.demo_plot import write_vehicle_plot
from ..ros.parameters import program_parameters
from ..ros.runtime import program_node, run


class SlipLockstep(Lockstep):
    """Publishes one step's wheel slips and loads and collects the four wrenches (rclpy)."""

    program = 'vehicle_sim_node'
    stranger = 'answer {w}/kinematics'
    not_served = ('no tire node serves every wheel (are front_tires and rear_tires running in '
                  'the same namespace?)')

    def create_inputs(self) -> None:
        """Publish ``W/kinematics`` and ``W/load`` of every wheel."""
        from geometry_msgs.msg import Vector3Stamped, WrenchStamped
        self.kin_pub = [self.node.create_publisher(Vector3Stamped, f'{t}/kinematics', self.qos)
                        for t in self.topics]
        self.load_pub = [self.node.create_publisher(WrenchStamped, f'{t}/load', self.qos)
                         for t in self.topics]
        self.inputs, self.watched = self.kin_pub + self.load_pub, self.kin_pub
        self.kin = [Vector3Stamped() for _ in self.topics]
        self.load = [WrenchStamped() for _ in self.topics]
        self.fz = np.zeros(4)

    def __call__(self, t: float, kappa: np.ndarray, alpha: np.ndarray, gamma: np.ndarray,
                 fz: np.ndarray) -> np.ndarray:
        """Serve one step: send the inputs, return the (4, 6) wrenches of this stamp."""
        at = stamp(t)
        self.begin(at)
        sec, nsec = divmod(at, NS)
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
        self.fz = fz
        return np.array(self.exchange(t, at), dtype=float).reshape(4, 6)

    def resend(self, i: int) -> None:
        """Send wheel ``i``'s load and kinematics again."""
        self.load_pub[i].publish(self.load[i])
        self.kin_pub[i].publish(self.kin[i])

    def accept(self, i: int, m: Any) -> tuple | None:
        """Take the wrench if it answers this step's load; else send the kinematics again."""
        f, q = m.wrench.force, m.wrench.torque
        fz = self.fz[i]
        if abs(f.z - max(float(fz), 0.0)) > 1e-9 * max(1.0, abs(fz)):
            self.kin_pub[i].publish(self.kin[i])  # it overtook its load: again
            self.resent += 1
            return None
        return (f.x, f.y, f.z, q.x, q.y, q.z)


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


def check_parameters(get: dict[str, Any]) -> tuple[Any, VehicleParameters]:
    """Validate the parameters; return (maneuver, vehicle). ValueError names the culprit."""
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
    return maneuver, params


def main(args: list[str] | None = None) -> int:
    """Run one maneuver in closed loop with the tire nodes, then exit."""
    return run(program_node('vehicle_sim'), args, name='vehicle_sim_node', usage=usage,
               work=_run)


def _run(node: Any, executor: Any) -> int:
    """Check the parameters, run the maneuver, print the summary; return the status."""
    try:
        get = program_parameters(node, PARAMETERS)
        maneuver, params = check_parameters(get)
    except Exception as exc:  # noqa: BLE001 - any bad parameter
        print(f'vehicle_sim_node: {exc}', file=sys.stderr)
        return 2
    step = SlipLockstep(node, executor, get['tire_namespace'], get['step_timeout'])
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
            n = write_vehicle_bag(get['bag'], log)
            print(f"  bag: {get['bag']} ({n} messages)")
        if get['plot']:
            write_vehicle_plot(log, get['plot'], f'{maneuver.name} with tire_force_node')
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
        msg.header.stamp.sec, msg.header.stamp.nanosec = divmod(stamp(s.t), NS)
        msg.pose.pose.position.x, msg.pose.pose.position.y = s.x, s.y
        msg.pose.pose.orientation.z = math.sin(s.yaw / 2)
        msg.pose.pose.orientation.w = math.cos(s.yaw / 2)
        msg.twist.twist.linear.x, msg.twist.twist.linear.y = s.u, s.v
        msg.twist.twist.angular.z = s.r
        pub.publish(msg)
    return publish


if __name__ == '__main__':
    sys.exit(main())
