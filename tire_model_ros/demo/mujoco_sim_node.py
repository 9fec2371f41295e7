"""
``mujoco_sim_node``: the MuJoCo car in lockstep with tire nodes in ``input: state`` mode.

It drives the 3-D car of :mod:`.mujoco_car` through a maneuver of :mod:`.mujoco_drivers`.
Each step (sim time t, stamp t + 1 s) it publishes ``/clock``, then for every wheel W the
state ``W/state`` (``nav_msgs/msg/Odometry``: ``header.frame_id`` the world frame, z up;
``child_frame_id`` the wheel link ``W_wheel``; pose = the wheel centre's position and
orientation in the world; twist = its linear and angular velocity in the wheel link frame,
REP 105), and waits for every ``W/wrench`` (``geometry_msgs/msg/WrenchStamped`` with the
same stamp: the force and torque to apply to the wheel body at the wheel centre, in the
frame its ``header.frame_id`` names, the wheel link or the world): :mod:`.mujoco_lockstep`.
It applies them with ``xfrc_applied`` (in world axes), steps, and publishes the chassis
on ``odom``. Its parameters and their check: :mod:`.mujoco_parameters`.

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

import sys
import time
from typing import Any

from . import steering_moment
from .lockstep import ClockPublisher, NoAnswer, stamp
from .marker_record import bag_rows, record_markers
from .mujoco_car import CarParameters, MujocoCar
from .mujoco_lockstep import chassis_odometry, StateLockstep, WrongFrame
from .mujoco_parameters import check_parameters, PARAMETERS, usage
from .mujoco_run import Recorder, rest_time, simulate, StopRun, summary
from .roads import maneuver_road, road_summary
from .wrench_sources import DdsWrenchSource, InProcessWrenchSource
from ..io.demo_bags import write_state_bag
from ..plots.demo_plot import write_mujoco_plot
from ..ros.parameters import program_parameters
from ..ros.runtime import program_node, run
from ..ros.shutdown import REQUEST


def main(args: list[str] | None = None) -> int:
    """Run one maneuver in closed loop (tire nodes over DDS, or in process), then exit."""
    # no deadline after a signal: the run ends after its step, then writes its outputs
    return run(program_node('mujoco_sim'), args, name='mujoco_sim_node', usage=usage,
               work=_run, grace=None)


def _run(node: Any, executor: Any) -> int:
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
    return _simulate(node, executor, get, maneuver, tire, params, car)


def _simulate(node: Any, executor: Any, get: dict[str, Any], maneuver: Any, tire: Any,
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
    publish = chassis_odometry(node, world, odom)
    clock = ClockPublisher(node) if step is None else None   # the lockstep publishes it

    def on_step(c: MujocoCar, state: Any, used: Any) -> bool:
        at = stamp(state.t)
        if clock is not None:
            clock(at)
        publish(c, at)
        return REQUEST.requested

    wall = time.monotonic()
    try:
        if step is not None:
            step.wait_for_tire_nodes()
        h = simulate(maneuver, recorder, get['dt'], params=params, car=car, on_step=on_step)
    except StopRun:
        print('mujoco_sim_node: stopped before the first step', file=sys.stderr)
        return 0
    except (NoAnswer, WrongFrame) as exc:   # no answer in time: 3; a wrench's frame: 4
        print(f'mujoco_sim_node: {exc}', file=sys.stderr)
        return 3 if isinstance(exc, NoAnswer) else 4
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
        n = write_state_bag(get['bag'], recorder.stamps, recorder.states, recorder.wrenches,
                            recorder.frames, odom, get['tire_namespace'], world,
                            bag_rows(markers))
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
        write_mujoco_plot(h, get['plot'], f"{maneuver.name} ({get['wrench_source']})",
                          rest_time(h), tire=tire, steering=steering)
        print(f"  plot: {get['plot']}")
    sys.stdout.flush()
    return 0


if __name__ == '__main__':
    sys.exit(main())
