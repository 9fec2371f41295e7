#!/usr/bin/env python3
"""
How many wheels one core serves: N tire nodes of 4 wheels each, wheel states at 500 Hz.

Usage: ``python benchmarks/fleet.py [--duration 30] [--max-nodes 16]
[--model salaani|mf61|both] [--quick S]``

A fleet of N cars over real DDS on this machine: N ``tire_force_node`` processes
(``input: state``, 4 wheels each, in the namespaces ``car0`` ... ``car<N-1>``, started as
``node_throughput.py`` starts the node) and one driver process in the simulator's place.
Every tick (500 Hz) the driver publishes each wheel's ``nav_msgs/Odometry`` as
``mujoco_sim_node`` does (serialized by the package's ``OdometryWriter``, ``header.frame_id``
``odom``, ``child_frame_id`` ``W_wheel``): the wheel centre at the height where the tire
under test carries 4 kN, moving forward at 20 m/s, sliding sideways at 0.5 m/s, spinning
freely, stamped with the send time. It counts every wheel's wrenches and does not wait
for them (a simulation running in real time, open loop): a state whose wrench never comes
is lost. The models: ``salaani``, the default preset (transient slip on: its carcass
stiffnesses), and ``mf61``, the MF 6.1 example tyre of MFeval
(``test/data/magic_formula/tir/MagicFormula61_Parameters.tir``; transient slip on too,
over the file's own carcass: its LONGITUDINAL_STIFFNESS and LATERAL_STIFFNESS).

A trial at N: N nodes run (the running ones are kept from the previous trial of the same
model, the missing ones started, the extra ones stopped); the driver waits until every
state topic has its node and every wrench topic its publisher, then sends states until
every wheel has answered once (the warm-up, not counted: the whole path is matched, end to
end), then sends for the window. Afterwards it waits until every state is answered or no
answer came for 2 s. A state is lost if its wrench does not come within 0.1 s (the time
after which ``mujoco_sim_node`` sends a state again): lost = sent - answered in time, per
wheel; the late answers are counted too. A node that keeps up answers within a few ms; one
that falls behind by a per cent is a tenth of a second behind within 10 s, even though its
input history (keep all) would hold seconds of states before DDS dropped one.

The search, per model: a probe (a short window) at N = 1 measures the CPU one node and its
share of the driver take; probes then start at the N those would fill the CPUs with, step
N up while no state is lost and, when some are, down to the N the states answered in time
would have served (at least one lower), until the lossless and the lossy N are
neighbours; the largest lossless N is then confirmed over the full window (one lower if
it loses states).

Printed per trial and in a final table per model: N, wheels, wheels per core (wheels / the
CPUs this process may run on, ``os.sched_getaffinity``: the driver shares them), states/s
answered in time, states lost, latency p99 (receive time minus stamp), the nodes' CPU per
state (all their threads, from /proc) and the wheels at 500 Hz one core of it serves, the
driver's CPU per state with the part its publishing takes (its thread time around the
publish calls; the rest is receiving and counting the wrenches).

It runs in a ``ROS_DOMAIN_ID`` of its own unless one is set, with discovery on localhost
unless ``ROS_AUTOMATIC_DISCOVERY_RANGE`` says otherwise. On SIGINT or SIGTERM it stops
every process it started and exits with status 130.
"""

from __future__ import annotations

import argparse
from array import array
import json
import math
import os
from pathlib import Path
import signal
import struct
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

from node_throughput import _cpu_seconds, node_command, QOS_DEPTH  # noqa: E402
from tire_model_ros.core.wheels import FOUR_WHEELS  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
MF_TIRE = ROOT / 'test' / 'data' / 'magic_formula' / 'tir' / 'MagicFormula61_Parameters.tir'
#: model key -> (what the table calls it, the node's extra parameters)
MODELS = {
    'salaani': ('Salaani, default preset, transient on', []),
    'mf61': ('MF 6.1 example tyre, transient on', ['-p', f'tire_file:={MF_TIRE}']),
}
NS = 1_000_000_000
RATE = 500.0          #: states per second per wheel
LOAD = 4000.0         #: the normal load the wheel centre's height gives [N]
SPEED, SIDE = 20.0, -0.5   #: the wheel centre's forward and lateral velocity [m/s]
#: wheel centres of a car in its own frame [m] (x forward, y left), FOUR_WHEELS order
WHEEL_XY = ((1.3, 0.8), (1.3, -0.8), (-1.3, 0.8), (-1.3, -0.8))
QUIET = 2.0           #: after the window: no answer for this long ends the wait [s]
DEADLINE = 0.1        #: a wrench later than this after its state's stamp is too late [s]
PROBE = 5.0           #: the probes' window [s]
MAX_PROBES = 8        #: probes per model after the first, at most
_STAMP = struct.Struct('<iI')   # header.stamp after the 4-byte CDR encapsulation


def wheel_state(model: str) -> dict:
    """
    Return the wheel centre's height [m] and spin [rad/s] at ``LOAD`` for ``model``'s tire.

    From the tire's unloaded radius R0, vertical stiffness C_z and rolling radius factor
    f: deflection delta = LOAD / C_z, height R0 - delta, free rolling at SPEED / (R0 - f
    delta).
    """
    from tire_model_ros import DEFAULT_PRESET, load_preset, load_tire
    tire = load_preset(DEFAULT_PRESET) if model == 'salaani' else load_tire(MF_TIRE)
    flat = tire.to_flat()
    r0, cz = flat['geometry.unloaded_radius'], flat['geometry.vertical_stiffness']
    delta = LOAD / cz
    return {'z': r0 - delta, 'spin': SPEED / (r0 - flat['geometry.rolling_radius_factor']
                                              * delta)}


# ---------------------------------------------------------------- the driver process


class Driver:
    """The simulator's side: publishes every car's wheel states, counts the wrenches."""

    def __init__(self, cars: int, state: dict) -> None:
        from geometry_msgs.msg import WrenchStamped
        from nav_msgs.msg import Odometry
        import rclpy
        from rclpy.experimental import EventsExecutor
        from rclpy.qos import QoSProfile, ReliabilityPolicy
        from rclpy.task import Future
        from tire_model_ros.io.cdr import OdometryWriter
        qos = QoSProfile(depth=QOS_DEPTH, reliability=ReliabilityPolicy.RELIABLE)
        self.rclpy, self.never = rclpy, Future()
        self.node = rclpy.create_node('fleet_driver')
        self.executor = EventsExecutor()
        self.executor.add_node(self.node)
        self.state = state
        self.writers = [OdometryWriter('odom', f'{w}_wheel') for w in FOUR_WHEELS]
        topics = [f'/car{i}/{w}' for i in range(cars) for w in FOUR_WHEELS]
        #: pubs[j]: wheel j of every car (the cars share each tick's bytes of wheel j)
        self.pubs = [[self.node.create_publisher(Odometry, f'/car{i}/{w}/state', qos)
                      for i in range(cars)] for w in FOUR_WHEELS]
        self.answered = [0] * len(topics)     # in time, per wheel
        self.late = [0] * len(topics)
        self.seen = [False] * len(topics)
        self.lat = array('q')
        self.t0 = 1 << 62      # stamps from here on are the window's [ns]
        self.warm = 0          # stamps from here on are the warm-up's current round [ns]
        self.last = time.monotonic()
        self.subs = [self.node.create_subscription(
            WrenchStamped, f'{t}/wrench', self._counter(k), qos, raw=True)
            for k, t in enumerate(topics)]
        self.ticks = 0
        self.publish_cpu = 0.0

    def _counter(self, k: int):
        def count(data: bytes) -> None:
            sec, nsec = _STAMP.unpack_from(data, 4)
            stamp = sec * NS + nsec
            if stamp >= self.warm:
                self.seen[k] = True
            if stamp >= self.t0:
                lat = time.time_ns() - stamp
                if lat <= DEADLINE * NS:
                    self.answered[k] += 1
                else:
                    self.late[k] += 1
                self.lat.append(lat)
                self.last = time.monotonic()
        return count

    def spin(self, seconds: float) -> None:
        """Handle the wrenches that arrive within ``seconds``."""
        self.executor.spin_until_future_complete(self.never, timeout_sec=max(seconds, 0.0))
        if not self.rclpy.ok():
            raise KeyboardInterrupt

    def wait_for_matches(self, timeout: float = 60.0) -> None:
        """Wait until every state topic has a subscriber and every wrench topic a publisher."""
        end = time.monotonic() + timeout
        while not (all(p.get_subscription_count() for ps in self.pubs for p in ps)
                   and all(s.get_publisher_count() for s in self.subs)):
            if time.monotonic() > end:
                raise TimeoutError(f'not every tire node matched within {timeout:g} s')
            self.spin(0.05)

    def tick(self, stamp: int) -> None:
        """Publish every car's four wheel states of one tick, stamped ``stamp`` [ns]."""
        t0 = time.thread_time()
        sec, nsec = divmod(stamp, NS)
        travelled = SPEED * (stamp % (1000 * NS)) / NS
        z, spin = self.state['z'], self.state['spin']
        for (x, y), write, pubs in zip(WHEEL_XY, self.writers, self.pubs):
            raw = write(sec, nsec, (x + travelled, y, z), (0.0, 0.0, 0.0, 1.0),
                        (SPEED, SIDE, 0.0), (0.0, spin, 0.0))
            for pub in pubs:
                pub.publish(raw)
        self.publish_cpu += time.thread_time() - t0

    def run_for(self, seconds: float, until=None) -> int:
        """Publish ticks at ``RATE`` for ``seconds`` (or until ``until()``); return the ticks."""
        period = 1.0 / RATE
        start = time.perf_counter()
        due, end, ticks = start, start + seconds, 0
        while True:
            now = time.perf_counter()
            if now >= end or (until is not None and until()):
                return ticks
            if now < due:
                self.spin(due - now)
                continue
            self.tick(time.time_ns())
            ticks += 1
            due += period

    def warm_up(self, timeout: float = 10.0) -> None:
        """
        Send states until every wheel has answered, twice over.

        First until every wheel has answered once (the path is matched end to end), then
        until every wheel has answered a state sent after that: the states queued while
        a node was starting are then handled (a wheel's states are answered in order).
        """
        for _ in range(2):
            self.seen = [False] * len(self.seen)
            self.warm = time.time_ns()
            self.run_for(timeout, until=lambda: all(self.seen))
            if not all(self.seen):
                raise TimeoutError(f'warm-up: {self.seen.count(False)} of {len(self.seen)} '
                                   f'wheels did not answer within {timeout:g} s')

    def drain(self, limit: float = 15.0) -> None:
        """Wait until every state is answered or no answer came for ``QUIET`` s."""
        end = time.monotonic() + limit
        while (any(a + b < self.ticks for a, b in zip(self.answered, self.late))
               and time.monotonic() < end
               and time.monotonic() - self.last < QUIET):
            self.spin(0.1)

    def close(self) -> None:
        """Leave the graph."""
        self.executor.remove_node(self.node)
        self.node.destroy_node()
        self.rclpy.try_shutdown()


def drive(spec_file: str) -> None:
    """Run one trial as its spec (JSON) says; write the figures to the spec's result file."""
    import rclpy
    spec = json.loads(Path(spec_file).read_text())
    rclpy.init()
    driver = Driver(spec['cars'], spec['state'])
    out: dict = {}
    try:
        began = time.monotonic()
        driver.wait_for_matches()
        matched = time.monotonic()
        driver.warm_up()
        out['match_s'], out['warm_up_s'] = matched - began, time.monotonic() - matched
        pids = spec['node_pids']
        cpu0 = [_cpu_seconds(p) for p in pids], _cpu_seconds(os.getpid())
        driver.publish_cpu = 0.0
        driver.t0 = time.time_ns()
        driver.last = time.monotonic()
        start = time.perf_counter()
        driver.ticks = driver.run_for(spec['window'])
        out['seconds'] = time.perf_counter() - start
        driver.drain()
        out['node_cpu'] = sum(_cpu_seconds(p) - c for p, c in zip(pids, cpu0[0]))
        out['driver_cpu'] = _cpu_seconds(os.getpid()) - cpu0[1]
        out['publish_cpu'] = driver.publish_cpu
        lat = sorted(driver.lat)
        out.update(ticks=driver.ticks, answered=driver.answered, late=sum(driver.late),
                   p50_ms=lat[len(lat) // 2] * 1e-6 if lat else math.nan,
                   p99_ms=lat[min(len(lat) - 1, int(0.99 * len(lat)))] * 1e-6
                   if lat else math.nan)
    except TimeoutError as exc:
        out['error'] = str(exc)
    finally:
        try:
            driver.close()
        except Exception:  # noqa: BLE001 - the context may be shut down by a signal
            pass
    Path(spec['result']).write_text(json.dumps(out))


# ---------------------------------------------------------------- the orchestrator


class Interrupted(Exception):
    """SIGINT or SIGTERM arrived."""


class Fleet:
    """The running tire nodes of one model, ``car0`` ... ``car<n-1>``."""

    def __init__(self, model: str, env: dict, logs: Path) -> None:
        self.extra, self.env, self.logs = MODELS[model][1], env, logs
        self.procs: list[subprocess.Popen] = []
        self.files: list = []

    def resize(self, n: int) -> None:
        """Stop the nodes beyond ``n``, start the missing ones."""
        while len(self.procs) > n:
            stop(self.procs.pop())
            self.files.pop().close()
        while len(self.procs) < n:
            i = len(self.procs)
            log = open(self.logs / f'car{i}.log', 'wb')
            self.files.append(log)
            self.procs.append(subprocess.Popen(
                fleet_node_command(i) + self.extra, env=self.env,
                stdout=subprocess.DEVNULL, stderr=log))
        for i, p in enumerate(self.procs):
            if p.poll() is not None:
                tail = (self.logs / f'car{i}.log').read_text(errors='replace')[-1500:]
                raise RuntimeError(f'tire node car{i} exited with status {p.returncode}:\n'
                                   f'{tail}')

    def close(self) -> None:
        """Stop every node."""
        for p in self.procs:
            stop(p)
        for f in self.files:
            f.close()
        self.procs, self.files = [], []


def fleet_node_command(car: int) -> list[str]:
    """
    Return the command line of car ``car``'s tire node: ``node_throughput.py``'s node.

    With the node's default input QoS, as the MuJoCo demo runs it (best effort, keep all,
    depth 100), instead of that benchmark's reliable input: a node that falls behind then
    loses states (DDS drops what its full history cannot take) rather than slowing the
    simulator down, which is what "lost" counts.
    """
    cmd = node_command('events', 'state')
    cmd[cmd.index('qos.input.reliability:=reliable')] = 'qos.input.reliability:=best_effort'
    return cmd + ['-r', f'__ns:=/car{car}']


def stop(proc: subprocess.Popen) -> None:
    """End a child: SIGINT, then SIGKILL after 10 s."""
    if proc.poll() is None:
        proc.send_signal(signal.SIGINT)
        try:
            proc.wait(10)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()


_CHILDREN: list[subprocess.Popen] = []   # the driver of the running trial


def trial(fleet: Fleet, n: int, window: float, state: dict, tmp: Path) -> dict:
    """Run ``n`` nodes and the driver for ``window`` seconds; return the figures."""
    fleet.resize(n)
    spec, result = tmp / 'spec.json', tmp / 'result.json'
    result.unlink(missing_ok=True)
    spec.write_text(json.dumps({'cars': n, 'state': state, 'window': window,
                                'node_pids': [p.pid for p in fleet.procs],
                                'result': str(result)}))
    with open(tmp / 'driver.log', 'wb') as log:
        proc = subprocess.Popen([sys.executable, __file__, '_drive', str(spec)],
                                env=fleet.env, stdout=subprocess.DEVNULL, stderr=log)
        _CHILDREN.append(proc)
        try:
            proc.wait(window + 180)
        finally:
            stop(proc)
            _CHILDREN.remove(proc)
    if not result.exists():
        raise RuntimeError('the driver ended without figures:\n'
                           + (tmp / 'driver.log').read_text(errors='replace')[-1500:])
    r = json.loads(result.read_text())
    r.update(n=n, wheels=4 * n, window=window)
    if 'error' in r:    # a node too slow to answer at all (a node that died raises)
        fleet.resize(n)
        r.update(ok=False, states_per_s=0.0)
        return r
    answered = sum(r['answered'])
    sent = r['ticks'] * 4 * n
    r.update(ok=answered == sent, sent=sent, lost=sent - answered,
             worst=r['ticks'] - min(r['answered']), states_per_s=answered / r['seconds'],
             rate=r['ticks'] / r['seconds'],
             node_us=(r['node_cpu'] / (answered + r['late']) * 1e6 if answered + r['late']
                      else math.nan),
             driver_us=r['driver_cpu'] / sent * 1e6, publish_us=r['publish_cpu'] / sent * 1e6,
             node_cores=r['node_cpu'] / r['seconds'],
             driver_cores=r['driver_cpu'] / r['seconds'])
    return r


def _line(model: str, r: dict) -> str:
    if 'error' in r:
        return f"{model} N={r['n']} ({r['wheels']} wheels): {r['error']}"
    return (f"{model} N={r['n']} ({r['wheels']} wheels), {r['window']:g} s: "
            f"{r['states_per_s']:.0f} states/s answered in time ({r['rate']:.1f} Hz per "
            f"wheel sent), lost {r['lost']} of {r['sent']} ({r['late']} late; worst wheel "
            f"{r['worst']}), latency p50 "
            f"{r['p50_ms']:.2f} ms, p99 {r['p99_ms']:.2f} ms; CPU per state: nodes "
            f"{r['node_us']:.1f} us, driver {r['driver_us']:.1f} us (publishing "
            f"{r['publish_us']:.1f}); cores used: nodes "
            f"{r['node_cores']:.2f}, driver {r['driver_cores']:.2f}")


def search(model: str, args: argparse.Namespace, env: dict, tmp: Path) -> dict:
    """Find the largest lossless N for ``model``; return the confirming trial (or the last)."""
    cores = len(os.sched_getaffinity(0))
    window = args.quick or args.duration
    probe = min(PROBE, window)
    state = wheel_state(model)
    fleet = Fleet(model, env, tmp)
    tried: dict[int, dict] = {}

    def run(n: int, seconds: float) -> dict:
        r = trial(fleet, n, seconds, state, tmp)
        print(_line(model, r), flush=True)
        return r
    try:
        tried[1] = first = run(1, probe)
        lo, hi = (1, args.max_nodes + 1) if first['ok'] else (0, 1)
        # the first guess: the N whose nodes and driver share would fill every CPU
        per_node = first.get('node_cores', 0.0) + first.get('driver_cores', 0.0)
        n = int(cores / per_node) if per_node else 2
        for _ in range(MAX_PROBES):
            n = max(lo + 1, min(hi - 1, n))
            if hi - lo <= 1:
                break
            tried[n] = r = run(n, probe)
            if r['ok']:
                lo, n = n, n + 1
            else:   # the N the answered rate would have served, as the next guess
                hi, n = n, min(n - 1, int(r['states_per_s'] / (4 * RATE)))
        best = tried[lo] if lo else first
        if probe < window and lo:
            for n in (lo, lo - 1)[:2 if lo > 1 else 1]:
                best = run(n, window)
                if best['ok']:
                    break
    finally:
        fleet.close()
    return best


def _machine() -> str:
    name = next((line.split(':', 1)[1].strip() for line in
                 Path('/proc/cpuinfo').read_text().splitlines()
                 if line.startswith('model name')), 'unknown CPU')
    return f'{len(os.sched_getaffinity(0))} CPUs ({name})'


def _on_signal(signum: int, frame) -> None:
    signal.signal(signal.SIGINT, signal.SIG_IGN)    # the clean-up is not interrupted
    signal.signal(signal.SIGTERM, signal.SIG_IGN)
    raise Interrupted(signum)


def main() -> int:
    """Search both models (or one) and print the table."""
    if len(sys.argv) > 2 and sys.argv[1] == '_drive':
        from rclpy.executors import ExternalShutdownException
        try:
            drive(sys.argv[2])
        except (KeyboardInterrupt, ExternalShutdownException):
            pass
        return 0
    parser = argparse.ArgumentParser(description=__doc__.split('\n')[1])
    parser.add_argument('--duration', type=float, default=30.0,
                        help='the window that confirms an N [s] (default 30)')
    parser.add_argument('--max-nodes', type=int, default=16,
                        help='the largest N tried (default 16)')
    parser.add_argument('--model', choices=('salaani', 'mf61', 'both'), default='both',
                        help='salaani: the default preset, transient on; mf61: the MF 6.1 '
                        'example tyre, transient on (its own carcass); both (the default)')
    parser.add_argument('--quick', type=float, default=0.0, metavar='S',
                        help='every window S seconds (probes and confirmation alike): a '
                        'check that the benchmark runs, not a measurement')
    args = parser.parse_args()
    if args.max_nodes < 1 or args.duration <= 0 or args.quick < 0:
        parser.error('--max-nodes must be >= 1, --duration > 0 and --quick >= 0')
    env = dict(os.environ)
    if not env.get('ROS_DOMAIN_ID'):
        env['ROS_DOMAIN_ID'] = str(os.getpid() % 100 + 1)   # as scripts/domain_id.sh
    env.setdefault('ROS_AUTOMATIC_DISCOVERY_RANGE', 'LOCALHOST')
    signal.signal(signal.SIGINT, _on_signal)
    signal.signal(signal.SIGTERM, _on_signal)
    cores = len(os.sched_getaffinity(0))
    began = time.monotonic()
    print(f'fleet: {_machine()}, load average {os.getloadavg()[0]:.2f}; ROS_DOMAIN_ID '
          f"{env['ROS_DOMAIN_ID']}; {RATE:g} Hz per wheel, 4 wheels per node", flush=True)
    rows = {}
    try:
        with tempfile.TemporaryDirectory() as tmp:
            for model in (('salaani', 'mf61') if args.model == 'both' else (args.model,)):
                rows[model] = search(model, args, env, Path(tmp))
    except Interrupted:
        for proc in list(_CHILDREN):
            stop(proc)
        print('fleet: interrupted; every process it started is stopped', file=sys.stderr)
        return 130
    except RuntimeError as exc:
        print(f'fleet: {exc}', file=sys.stderr)
        return 1
    print(f'\nlargest N without a state lost ({(args.quick or args.duration):g} s, '
          f'{cores} CPUs, load average {os.getloadavg()[0]:.2f}, '
          f'{time.monotonic() - began:.0f} s in all):\n')
    print('| model | N nodes | wheels | wheels per core | states/s | lost | p99 [ms] '
          '| node CPU per state [us] | wheels per core of node CPU '
          '| driver CPU per state [us] (publishing) | cores used: nodes, driver |')
    print('|---|---|---|---|---|---|---|---|---|---|---|')
    for model, r in rows.items():
        if 'error' in r:
            print(f"| {MODELS[model][0]} | 0 | 0 | 0.0 | {r['error']} | | | | | | |")
            continue
        n = r['n'] if r['ok'] else 0    # even N = 1 lost states: none served
        print(f'| {MODELS[model][0]} | {n} | {4 * n} | {4 * n / cores:.1f} | '
              f"{r['states_per_s']:.0f} | {r['lost']} of {r['sent']} | {r['p99_ms']:.2f} | "
              f"{r['node_us']:.1f} | {1e6 / (r['node_us'] * RATE):.1f} | "
              f"{r['driver_us']:.1f} ({r['publish_us']:.1f}) | "
              f"{r['node_cores']:.2f}, {r['driver_cores']:.2f} |")
    return 0


if __name__ == '__main__':
    sys.exit(main())
