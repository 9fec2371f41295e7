#!/usr/bin/env python3
"""
Benchmark tire_force_node against a raw rclpy pass-through relay, across processes.

Usage: ``python benchmarks/node_throughput.py [--duration S] [--rates 250,500,1000]
[--input slips|state] [--relay typed|serialized] [--tire PRESET_OR_FILE ...]``

Three processes per run, talking over real DDS on loopback: a source publishes each
wheel's kinematics (4 wheels) at a fixed rate per wheel, or as fast as it can (``max``);
the target answers; a sink counts the answers and measures latency as receive time minus
the stamp (the source's wall-clock send time). The target is the node, or a relay that
copies each Vector3Stamped's stamp into a WrenchStamped: ``--relay typed`` (the default)
with rclpy's message objects, as a user writes it, or ``--relay serialized`` with the
node's own reading and writing of serialized messages, i.e. the node without the tire
model. Each tick the source sends every wheel a load and a kinematics message, so the
input rate is 2 x 4 x rate; the relay subscribes to the loads too. The node and the relay
use the same executor (EventsExecutor, the same bounded spin loop) and reliable QoS,
depth 100. Prints a table: input messages handled per second (2 x answers), loss
(kinematics sent - answered) and latency p50/p99 in ms; at saturation also the input
messages the targets' own callbacks handled (the node's diagnostics counters, the relay's
count), and the target's CPU time (all its threads, from /proc) per handled input
message: the target is pinned to a CPU of its own, so at saturation its rate is 1 / (CPU
time per message), and the CPU time does not move with what the other processes and the
VM's neighbours do to the wall clock.

``--input state`` measures the node's wheel-state mode: the source publishes each wheel's
``nav_msgs/Odometry`` on ``W/state`` (no loads: the node takes the load from the
deflection), the node answers with the wrench at the wheel centre, and the relay copies
each Odometry's stamp and twist into a WrenchStamped; the input rate is then 4 x rate.

``--tire`` (repeatable) runs everything once per tire, a preset name or a tire file
(``.tir``, YAML), and ends with one table of the ratios of every tire side by side: the
node's CPU time per input message over the relay's, at saturation and paired (issue 27's
goals: ``--input state --relay serialized --tire default --tire
test/data/magic_formula/tir/MagicFormula61_Parameters.tir``).
"""

from __future__ import annotations

import argparse
import json
import math
import os
from pathlib import Path
import signal
import subprocess
import sys
import tempfile
import time

from tire_model_ros.core.wheels import FOUR_WHEELS

WHEELS = list(FOUR_WHEELS)
QOS_DEPTH = 100
#: the wheel state every source message carries: rolling at 20 m/s, 4 kN on the road
STATE = ((0.0, 0.0, 0.3208), (0.0, 0.0, 0.0, 1.0), (20.0, -0.5, 0.0), (0.0, 60.0, 0.0))


def _qos():
    from rclpy.qos import QoSProfile, ReliabilityPolicy
    return QoSProfile(depth=QOS_DEPTH, reliability=ReliabilityPolicy.RELIABLE)


def _spin(node, until=None):
    """Spin as the node does: bounded spin_until_future_complete calls (see node.py)."""
    import rclpy
    from rclpy.experimental import EventsExecutor
    from rclpy.task import Future
    executor = EventsExecutor()
    executor.add_node(node)
    try:
        while rclpy.ok() and (until is None or time.monotonic() < until):
            executor.spin_until_future_complete(Future(), timeout_sec=0.05)
    except (KeyboardInterrupt, Exception):  # noqa: BLE001 - shutdown by signal
        pass
    finally:
        executor.remove_node(node)
        node.destroy_node()
        rclpy.try_shutdown()


def relay(result: str, prefix: str = '', kind: str = 'typed', mode: str = 'slips') -> None:
    """
    Run a raw rclpy pass-through: Vector3Stamped in, WrenchStamped out.

    It fills what the node fills (stamp, frame_id, six numbers), so that the comparison
    measures the node's work and not the size of its messages. On exit it writes how many
    input messages its callbacks handled. ``prefix`` is put before its output topics.
    ``kind`` ``typed`` is the pass-through an rclpy user writes, with rclpy's message
    objects; ``serialized`` reads and writes the bytes with the node's own codec
    (``tire_model_ros.io.cdr``): the node's message handling without the tire model.
    ``mode`` ``state``: Odometry in (W/state), its stamp and twist out.
    """
    from geometry_msgs.msg import Vector3Stamped, WrenchStamped
    import rclpy
    rclpy.init()
    node = rclpy.create_node('relay')
    handled = [0]
    for w in WHEELS:
        pub = node.create_publisher(WrenchStamped, f'{prefix}{w}/wrench', _qos())
        last = {'z': 0.0}
        if mode == 'state':
            _state_relay(node, w, pub, handled, kind)
            continue
        if kind == 'serialized':
            _serialized_relay(node, w, pub, last, handled)
            continue
        out = WrenchStamped()
        out.header.frame_id = f'{w}_tire'

        def cb(msg, pub=pub, out=out, last=last):
            handled[0] += 1
            out.header.stamp = msg.header.stamp
            v = msg.vector
            f, t = out.wrench.force, out.wrench.torque
            f.x, f.y, f.z, t.x, t.y, t.z = v.x, v.y, last['z'], v.z, 0.0, 0.0
            pub.publish(out)
        node.create_subscription(Vector3Stamped, f'{w}/kinematics', cb, _qos())

        def on_load(m, last=last):
            handled[0] += 1
            last['z'] = m.wrench.force.z

        node.create_subscription(WrenchStamped, f'{w}/load', on_load, _qos())
    _spin(node)
    Path(result).write_text(json.dumps(handled[0]))


def _serialized_relay(node, wheel: str, pub, last: dict, handled: list) -> None:
    from geometry_msgs.msg import Vector3Stamped, WrenchStamped
    from tire_model_ros.io import cdr
    read_kin, read_load = cdr.read_vector3_stamped, cdr.read_wrench_stamped_force_z
    write = cdr.WrenchStampedWriter(f'{wheel}_tire')

    def cb(data):
        handled[0] += 1
        sec, nanosec, x, y, z = read_kin(data)
        pub.publish(write(sec, nanosec, x, y, last['z'], z, 0.0, 0.0))
    node.create_subscription(Vector3Stamped, f'{wheel}/kinematics', cb, _qos(), raw=True)

    def on_load(data):
        handled[0] += 1
        last['z'] = read_load(data)[2]
    node.create_subscription(WrenchStamped, f'{wheel}/load', on_load, _qos(), raw=True)


def _state_relay(node, wheel: str, pub, handled: list, kind: str) -> None:
    from geometry_msgs.msg import WrenchStamped
    from nav_msgs.msg import Odometry
    if kind == 'serialized':
        from tire_model_ros.io import cdr
        write = cdr.WrenchStampedWriter(f'{wheel}_link')

        def raw_cb(data):
            handled[0] += 1
            m = cdr.read_odometry(data)
            pub.publish(write(m.sec, m.nanosec, *m.linear, *m.angular))
        node.create_subscription(Odometry, f'{wheel}/state', raw_cb, _qos(), raw=True)
        return
    out = WrenchStamped()
    out.header.frame_id = f'{wheel}_link'

    def cb(msg):
        handled[0] += 1
        out.header = msg.header
        v, a = msg.twist.twist.linear, msg.twist.twist.angular
        f, t = out.wrench.force, out.wrench.torque
        f.x, f.y, f.z, t.x, t.y, t.z = v.x, v.y, v.z, a.x, a.y, a.z
        pub.publish(out)
    node.create_subscription(Odometry, f'{wheel}/state', cb, _qos())


def sink(result: str, duration: float, prefixes: str = '') -> None:
    """
    Count wrenches per wheel and record latency until SIGINT; write JSON to result.

    ``prefixes``: comma-separated extra topic prefixes to subscribe to as well (the
    paired run's relay publishes under ``relay/``).
    """
    from geometry_msgs.msg import WrenchStamped
    import rclpy
    rclpy.init()
    node = rclpy.create_node('sink')
    lat: list[int] = []
    answered: dict[str, int] = {}   # prefix -> wrenches received

    def answer(prefix):
        answered[prefix] = 0

        def cb(msg):
            answered[prefix] += 1
            st = msg.header.stamp
            lat.append(time.time_ns() - (st.sec * 1_000_000_000 + st.nanosec))
        return cb
    subs = [node.create_subscription(WrenchStamped, f'{p}{w}/wrench', answer(p), _qos())
            for p in [''] + [x for x in prefixes.split(',') if x] for w in WHEELS]
    totals: dict[str, int] = {}  # the node's own input counters, from its diagnostics

    def on_diag(arr):
        for st in arr.status:
            kv = {x.key: x.value for x in st.values}
            if 'kinematics_in' in kv:
                totals[st.name] = (int(kv['kinematics_in']) + int(kv['loads_in'])
                                   + int(kv.get('states_in', 0)))
    from diagnostic_msgs.msg import DiagnosticArray
    node.create_subscription(DiagnosticArray, '/diagnostics', on_diag, 10)
    ready = Path(result + '.ready')
    while not all(s.get_publisher_count() for s in subs):
        rclpy.spin_once(node, timeout_sec=0.05)
    ready.write_text('ok')
    _spin(node, until=time.monotonic() + duration + 25.0)   # or SIGINT, after the drain
    Path(result).write_text(json.dumps({'lat': lat, 'handled': sum(totals.values()),
                                        'answered': answered}))


def _publish_for(result: str, rate: float, duration: float, tick) -> None:
    """
    Call ``tick`` (it publishes once per wheel, returns the messages sent) for ``duration``.

    At ``rate`` Hz, or as fast as it goes at 0; then write the count and the time taken to
    ``result`` (JSON) and give the messages in flight a second to arrive.
    """
    sent = 0
    start = time.perf_counter()
    end = start + duration
    period = 1.0 / rate if rate else 0.0
    due = start
    while True:
        now = time.perf_counter()
        if now >= end:
            break
        if period:
            if now < due:
                continue
            due += period
        sent += tick()
    Path(result).write_text(json.dumps({'sent': sent, 'seconds': time.perf_counter() - start}))
    time.sleep(1.0)


def state_source(result: str, rate: float, duration: float) -> None:
    """Publish every wheel's state (nav_msgs/Odometry) at ``rate`` Hz each (0 = max)."""
    from nav_msgs.msg import Odometry
    import rclpy
    rclpy.init()
    node = rclpy.create_node('source')
    pubs = [node.create_publisher(Odometry, f'{w}/state', _qos()) for w in WHEELS]
    while not all(p.get_subscription_count() for p in pubs):
        rclpy.spin_once(node, timeout_sec=0.05)
    time.sleep(0.5)
    msg = Odometry()
    msg.header.frame_id, msg.child_frame_id = 'world', 'wheel_link'
    (px, py, pz), (qx, qy, qz, qw), (vx, vy, vz), (wx, wy, wz) = STATE
    p, q = msg.pose.pose.position, msg.pose.pose.orientation
    p.x, p.y, p.z, q.x, q.y, q.z, q.w = px, py, pz, qx, qy, qz, qw
    v, a = msg.twist.twist.linear, msg.twist.twist.angular
    v.x, v.y, v.z, a.x, a.y, a.z = vx, vy, vz, wx, wy, wz

    def tick() -> int:
        msg.header.stamp.sec, msg.header.stamp.nanosec = divmod(time.time_ns(), 1_000_000_000)
        for pub in pubs:
            pub.publish(msg)
        return len(pubs)

    _publish_for(result, rate, duration, tick)
    node.destroy_node()
    rclpy.try_shutdown()


def source(result: str, rate: float, duration: float) -> None:
    """Publish every wheel's load and kinematics at ``rate`` Hz each (0 = max)."""
    from geometry_msgs.msg import Vector3Stamped, WrenchStamped
    import rclpy
    rclpy.init()
    node = rclpy.create_node('source')
    kin = [node.create_publisher(Vector3Stamped, f'{w}/kinematics', _qos()) for w in WHEELS]
    loads = [node.create_publisher(WrenchStamped, f'{w}/load', _qos()) for w in WHEELS]
    while not all(p.get_subscription_count() for p in kin):
        rclpy.spin_once(node, timeout_sec=0.05)
    load = WrenchStamped()
    load.wrench.force.z = 4000.0
    for p in loads:
        p.publish(load)
    time.sleep(0.5)  # a first load everywhere before the clock starts (not measured)
    msg = Vector3Stamped()
    msg.vector.x, msg.vector.y = -0.02, 0.03

    def tick() -> int:
        msg.header.stamp.sec, msg.header.stamp.nanosec = divmod(time.time_ns(), 1_000_000_000)
        load.header.stamp = msg.header.stamp
        for pl, pk in zip(loads, kin):
            pl.publish(load)
            pk.publish(msg)
        return len(kin)

    _publish_for(result, rate, duration, tick)
    node.destroy_node()
    rclpy.try_shutdown()


def _start(args: list[str], env: dict, cpu: int | None = None) -> subprocess.Popen:
    proc = subprocess.Popen(args, env=env, stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL)
    if cpu is not None:
        os.sched_setaffinity(proc.pid, {cpu})
    return proc


# With two or more CPUs the target gets CPU 1 to itself and the source and sink share
# CPU 0: the measurement is the target's capacity, not the scheduler's luck.
_PIN = len(os.sched_getaffinity(0)) >= 2
TARGET_CPU, DRIVER_CPU = (1, 0) if _PIN else (None, None)


#: The node as both kinds of run start it: reliable QoS of the benchmark's depth, no
#: staleness check, diagnostics (its input counters) four times a second.
def node_command(executor: str, mode: str = 'slips', tire: str = '') -> list[str]:
    """
    Return the node's command line for the benchmark with ``executor`` and ``mode``.

    ``tire``: a preset name, a tire file (a path that exists), or '' for the node's default.
    """
    tire_args = []
    if tire and Path(tire).exists():
        tire_args = ['-p', f'tire_file:={Path(tire).resolve()}']
    elif tire:
        tire_args = ['-p', f'tire_preset:={tire}']
    return [str(Path(sys.executable).parent / 'tire_force_node'), '--ros-args',
            '-p', 'max_load_age:=0.0', '-p', 'qos.input.reliability:=reliable',
            '-p', f'qos.input.depth:={QOS_DEPTH}', '-p', f'qos.output.depth:={QOS_DEPTH}',
            '-p', 'diagnostics_period:=0.25', '-p', f'executor:={executor}',
            '-p', f'input:={mode}', *tire_args]


def _rss_mb(pid: int) -> tuple[float, float]:
    """Resident memory of a process now and at its peak [MB] (Linux /proc)."""
    fields = dict(line.split(':', 1) for line in
                  Path(f'/proc/{pid}/status').read_text().splitlines() if ':' in line)
    return (int(fields['VmRSS'].split()[0]) / 1024, int(fields['VmHWM'].split()[0]) / 1024)


def _cpu_seconds(pid: int) -> float:
    """User + system CPU time of a process, all threads [s] (Linux /proc)."""
    fields = Path(f'/proc/{pid}/stat').read_text().rsplit(')', 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf('SC_CLK_TCK')


def _drain(*targets: subprocess.Popen) -> None:
    """
    Wait until the targets have worked off their backlog: their CPU time stops growing.

    At least 1 s, at most 15 s; a target is idle when it uses under 4 % of a CPU.
    """
    time.sleep(1.0)
    for _ in range(60):
        before = [_cpu_seconds(t.pid) for t in targets]
        time.sleep(0.25)
        if all(_cpu_seconds(t.pid) - b < 0.01 for t, b in zip(targets, before)):
            return


def _node_handled(sink_result: dict, mode: str) -> int:
    """
    Return the input messages the node handled.

    With input state every state the benchmark sends is served, so the wrenches the sink
    received count them exactly; the node's diagnostics counters (its timer's last report)
    lag behind when it is saturated, by seconds with a slow tire model. With input slips,
    the loads have no answer: the diagnostics counters.
    """
    if mode == 'state':
        return sink_result['answered']['']
    return sink_result['handled']


def _wait_ready(res_sink: str, sink_proc: subprocess.Popen, *targets: subprocess.Popen
                ) -> None:
    """Wait for the sink to see every publisher; exit if a target died (e.g. a bad tire)."""
    while not Path(res_sink + '.ready').exists():
        dead = [t for t in targets if t.poll() is not None]
        if dead:
            sink_proc.kill()
            for t in targets:
                t.kill()
            sys.exit(f'a target exited before serving (exit code {dead[0].returncode}): '
                     f'{" ".join(dead[0].args)}')
        time.sleep(0.05)


def run_one(target: str, rate: float, duration: float, tmp: Path, env: dict,
            relay_kind: str = 'typed', executor: str = 'events', mode: str = 'slips',
            tire: str = '') -> dict:
    """One measurement: start target, sink and source; return the numbers."""
    me = [sys.executable, __file__]
    if target == 'node':
        tproc = _start(node_command(executor, mode, tire), env, TARGET_CPU)
    tmp.mkdir(exist_ok=True)
    res_sink, res_src = str(tmp / f'{target}{rate}.sink'), str(tmp / f'{target}{rate}.src')
    res_target = str(tmp / f'{target}{rate}.target')
    if target == 'relay':
        tproc = _start(me + ['relay', res_target, '', relay_kind, mode], env, TARGET_CPU)
    sproc = _start(me + ['sink', res_sink, str(duration)], env, DRIVER_CPU)
    _wait_ready(res_sink, sproc, tproc)
    cpu0 = _cpu_seconds(tproc.pid)
    role = 'state_source' if mode == 'state' else 'source'
    src = _start(me + [role, res_src, str(rate), str(duration)], env, DRIVER_CPU)
    src.wait()
    rss, peak_rss = _rss_mb(tproc.pid)
    _drain(tproc)
    cpu = _cpu_seconds(tproc.pid) - cpu0
    sproc.send_signal(signal.SIGINT)
    sproc.wait(30)
    tproc.send_signal(signal.SIGINT)
    tproc.wait(30)
    sent = json.loads(Path(res_src).read_text())
    got = json.loads(Path(res_sink).read_text())
    lat = sorted(got['lat'])
    n = len(lat)
    handled = (json.loads(Path(res_target).read_text()) if target == 'relay' else
               _node_handled(got, mode))

    def pct(p: float) -> float:
        return lat[min(n - 1, int(p * n))] * 1e-6 if n else float('nan')
    inputs = 1 if mode == 'state' else 2     # input messages per answer
    return {'target': target, 'rate': rate, 'sent': sent['sent'], 'answered': n,
            'per_s': n / sent['seconds'], 'inputs_per_s': inputs * n / sent['seconds'],
            'loss': sent['sent'] - n, 'handled_per_s': handled / sent['seconds'],
            'cpu_us_per_input': cpu / handled * 1e6 if handled else float('nan'),
            'p50_ms': pct(0.5), 'p99_ms': pct(0.99), 'rss_mb': rss, 'peak_rss_mb': peak_rss}


def run_paired(duration: float, tmp: Path, env: dict, relay_kind: str = 'typed',
               executor: str = 'events', mode: str = 'slips', tire: str = '') -> dict:
    """
    Node and relay at once, on one CPU, fed the same saturating stream.

    Both targets share the target CPU (the scheduler gives each about half) and see the
    same messages at the same moments, so the VM's noise hits both alike; each one's
    capacity is the input messages its callbacks handled per second of its own CPU time.
    """
    me = [sys.executable, __file__]
    tmp.mkdir(exist_ok=True)
    res_sink, res_src, res_relay = (str(tmp / n) for n in ('sink', 'src', 'relay'))
    node = _start(node_command(executor, mode, tire), env, TARGET_CPU)
    rel = _start(me + ['relay', res_relay, 'relay/', relay_kind, mode], env, TARGET_CPU)
    sproc = _start(me + ['sink', res_sink, str(duration), 'relay/'], env, DRIVER_CPU)
    _wait_ready(res_sink, sproc, node, rel)
    cpu0 = {'node': _cpu_seconds(node.pid), 'relay': _cpu_seconds(rel.pid)}
    role = 'state_source' if mode == 'state' else 'source'
    src = _start(me + [role, res_src, '0', str(duration)], env, DRIVER_CPU)
    src.wait()
    _drain(node, rel)
    cpu = {'node': _cpu_seconds(node.pid) - cpu0['node'],
           'relay': _cpu_seconds(rel.pid) - cpu0['relay']}
    sproc.send_signal(signal.SIGINT)
    sproc.wait(30)
    for proc in (node, rel):
        proc.send_signal(signal.SIGINT)
        proc.wait(30)
    handled = {'node': _node_handled(json.loads(Path(res_sink).read_text()), mode),
               'relay': json.loads(Path(res_relay).read_text())}
    return {t: {'handled': handled[t], 'cpu': cpu[t],
                'per_cpu_s': handled[t] / cpu[t] if cpu[t] else float('nan')}
            for t in ('node', 'relay')}


def main() -> int:
    """Run every measurement and print the tables."""
    if len(sys.argv) > 1 and sys.argv[1] in ('relay', 'sink', 'source', 'state_source'):
        role, rest = sys.argv[1], sys.argv[2:]
        {'relay': lambda: relay(rest[0], *rest[1:4]),
         'sink': lambda: sink(rest[0], float(rest[1]), *rest[2:3]),
         'source': lambda: source(rest[0], float(rest[1]), float(rest[2])),
         'state_source': lambda: state_source(rest[0], float(rest[1]),
                                              float(rest[2]))}[role]()
        return 0
    parser = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    parser.add_argument('--duration', type=float, default=4.0, help='seconds per run')
    parser.add_argument('--rates', default='250,500,1000', help='Hz per wheel')
    parser.add_argument('--repeat', type=int, default=5,
                        help='saturation runs per target, alternating relay and node')
    parser.add_argument('--paired', type=int, default=7,
                        help='paired saturation runs (node and relay at once on one CPU)')
    parser.add_argument('--executor', choices=('single', 'events'), default='events',
                        help="the node's executor (its default: events)")
    parser.add_argument('--input', choices=('slips', 'state'), default='slips',
                        help="the node's input: slips (W/kinematics and W/load) or state "
                        '(W/state, nav_msgs/Odometry; the load from the deflection)')
    parser.add_argument('--relay', choices=('typed', 'serialized'), default='typed',
                        help="the relay: rclpy's message objects (what a user writes; the "
                        "default) or serialized bytes through the node's codec")
    parser.add_argument('--tire', action='append', default=None,
                        help="the node's tire: a preset name or a tire file (.tir, YAML); "
                        "repeat it to measure several in one run (default: the node's)")
    args = parser.parse_args()
    env = dict(os.environ, ROS_AUTOMATIC_DISCOVERY_RANGE='LOCALHOST',
               ROS_DOMAIN_ID=os.environ.get('ROS_DOMAIN_ID', str(100 + os.getpid() % 100)))
    summary = [(tire, *_measure(args, env, tire)) for tire in (args.tire or [''])]
    print(f'\n| tire (input {args.input}, relay {args.relay}) | node / relay CPU per input '
          'message, saturation (median) | node / relay CPU per input message, paired '
          '(median) | node CPU per input message [us] |')
    print('|---|---|---|---|')
    for tire, sat, paired, node_us in summary:
        print(f"| {tire or 'node default'} | {sat:.2f} | {paired:.2f} | {node_us:.1f} |")
    return 0


def _measure(args: argparse.Namespace, env: dict, tire: str) -> tuple[float, float, float]:
    """
    Run the rate and saturation runs and the paired ones for one tire; print them.

    Returns the medians (node / relay CPU per input at saturation, the same paired, the
    node's CPU per input at saturation [us]); NaN where not measured.
    """
    if tire:
        print(f'\n== tire: {tire}', flush=True)
    rates = [float(r) for r in args.rates.split(',') if r] + [0.0] * args.repeat
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for i, rate in enumerate(rates):
            for target in ('relay', 'node'):
                rows.append(run_one(target, rate, args.duration, Path(tmp) / str(i), env,
                                    args.relay, args.executor, args.input, tire))
                r = rows[-1]
                print(f"{r['target']:>6} {('max' if not rate else f'{rate:g} Hz'):>8}: "
                      f"{r['inputs_per_s']:8.0f} input msg/s handled, loss {r['loss']}, "
                      f"p50 {r['p50_ms']:.2f} ms, p99 {r['p99_ms']:.2f} ms, "
                      f"{r['cpu_us_per_input']:.1f} us CPU per input, RSS "
                      f"{r['rss_mb']:.0f} MB (peak {r['peak_rss_mb']:.0f})", flush=True)
    print(f'\nrelay: {args.relay}; node executor: {args.executor}; input: {args.input}; '
          f"tire: {tire or 'the node default'}")
    inputs = 'state' if args.input == 'state' else 'load + kinematics'
    print(f'\n| rate per wheel (4 wheels, {inputs}) | target | input msg/s handled '
          '| kinematics lost | latency p50 [ms] | p99 [ms] | RSS at the end [MB] | peak RSS '
          '[MB] |')
    print('|---|---|---|---|---|---|---|---|')
    for r in rows:
        rate = 'saturation' if not r['rate'] else f"{r['rate']:g} Hz"
        print(f"| {rate} | {r['target']} | {r['inputs_per_s']:.0f} | {r['loss']} of "
              f"{r['sent']} | {r['p50_ms']:.2f} | {r['p99_ms']:.2f} | {r['rss_mb']:.0f} | "
              f"{r['peak_rss_mb']:.0f} |")
    sat = node_us = paired = math.nan
    relay_sat = [r['per_s'] for r in rows if not r['rate'] and r['target'] == 'relay']
    if relay_sat:
        sat, node_us = _print_saturation(rows, relay_sat, 1 if args.input == 'state' else 2)
    if args.paired:
        paired = _paired(args, env, tire)
    return sat, paired, node_us


def _median(values: list[float]) -> float:
    values = sorted(values)
    return values[len(values) // 2] if values else math.nan


def _print_saturation(rows: list[dict], relay_sat: list[float],
                      inputs: int = 2) -> tuple[float, float]:
    """Print the saturation ratios; return node / relay CPU per input and node's [us]."""
    node_sat = [r['per_s'] for r in rows if not r['rate'] and r['target'] == 'node']
    ratios = sorted(n / r for n, r in zip(node_sat, relay_sat))
    relay_h = [r['handled_per_s'] for r in rows if not r['rate'] and r['target'] == 'relay']
    node_h = [r['handled_per_s'] for r in rows if not r['rate'] and r['target'] == 'node']
    h_ratios = sorted(n / r for n, r in zip(node_h, relay_h))
    print(f"\nnode / relay at saturation, run by run: {', '.join(f'{x:.2f}' for x in ratios)}"
          f'; median {_median(ratios):.2f}; median rates: relay '
          f'{inputs * _median(relay_sat):.0f}, node {inputs * _median(node_sat):.0f} '
          'input msg/s')
    print("input messages handled per second by the targets' own callbacks (node: its "
          f"diagnostics counters), run by run: {', '.join(f'{x:.2f}' for x in h_ratios)}; "
          f'median {_median(h_ratios):.2f}; median rates: relay {_median(relay_h):.0f}, '
          f'node {_median(node_h):.0f} input msg/s')
    relay_c = [r['cpu_us_per_input'] for r in rows if not r['rate'] and r['target'] == 'relay']
    node_c = [r['cpu_us_per_input'] for r in rows if not r['rate'] and r['target'] == 'node']
    c_ratios = sorted(r / n for n, r in zip(node_c, relay_c))
    print('capacity at saturation, relay CPU per input / node CPU per input, run by run: '
          f"{', '.join(f'{x:.2f}' for x in c_ratios)}; median {_median(c_ratios):.2f}"
          f'; median CPU per input message: relay {_median(relay_c):.1f} us, '
          f'node {_median(node_c):.1f} us')
    return _median([n / r for n, r in zip(node_c, relay_c)]), _median(node_c)


def _paired(args: argparse.Namespace, env: dict, tire: str = '') -> float:
    """Run the paired saturation measurements, print them; return node / relay CPU per input."""
    with tempfile.TemporaryDirectory() as tmp:
        runs = [run_paired(args.duration, Path(tmp) / f'p{i}', env, args.relay, args.executor,
                           args.input, tire) for i in range(args.paired)]
    pairs = [p for p in runs if p['node']['handled'] and p['relay']['handled']]
    if len(pairs) < len(runs):
        print(f'paired: {len(runs) - len(pairs)} run(s) without counts (a target not '
              'matched in time), left out')
    cap = sorted(p['node']['per_cpu_s'] / p['relay']['per_cpu_s'] for p in pairs)
    cnt = sorted(p['node']['handled'] / p['relay']['handled'] for p in pairs)
    for p in pairs:
        print('paired: ' + ', '.join(
            f"{t} {p[t]['handled']} inputs in {p[t]['cpu']:.2f} s CPU "
            f"({p[t]['per_cpu_s']:.0f} per CPU second)" for t in ('relay', 'node')))
    print('paired saturation (one CPU shared, same stream), node / relay input messages '
          f"handled per CPU second, run by run: {', '.join(f'{x:.2f}' for x in cap)}; "
          f'median {_median(cap):.2f}; handled counts node / relay: median '
          f'{_median(cnt):.2f}')
    return _median([p['relay']['per_cpu_s'] / p['node']['per_cpu_s'] for p in pairs])


if __name__ == '__main__':
    sys.exit(main())
