"""Test harness: the node in its own process, driven over real DDS from the test process."""

import os
from pathlib import Path
import shutil
import signal
import subprocess
import sys
import time

import yaml

STARTUP_TIMEOUT = 20.0


def executable(name):
    """Path of an installed console script of this venv."""
    found = shutil.which(name, path=str(Path(sys.executable).parent)) or shutil.which(name)
    assert found, f'{name} is not installed (pip install .)'
    return found


def write_params(path, node_name, namespace='', **params):
    """Write a ROS params file for one node; nested dicts flatten as ROS does.

    The key is the fully qualified node name when the node runs in a namespace.
    """
    key = f'/{namespace}/{node_name}' if namespace else node_name
    path.write_text(yaml.safe_dump({key: {'ros__parameters': params}}))
    return path


class NodeProcess:
    """A tire_force_node subprocess; stop() sends a signal and returns its exit status."""

    def __init__(self, params_file=None, node_name='tire_force_node', extra=(),
                 exe='tire_force_node', env=None, namespace=''):
        args = [executable(exe) if os.sep not in exe else exe, '--ros-args',
                '-r', f'__node:={node_name}']
        if namespace:
            args += ['-r', f'__ns:=/{namespace}']
        if params_file is not None:
            args += ['--params-file', str(params_file)]
        args += list(extra)
        self.log_path = Path(os.environ.get('PYTEST_TMP', '/tmp')) / f'{node_name}-{id(self)}.log'
        self._log = open(self.log_path, 'w+')
        self.proc = subprocess.Popen(args, stdout=self._log, stderr=subprocess.STDOUT,
                                     env=env)
        self.name = node_name

    def output(self):
        if not self._log.closed:
            self._log.flush()
        return self.log_path.read_text()

    def stop(self, sig=signal.SIGINT, timeout=10.0):
        if self.proc.poll() is None:
            self.proc.send_signal(sig)
        try:
            rc = self.proc.wait(timeout)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            rc = self.proc.wait()
        self._log.close()
        return rc


class Driver:
    """Publishes kinematics and loads, collects wrenches and diagnostics (test process)."""

    def __init__(self, node, executor, wheels, namespace='', reliable=True):
        from diagnostic_msgs.msg import DiagnosticArray
        from geometry_msgs.msg import Vector3Stamped, WrenchStamped
        from rclpy.qos import QoSProfile, ReliabilityPolicy

        self.node, self.executor = node, executor
        qos = QoSProfile(depth=1000, reliability=ReliabilityPolicy.RELIABLE if reliable
                         else ReliabilityPolicy.BEST_EFFORT)
        prefix = f'/{namespace}/' if namespace else ''
        self.kin = {w: node.create_publisher(Vector3Stamped, f'{prefix}{w}/kinematics', qos)
                    for w in wheels}
        self.load_pub = {w: node.create_publisher(WrenchStamped, f'{prefix}{w}/load', qos)
                         for w in wheels}
        self.wrenches = {w: [] for w in wheels}
        self.subs = [node.create_subscription(
            WrenchStamped, f'{prefix}{w}/wrench',
            lambda m, w=w: self.wrenches[w].append(m), QoSProfile(depth=1000))
            for w in wheels]
        self.diagnostics = []  # (arrival monotonic time, DiagnosticArray)
        node.create_subscription(
            DiagnosticArray, '/diagnostics',
            lambda m: self.diagnostics.append((time.monotonic(), m)), 100)
        self.Vector3Stamped, self.WrenchStamped = Vector3Stamped, WrenchStamped

    def spin_until(self, predicate, timeout=10.0):
        end = time.monotonic() + timeout
        while time.monotonic() < end:
            if predicate():
                return True
            self.executor.spin_once(timeout_sec=0.02)
        return predicate()

    def wait_matched(self, timeout=STARTUP_TIMEOUT):
        def matched():
            return (all(p.get_subscription_count() > 0 for p in self.kin.values())
                    and all(p.get_subscription_count() > 0 for p in self.load_pub.values())
                    and all(s.get_publisher_count() > 0 for s in self.subs))
        assert self.spin_until(matched, timeout), 'the node never matched the test topics'

    def send_load(self, wheel, stamp_ns, fz):
        m = self.WrenchStamped()
        m.header.stamp.sec, m.header.stamp.nanosec = divmod(stamp_ns, 1_000_000_000)
        m.wrench.force.z = float(fz)
        self.load_pub[wheel].publish(m)

    def set_load(self, wheel, stamp_ns, fz, timeout=10.0):
        """Send a load and wait until the node serves with it.

        Loads and kinematics are separate topics: DDS does not order messages across
        topics, so a kinematics message may overtake the load sent just before it. Send
        the load and a probe kinematics (the load's stamp, zero slip) until a wrench carries
        this load; the probe stamps are returned so that tests can tell them apart.
        """
        end = time.monotonic() + timeout
        probes = []
        while time.monotonic() < end:
            self.send_load(wheel, stamp_ns, fz)  # again: a best-effort link may drop it
            self.send_kinematics(wheel, stamp_ns, 0.0, 0.0)
            probes.append(stamp_ns)
            deadline = time.monotonic() + 0.2
            while time.monotonic() < deadline:
                self.executor.spin_once(timeout_sec=0.01)
                if any(abs(m.wrench.force.z) == abs(fz) or (fz <= 0 and m.wrench.force.z == 0)
                       for m in self.wrenches[wheel][-len(probes):]):
                    return probes
        raise AssertionError(f'the node never served load {fz} on {wheel}')

    def send_kinematics(self, wheel, stamp_ns, kappa, alpha, gamma=0.0):
        m = self.Vector3Stamped()
        m.header.stamp.sec, m.header.stamp.nanosec = divmod(stamp_ns, 1_000_000_000)
        m.vector.x, m.vector.y, m.vector.z = float(kappa), float(alpha), float(gamma)
        self.kin[wheel].publish(m)

    def wrench_at(self, wheel, stamp_ns, timeout=10.0):
        """The wrench answering the kinematics stamped ``stamp_ns`` (waits for it)."""
        def find():
            for m in self.wrenches[wheel]:
                if m.header.stamp.sec * 1_000_000_000 + m.header.stamp.nanosec == stamp_ns:
                    return m
            return None
        self.spin_until(lambda: find() is not None, timeout)
        return find()

    def stamps(self, wheel):
        return [m.header.stamp.sec * 1_000_000_000 + m.header.stamp.nanosec
                for m in self.wrenches[wheel]]

    def status_after(self, name, after, match=None, timeout=10.0):
        """The first DiagnosticStatus ``name`` (for which ``match(status)`` holds, if
        given) that arrived after monotonic time ``after``. A report arriving after a
        message was sent may have been made before the node processed it, or show an
        earlier message's effect: tests say which report they mean."""
        def find():
            for t, arr in self.diagnostics:
                if t >= after:
                    for st in arr.status:
                        if st.name == name and (match is None or match(st)):
                            return st
            return None
        self.spin_until(lambda: find() is not None, timeout)
        return find()
