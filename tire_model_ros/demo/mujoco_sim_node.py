"""
``mujoco_sim_node``: the MuJoCo car in lockstep with tire nodes in ``input: state`` mode.

It drives the 3-D car of :mod:`.mujoco_car` through a maneuver of :mod:`.mujoco_drivers`.
Each step (sim time t, stamp t + 1 s) it publishes ``/clock``, then for every wheel W the
state ``W/state`` (``nav_msgs/msg/Odometry``: ``header.frame_id`` the world frame, z up;
``child_frame_id`` the wheel link ``W_wheel``; pose = the wheel centre's position and
orientation in the world; twist = its linear and angular velocity in the wheel link frame,
REP 105), and waits for every ``W/wrench`` (``geometry_msgs/msg/WrenchStamped`` with the
same stamp: the force and torque to apply to the wheel body at the wheel centre, in the
frame its ``header.frame_id`` names, the wheel link or the world). It applies them with
``xfrc_applied`` (in world axes), steps, and publishes the chassis on ``odom``.

States left unanswered for 0.1 s (a best-effort link may drop them) are sent again. The
spin of each wheel is integrated linearly-implicitly with the slope of the tire's spin
torque (:class:`.wrench_sources.SpinJacobian`, from the ``tire`` parameter's model): over
DDS that only stabilises the integration, the wrenches are the tire nodes'.

With ``wrench_source:=in_process`` no tire node is needed: the wrenches come from the
package in process (:class:`.wrench_sources.InProcessWrenchSource`, the path the tire
node's state mode takes), with transient slip (``transient:=true``, the default: the
tire's ``transient.*`` carcass stiffnesses, or the estimates of
:mod:`.tire_estimates` for a preset that gives none). Over DDS the tire nodes decide;
the local stage that gives the records and the spin stabiliser follows the ``tire``
parameter's own ``transient.*`` values (the estimates are not applied: the tire nodes do
not know them). At the end it prints a summary, writes a bag of the run
(``bag``: every wheel's state and wrench, and the chassis odometry) and a PNG (``plot``),
and exits (status 0, also after SIGINT or SIGTERM; 2 for bad parameters or a missing
mujoco; 3 if the tire nodes do not answer; 4 for a wrench in a frame that is neither the
world nor the wheel link).
"""

from __future__ import annotations

import os
import sys
import time
from typing import Any

import numpy as np

from . import steering_moment
from .marker_record import bag_rows, record_markers
from .mujoco_car import CarParameters, MujocoCar, require_mujoco
from .mujoco_drivers import MANEUVERS
from .mujoco_run import History, rest_time, simulate, StopRun, summary
from .roads import maneuver_road, road_summary
from .tire_estimates import with_geometry, with_transient
from .wrench_sources import four_tires, InProcessWrenchSource, SpinJacobian, TireOutput
from ..core.presets import load_tire
from ..core.wheels import default_sides, FOUR_WHEELS
from ..ros.parameters import program_parameters
from ..ros.runtime import program_node, run
from ..ros.shutdown import REQUEST
from ..transient.wheel_stage import TransientWheel
from ..wheel.kinematics import quaternion_to_matrix, WheelGeometry
from ..wheel.wheel_state import WheelStateAdapter

NS = 1_000_000_000
RETRY = 0.1  #: [s] an unanswered step's states are sent again after this
SOURCES = ('dds', 'in_process')


class NoAnswer(RuntimeError):
    """The tire nodes did not answer a step in time."""


class WrongFrame(RuntimeError):
    """A wrench came in a frame that is neither the world frame nor the wheel link."""


def _stamp(t: float) -> int:
    return int(round((t + 1.0) * NS))  # sim time starts at 1 s


class StateLockstep:
    """Publishes one step's wheel states and collects the four wrenches (rclpy)."""

    def __init__(self, node: Any, executor: Any, namespace: str, timeout: float,
                 world_frame: str) -> None:
        from geometry_msgs.msg import WrenchStamped
        from nav_msgs.msg import Odometry
        from rclpy.qos import QoSProfile, ReliabilityPolicy
        from rosgraph_msgs.msg import Clock

        from ..io.cdr import OdometryWriter
        qos = QoSProfile(depth=50, reliability=ReliabilityPolicy.RELIABLE)
        prefix = f"/{namespace.strip('/')}" if namespace.strip('/') else ''
        self.node, self.executor, self.timeout = node, executor, timeout
        self.world_frame = world_frame
        self.links = [f'{w}_wheel' for w in FOUR_WHEELS]
        self.topics = [f'{prefix}/{w}' for w in FOUR_WHEELS]
        self.state_pub = [node.create_publisher(Odometry, f'{t}/state', qos)
                          for t in self.topics]
        self.writers = [OdometryWriter(world_frame, link) for link in self.links]
        self.clock_pub = node.create_publisher(Clock, '/clock', 10)
        self.answers: list[dict[int, Any]] = [{} for _ in FOUR_WHEELS]
        self.subs = [node.create_subscription(
            WrenchStamped, f'{t}/wrench',
            lambda m, i=i: self.answers[i].__setitem__(
                m.header.stamp.sec * NS + m.header.stamp.nanosec, m), qos)
            for i, t in enumerate(self.topics)]
        self.clock = Clock()
        self.sent = self.received = self.resent = 0
        self.frames: set[str] = set()

    def publish_clock(self, stamp: int) -> None:
        """Publish ``/clock`` at ``stamp`` [ns]."""
        self.clock.clock.sec, self.clock.clock.nanosec = divmod(stamp, NS)
        self.clock_pub.publish(self.clock)

    def wait_for_tire_nodes(self, timeout: float = 30.0) -> None:
        """Wait until every wheel's topics are matched with a tire node."""
        end = time.monotonic() + timeout
        while time.monotonic() < end:
            if (all(p.get_subscription_count() for p in self.state_pub)
                    and all(s.get_publisher_count() for s in self.subs)):
                self.warn_about_strangers()
                return
            if REQUEST.requested:
                raise StopRun
            self.executor.spin_once(timeout_sec=0.05)
        raise NoAnswer("no tire node serves every wheel's state and wrench topics (are the "
                       'tire nodes running in input: state mode, in the same namespace?)')

    def warn_about_strangers(self) -> None:
        """Warn if more than one tire node serves a wheel: another graph shares the domain."""
        extra = {w: p.get_subscription_count() for w, p in zip(FOUR_WHEELS, self.state_pub)
                 if p.get_subscription_count() > 1}
        if extra:
            print('mujoco_sim_node: warning: ' + ', '.join(
                f'{n} tire nodes take {w}/state' for w, n in extra.items())
                + ' (expected 1): tire nodes this run did not start share ROS_DOMAIN_ID '
                f"{os.environ.get('ROS_DOMAIN_ID', '0')}, and their wrenches would mix in; "
                'give this run a ROS_DOMAIN_ID of its own', file=sys.stderr)

    def __call__(self, t: float, states: Any) -> tuple[list[bytes], list[tuple[str, tuple]]]:
        """Serve one step: send the states, return them and each wheel's (frame, wrench)."""
        stamp = _stamp(t)
        sec, nsec = divmod(stamp, NS)
        for answers in self.answers:  # late duplicates of earlier steps' re-sent states
            answers.clear()
        self.publish_clock(stamp)
        raws = [w(sec, nsec, s.position, s.orientation, s.linear_velocity, s.angular_velocity)
                for w, s in zip(self.writers, states)]
        for pub, raw in zip(self.state_pub, raws):
            pub.publish(raw)
        self.sent += 4
        out: list[Any] = [None] * 4
        now = time.monotonic()
        end, retry = now + self.timeout, now + RETRY
        while any(o is None for o in out):
            if REQUEST.requested:
                raise StopRun
            now = time.monotonic()
            if now > end:
                raise NoAnswer(f'no wrench for t = {t:.3f} s within {self.timeout} s')
            if now > retry:  # best-effort links may drop: send what is unanswered again
                for i in range(4):
                    if out[i] is None:
                        self.state_pub[i].publish(raws[i])
                        self.resent += 1
                retry = now + RETRY
            self.executor.spin_once(timeout_sec=0.01)
            for i in range(4):
                m = self.answers[i].pop(stamp, None)
                if out[i] is not None or m is None:
                    continue
                self.received += 1
                frame = m.header.frame_id
                if frame not in (self.world_frame, self.links[i]):
                    raise WrongFrame(f'{self.topics[i]}/wrench: header.frame_id = {frame!r}: '
                                     f'must be the world frame {self.world_frame!r} or the '
                                     f'wheel link {self.links[i]!r}')
                self.frames.add(frame)
                f, q = m.wrench.force, m.wrench.torque
                out[i] = (frame, (f.x, f.y, f.z, q.x, q.y, q.z))
        return raws, out


class DdsWrenchSource:
    """
    The car's wrench source over DDS: wheel states out, the tire nodes' wrenches back.

    Wrenches in the wheel link frame are turned into world axes with the state's own
    orientation. The local :class:`~tire_model_ros.wheel.wheel_state.WheelStateAdapter`
    gives the kinematics for the records and the spin stabiliser, at the load the tire
    node answered (the wrench's world z force).
    """

    def __init__(self, lockstep: StateLockstep, tire: Any, slip_speed_floor: float,
                 dt: float = 1e-3, road: Any = None) -> None:
        self.lockstep = lockstep
        tires = four_tires(tire)
        self.adapters = [WheelStateAdapter(t, WheelGeometry.from_parameters(
            t, slip_speed_floor=slip_speed_floor), side, 'sae', 'world', road=road)
            for t, side in zip(tires, default_sides(FOUR_WHEELS))]
        #: the tire's transient stage, run locally for the records and the stabiliser
        self.transients = [TransientWheel(a.tire) for a in self.adapters]   # mounted
        self.jacobians = [SpinJacobian(t) for t in tires]
        self.dt = float(dt)
        self.outputs: list[TireOutput] = []
        self._damping = [0.0] * 4
        #: the last step's wrenches as the tire nodes sent them: (frame_id, six numbers)
        self.answers: list[tuple[str, tuple]] = []

    def __call__(self, t: float, states: Any) -> list[tuple[tuple, tuple]]:
        """Return the tire nodes' (force, torque) at each wheel centre, world axes."""
        _, answers = self.lockstep(t, states)
        self.answers = answers
        wrenches, outputs, damping = [], [], []
        for s, (frame, w), ad, tw, jac in zip(states, answers, self.adapters,
                                              self.transients, self.jacobians):
            force, torque = w[:3], w[3:]
            if frame != self.lockstep.world_frame:
                rot = quaternion_to_matrix(_unit(s.orientation))
                force, torque = _rotate(rot, force), _rotate(rot, torque)
            i = tw.before(ad.inputs(s.position, s.orientation, s.linear_velocity,
                                    s.angular_velocity, load=max(force[2], 0.0)), t)
            outputs.append(TireOutput(i, force, torque))
            damping.append(jac(i, i.kappa, i.alpha, tw, self.dt))
            wrenches.append((force, torque))
        self.outputs, self._damping = outputs, damping
        return wrenches

    def spin_damping(self) -> list[float]:
        """Return -dT_spin/d(omega) of each wheel at the last call [N m s/rad]."""
        return list(self._damping)


def _unit(q: Any) -> tuple[float, float, float, float]:
    n = sum(c * c for c in q) ** 0.5
    return tuple(c / n for c in q)  # type: ignore[return-value]


def _rotate(rot: Any, v: Any) -> tuple[float, float, float]:
    return tuple(rot[k][0] * v[0] + rot[k][1] * v[1] + rot[k][2] * v[2] for k in range(3))


class Recorder:
    """Wraps a wrench source: keeps each step's states and wrenches for the bag."""

    def __init__(self, source: Any, world_frame: str) -> None:
        self.source = source
        self.world_frame = world_frame
        self.stamps: list[int] = []
        self.states: list[list[float]] = []
        self.wrenches: list[list[tuple]] = []
        self.frames: list[list[str]] = []

    @property
    def outputs(self) -> Any:
        """Return the wrapped source's outputs."""
        return getattr(self.source, 'outputs', ())

    @property
    def adapters(self) -> Any:
        """Return the wrapped source's adapters."""
        return getattr(self.source, 'adapters', None)

    @property
    def transients(self) -> Any:
        """Return the wrapped source's transient-slip stages."""
        return getattr(self.source, 'transients', ())

    def spin_damping(self) -> list[float]:
        """Return the wrapped source's spin damping."""
        return self.source.spin_damping()

    def __call__(self, t: float, states: Any) -> Any:
        """Call the source and record the exchange."""
        wrenches = self.source(t, states)
        self.stamps.append(_stamp(t))
        self.states.append([x for s in states for x in (
            *s.position, *s.orientation, *s.linear_velocity, *s.angular_velocity)])
        answers = getattr(self.source, 'answers', None)
        if answers:   # over DDS: the wrenches as the tire nodes sent them
            self.frames.append([a[0] for a in answers])
            self.wrenches.append([a[1] for a in answers])
        else:
            self.frames.append([self.world_frame] * 4)
            self.wrenches.append([(*f, *q) for f, q in wrenches])
        return wrenches


def write_bag(path: str, rec: Recorder, odom: list[tuple[int, tuple]], namespace: str,
              world_frame: str, markers: Any = ()) -> int:
    """Write every wheel's state and wrench and the chassis odometry; return the count."""
    from ..io.bags import BagWriter, WRENCH_STAMPED
    from ..io.cdr import encode_odometry, encode_stamped, ODOMETRY
    prefix = f"/{namespace.strip('/')}" if namespace.strip('/') else ''
    stamps = np.array(rec.stamps, dtype=np.int64)
    states = np.array(rec.states).reshape(len(stamps), 4, 13)
    wrenches = np.array(rec.wrenches, dtype=float).reshape(len(stamps), 4, 6)
    rows = []
    for i, w in enumerate(FOUR_WHEELS):
        raws = encode_odometry(stamps, world_frame, f'{w}_wheel', states[:, i])
        rows += [(int(t), f'{prefix}/{w}/state', ODOMETRY, r) for t, r in zip(stamps, raws)]
        frames = [f[i] for f in rec.frames]
        for frame in sorted(set(frames)):
            take = np.array([f == frame for f in frames])
            raws = encode_stamped(stamps[take], frame, wrenches[take, i])
            rows += [(int(t), f'{prefix}/{w}/wrench', WRENCH_STAMPED, r)
                     for t, r in zip(stamps[take], raws)]
    if odom:
        raws = encode_odometry(np.array([o[0] for o in odom], dtype=np.int64), world_frame,
                               'base_link', np.array([o[1] for o in odom]))
        rows += [(o[0], '/odom', ODOMETRY, r) for o, r in zip(odom, raws)]
    rows += bag_rows(list(markers))
    rows.sort(key=lambda r: r[0])
    with BagWriter(path) as writer:
        writer.write_many(rows)
    return len(rows)


def write_plot(h: History, path: str, title: str, rest: float | None = None,
               tire: Any = None, steering: Any = None) -> None:
    """
    PNG: trajectory, speed and yaw rate, and every wheel's Fx, Fy and Fz over time.

    With ``rest``, the time [s] the car first came to rest, a third row: the chassis
    displacement from its position then [mm], the tires' carcass deflections Fx / k_x
    [mm] (:mod:`.run_figures`; with ``tire``, when it has transient slip) and the wheel
    spins.
    """
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    from matplotlib.ticker import MaxNLocator

    from .run_figures import carcass_deflection, trajectory_scale
    rows = (2 if rest is None else 3) + (steering is not None)
    fig, ax = plt.subplots(rows, 3, figsize=(15, 4 * rows))
    if steering is not None:    # the parking maneuver: the steering-axis moment
        steering_moment.plot(ax[-1], steering, h['steer'])
    t = h['t']
    scale, unit = trajectory_scale(h['x'], h['y'])
    ax[0, 0].plot(scale * h['x'], scale * h['y'])
    ax[0, 0].set(xlabel=f'x [{unit}]', ylabel=f'y [{unit}] (left)', title='trajectory')
    ax[0, 0].axis('equal')
    ax[0, 0].xaxis.set_major_locator(MaxNLocator(5))
    ax[0, 1].plot(t, h['u'], label='u [m/s]')
    ax[0, 1].plot(t, 10 * h['r'], label='yaw rate x 10 [rad/s]')
    ax[0, 1].plot(t, h['ay'], label='a_y [m/s^2]')
    ax[0, 1].plot(t, h['ax'], label='a_x [m/s^2]')
    ax[0, 1].set(xlabel='t [s]', title='speed, yaw rate, accelerations')
    ax[0, 1].legend()
    for i, w in enumerate(FOUR_WHEELS):
        ax[0, 2].plot(t, h['fz'][:, i], label=w)
        ax[1, 0].plot(t, h['fx'][:, i], label=w)
        ax[1, 1].plot(t, h['fy'][:, i], label=w)
        ax[1, 2].plot(t, h['kappa'][:, i], label=w)
    ax[0, 2].set(xlabel='t [s]', ylabel='Fz [N]', title='normal loads')
    ax[1, 0].set(xlabel='t [s]', ylabel='Fx [N]', title='longitudinal tire forces (ISO)')
    ax[1, 1].set(xlabel='t [s]', ylabel='Fy [N]', title='lateral tire forces (ISO)')
    ax[1, 2].set(xlabel='t [s]', ylabel='kappa [-]', title='longitudinal slip (SAE)')
    if rest is not None:
        k = int(np.searchsorted(t, rest))
        ax[2, 0].plot(t[k:], 1e3 * (h['x'][k:] - h['x'][k]), label='x')
        ax[2, 0].plot(t[k:], 1e3 * (h['y'][k:] - h['y'][k]), label='y')
        ax[2, 0].set(xlabel='t [s]', ylabel='[mm]',
                     title=f'chassis moved since it came to rest (t = {rest:.2f} s)')
        deflection = carcass_deflection(h, tire) if tire is not None else None
        for i, w in enumerate(FOUR_WHEELS):
            if deflection is not None:
                ax[2, 1].plot(t, 1e3 * deflection[:, i], label=w)
            ax[2, 2].plot(t, h['spin'][:, i], label=w)
        ax[2, 1].set(xlabel='t [s]', ylabel='Fx / k_x [mm]',
                     title='carcass deflection, longitudinal (ISO)' if deflection is not None
                     else 'carcass deflection: no transient slip')
        ax[2, 2].set(xlabel='t [s]', ylabel='[rad/s]', title='wheel spin')
    for a in ax.flat[2:]:
        a.legend(fontsize=7)
    fig.suptitle(title)
    fig.tight_layout(rect=(0.0, 0.0, 1.0, 0.97))   # the title above the subplots' titles
    fig.savefig(path, dpi=80)
    plt.close(fig)


USAGE = """usage: mujoco_sim_node [-h] [--ros-args ...]

Drive the MuJoCo car (pip install mujoco) through a maneuver in lockstep with tire nodes
in input: state mode over DDS (W/state out, W/wrench back), or with the package's tire
model in process, then print a summary and exit. Wheels W: {wheels}.

parameters (-p NAME:=VALUE):
  maneuver (default step_steer): {maneuvers}
  wrench_source (default dds): dds (the tire nodes) or in_process (no tire node needed)
  tire (default default): preset or tire file; its geometry (R0, C_z) places the car,
      stabilises the spin integration and, in process, gives the wrenches (a preset
      without geometry takes the estimates of tire_model_ros.demo.tire_estimates)
  transient (default true): in process, transient slip and a standstill that holds:
      the tire's transient.* carcass stiffnesses, or the estimates for a preset that
      gives none; false: the steady-state model. Over DDS the tire nodes decide (the
      spin stabiliser follows the tire's own transient.* values)
  dt (default 0.001): time step [s], 0 < dt <= 0.01 (above 1 ms a standing car may
      limit-cycle: the tire's damping at standstill is explicit)
  duration (default 0: the maneuver's): simulated time [s]
  tire_namespace (default ''): namespace of the tire nodes' topics
  world_frame (default odom): header.frame_id of the states (z up)
  slip_speed_floor (default 1.0): v_low of the low-speed slip rule [m/s] (in process,
      and for the spin stabiliser: give the tire nodes' value)
  settle_time (default 0.5): peaks are reported after this start-up time [s]
  bag (default ''): write a bag of the run here (a folder; no .bag suffix)
  plot (default ''): write a PNG of the run here (needs matplotlib)
  step_timeout (default 2.0): seconds to wait for the tire nodes' answer to a step
  road_params (default ''): the tire nodes' params file of the maneuver's road (its
      road.* keys; python -m tire_model_ros.demo.road_files writes it): the world's hfield and
      the in-process tires read it; '' writes the maneuver's own into a temporary folder
  markers (default /front_tires/markers,/rear_tires/markers): the tire nodes' MarkerArray
      topics the bag records (over DDS), comma-separated; '' = none

example:
  mujoco_sim_node --ros-args -p maneuver:=braking_in_turn -p plot:=out/mujoco.png
  python -m tire_model_ros.demo.mujoco_sim_node --ros-args -p wrench_source:=in_process
  python -m tire_model_ros.demo.mujoco_sim_node --ros-args -p wrench_source:=in_process \
      -p maneuver:=park_on_grade -p plot:=out/park_on_grade.png

exit status: 0 done (also after SIGINT or SIGTERM), 2 invalid parameters or no mujoco,
3 the tire nodes did not answer, 4 a wrench in an unknown frame.
"""

PARAMETERS = (('maneuver', 'step_steer'), ('wrench_source', 'dds'), ('tire', 'default'),
              ('transient', True), ('dt', 0.001), ('duration', 0.0), ('tire_namespace', ''),
              ('world_frame', 'odom'), ('slip_speed_floor', 1.0), ('settle_time', 0.5),
              ('bag', ''), ('plot', ''), ('step_timeout', 2.0), ('road_params', ''),
              ('markers', '/front_tires/markers,/rear_tires/markers'))


def check_parameters(get: dict[str, Any]) -> tuple[Any, Any]:
    """Validate the parameters; return (maneuver, tire). ValueError names the culprit."""
    if get['maneuver'] not in MANEUVERS:
        raise ValueError(f"maneuver = {get['maneuver']!r}: must be one of {sorted(MANEUVERS)}")
    if get['wrench_source'] not in SOURCES:
        raise ValueError(f"wrench_source = {get['wrench_source']!r}: must be one of "
                         f'{list(SOURCES)}')
    if not 0.0 < get['dt'] <= 0.01:
        raise ValueError(f"dt = {get['dt']}: must satisfy 0 < dt <= 0.01")
    for name in ('duration', 'settle_time'):
        if not get[name] >= 0.0:
            raise ValueError(f'{name} = {get[name]}: must be >= 0')
    if not (get['slip_speed_floor'] > 0.0 and get['step_timeout'] > 0.0):
        raise ValueError('slip_speed_floor and step_timeout must be > 0')
    if not get['world_frame']:
        raise ValueError("world_frame = '': must name a frame")
    bag = get['bag']
    if bag and bag.rstrip('/').endswith('.bag'):
        raise ValueError(f'bag = {bag!r}: a rosbag2 bag is a folder; give its name without '
                         'a .bag suffix')
    if bag and os.path.exists(bag):
        raise ValueError(f'bag = {bag!r}: already exists')
    if not isinstance(get['transient'], bool):
        raise ValueError(f"transient = {get['transient']!r}: must be true or false")
    tire = with_geometry(load_tire(get['tire']))
    if get['wrench_source'] == 'in_process' and not get['transient']:
        tire = tire.replace({'transient.longitudinal_stiffness': 0.0,
                             'transient.lateral_stiffness': 0.0})
    elif get['wrench_source'] == 'in_process':
        try:
            tire = with_transient(tire)
        except ValueError:
            print(f'mujoco_sim_node: tire {tire.name!r} gives no carcass stiffnesses '
                  '(tire.transient.*) and has no estimate: steady-state slip',
                  file=sys.stderr)
    if not tire['geometry.vertical_stiffness'] > 0.0:
        raise ValueError(f"tire {get['tire']!r}: tire.geometry.vertical_stiffness must be "
                         'given (> 0)')
    maneuver = MANEUVERS[get['maneuver']]()
    if get['duration'] > 0:
        from dataclasses import replace
        maneuver = replace(maneuver, duration=float(get['duration']))
    return maneuver, tire


def usage() -> str:
    """Return the ``--help`` text."""
    return USAGE.format(maneuvers=', '.join(sorted(MANEUVERS)), wheels=', '.join(FOUR_WHEELS))


def main(args: list[str] | None = None) -> int:
    """Run one maneuver in closed loop (tire nodes over DDS, or in process), then exit."""
    # no deadline after a signal: the run ends after its step, then writes its outputs
    return run(program_node('mujoco_sim'), args, name='mujoco_sim_node', usage=usage,
               work=_start, grace=None)


def _start(node: Any, executor: Any) -> int:
    """Check the parameters and build the car; run the maneuver; return the status."""
    try:
        get = program_parameters(node, PARAMETERS)
        maneuver, tire = check_parameters(get)
        params = CarParameters.for_tire(tire)
        road = maneuver_road(maneuver, get['road_params'])
        car = MujocoCar(params, get['dt'], maneuver.gravity, road)
    except Exception as exc:  # noqa: BLE001 - any bad parameter, or no mujoco
        print(f'mujoco_sim_node: {exc}', file=sys.stderr)
        return 2
    return _run(node, executor, get, maneuver, tire, params, car)


def _run(node: Any, executor: Any, get: dict[str, Any], maneuver: Any, tire: Any,
         params: CarParameters, car: MujocoCar) -> int:
    """Run the maneuver, print the summary, write the bag and the plot; return the status."""
    world = get['world_frame']
    markers: list[tuple[int, str, bytes]] = []
    if get['wrench_source'] == 'dds':
        step: StateLockstep | None = StateLockstep(
            node, executor, get['tire_namespace'], get['step_timeout'], world)
        source: Any = DdsWrenchSource(step, tire, get['slip_speed_floor'], get['dt'],
                                      car.road)
        record_markers(node, get['markers'], markers)
    else:
        step = None
        source = InProcessWrenchSource(tire, slip_speed_floor=get['slip_speed_floor'],
                                       dt=get['dt'], road=car.road)
    recorder = Recorder(source, world)
    odom: list[tuple[int, tuple]] = []
    publish = _odometry(node, world, odom)
    clock = _clock(node) if step is None else None

    def on_step(c: MujocoCar, state: Any, used: Any) -> bool:
        stamp = _stamp(state.t)
        if clock is not None:
            clock(stamp)
        publish(c, stamp)
        return REQUEST.requested

    wall = time.monotonic()
    try:
        if step is not None:
            step.wait_for_tire_nodes()
        h = simulate(maneuver, recorder, get['dt'], params=params, car=car, on_step=on_step)
    except StopRun:
        print('mujoco_sim_node: stopped before the first step', file=sys.stderr)
        return 0
    except NoAnswer as exc:
        print(f'mujoco_sim_node: {exc}', file=sys.stderr)
        return 3
    except WrongFrame as exc:
        print(f'mujoco_sim_node: {exc}', file=sys.stderr)
        return 4
    wall = time.monotonic() - wall
    if not len(h['t']):
        print('mujoco_sim_node: stopped before the first step', file=sys.stderr)
        return 0
    s = summary(h, maneuver, settle_time=get['settle_time'])
    stopped = ' (stopped by a signal)' if REQUEST.requested else ''
    print(f"maneuver {maneuver.name} ({get['wrench_source']}): {s['duration_s']:.3f} s "
          f"simulated in {wall:.2f} s (real-time factor {s['duration_s'] / wall:.2f})"
          f'{stopped}')
    for key, value in s.items():
        print(f'  {key}: {value:.4f}')
    for key, value in road_summary(h, maneuver, rest_time(h)).items():
        print(f'  {key}: {value:.4f}')
    if step is not None:
        print(f'  messages exchanged: {step.sent} states sent, {step.received} wrenches '
              f'received, {step.resent} states re-sent; wrench frames: {sorted(step.frames)}')
    if get['bag']:
        n = write_bag(get['bag'], recorder, odom, get['tire_namespace'], world, markers)
        print(f"  bag: {get['bag']} ({n} messages)")
    steering = None
    if maneuver.name == 'parking' and step is None:
        print('  steering-axis moment: in process the wheel-state path gives no turn slip '
              '(the tire nodes do: wrench_source dds)')
    elif maneuver.name == 'parking':   # with and without turn slip, the same states
        # the tire nodes run the .tir tire with its low-speed model off (scripts/demo.sh)
        shadow = (tire.replace({'evaluation_mode': 212})
                  if 'evaluation_mode' in tire.model.schema else tire)
        steering = steering_moment.steering_moments(
            shadow, recorder.stamps, recorder.states, recorder.wrenches, recorder.frames,
            world, get['slip_speed_floor'])
        n = min(len(h['t']), len(steering.t))     # the run's own time axis
        steering = steering_moment.SteeringMoments(h['t'][:n], steering.with_turn_slip[:n],
                                                   steering.without_turn_slip[:n])
        for line in steering_moment.summary_lines(steering, h['speed']):
            print(line)
    if get['plot']:
        write_plot(h, get['plot'], f"{maneuver.name} ({get['wrench_source']})",
                   rest_time(h), tire=tire, steering=steering)
        print(f"  plot: {get['plot']}")
    sys.stdout.flush()
    return 0


def _clock(node: Any) -> Any:
    """Return a function publishing ``/clock`` (the in-process mode has no lockstep)."""
    from rosgraph_msgs.msg import Clock
    pub, msg = node.create_publisher(Clock, '/clock', 10), Clock()

    def publish(stamp: int) -> None:
        msg.clock.sec, msg.clock.nanosec = divmod(stamp, NS)
        pub.publish(msg)
    return publish


def _odometry(node: Any, world: str, log: list[tuple[int, tuple]]) -> Any:
    """Return a function publishing the chassis as nav_msgs/Odometry on ``odom`` (logged)."""
    from nav_msgs.msg import Odometry

    from ..io.cdr import OdometryWriter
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


if __name__ == '__main__':
    sys.exit(main())
