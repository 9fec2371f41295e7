"""
The demo cars' lockstep with the tire nodes over DDS: one step's inputs out, four wrenches back.

Each step (sim time t, stamp t + 1 s) a car's node publishes ``/clock``, then every
wheel W's inputs, and waits for every ``W/wrench`` with that stamp. Inputs left
unanswered for :data:`RETRY` (a best-effort link may drop them) are sent again; no answer
within the step timeout is :class:`NoAnswer`; a signal (SIGINT, SIGTERM) ends the wait.
:class:`Lockstep` is that exchange; the planar car's lockstep
(:mod:`.vehicle_sim_node`) sends slips and loads, the MuJoCo car's
(:mod:`.mujoco_lockstep`) wheel states.
"""

from __future__ import annotations

import os
import sys
import time
from typing import Any

from ..core.wheels import FOUR_WHEELS
from ..ros.shutdown import REQUEST

NS = 1_000_000_000
RETRY = 0.1  #: [s] an unanswered step's inputs are sent again after this


def stamp(t: float) -> int:
    """Return the stamp [ns] of sim time ``t`` [s]: sim time starts at 1 s."""
    return int(round((t + 1.0) * NS))


class NoAnswer(RuntimeError):
    """The tire nodes did not answer a step in time."""


class Stopped(RuntimeError):
    """A signal (SIGINT, SIGTERM) stopped the run."""


class ClockPublisher:
    """Publishes ``/clock`` (sim time) at a stamp [ns]."""

    def __init__(self, node: Any) -> None:
        from rosgraph_msgs.msg import Clock
        self.pub, self.msg = node.create_publisher(Clock, '/clock', 10), Clock()

    def __call__(self, stamp: int) -> None:
        """Publish ``/clock`` at ``stamp`` [ns]."""
        self.msg.clock.sec, self.msg.clock.nanosec = divmod(stamp, NS)
        self.pub.publish(self.msg)


class Lockstep:
    """
    One step's exchange with the tire nodes (rclpy); a car's lockstep specialises it.

    A subclass creates its input publishers in :meth:`create_inputs` (``inputs``: every
    one, all matched before the run starts; ``watched``: one a wheel, whose subscriber
    count tells of a second tire node), sends a step's inputs itself and calls
    :meth:`exchange`, which re-sends with :meth:`resend` and takes each wrench with
    :meth:`accept`.
    """

    #: the program, in its warnings
    program = ''
    #: what a second tire node does to a wheel's input, with ``{w}`` the wheel
    stranger = ''
    #: why no tire node serves the wheels, when none does
    not_served = ''
    #: raised when a signal stops the run
    stopped: type[Exception] = Stopped

    def __init__(self, node: Any, executor: Any, namespace: str, timeout: float) -> None:
        from geometry_msgs.msg import WrenchStamped
        from rclpy.qos import QoSProfile, ReliabilityPolicy
        self.qos = QoSProfile(depth=50, reliability=ReliabilityPolicy.RELIABLE)
        prefix = f"/{namespace.strip('/')}" if namespace.strip('/') else ''
        self.node, self.executor, self.timeout = node, executor, timeout
        self.topics = [f'{prefix}/{w}' for w in FOUR_WHEELS]
        self.inputs: list[Any] = []
        self.watched: list[Any] = []
        self.create_inputs()
        self.publish_clock = ClockPublisher(node)
        self.answers: list[dict[int, Any]] = [{} for _ in FOUR_WHEELS]
        self.subs = [node.create_subscription(
            WrenchStamped, f'{t}/wrench',
            lambda m, i=i: self.answers[i].__setitem__(
                m.header.stamp.sec * NS + m.header.stamp.nanosec, m), self.qos)
            for i, t in enumerate(self.topics)]
        self.sent = self.received = self.resent = 0

    def create_inputs(self) -> None:
        """Create the input publishers: fill ``inputs`` and ``watched``."""
        raise NotImplementedError

    def resend(self, i: int) -> None:
        """Send wheel ``i``'s inputs of the step again."""
        raise NotImplementedError

    def accept(self, i: int, m: Any) -> Any:
        """Return wheel ``i``'s answer taken from wrench message ``m``; None: wait on."""
        raise NotImplementedError

    def check_stop(self) -> None:
        """Raise :attr:`stopped` once a signal asked the program to stop."""
        if REQUEST.requested:
            raise self.stopped(REQUEST.signal_name)

    def wait_for_tire_nodes(self, timeout: float = 30.0) -> None:
        """Wait until every wheel's topics are matched with a tire node."""
        end = time.monotonic() + timeout
        while time.monotonic() < end:
            self.check_stop()
            if (all(p.get_subscription_count() for p in self.inputs)
                    and all(s.get_publisher_count() for s in self.subs)):
                self.warn_about_strangers()
                return
            self.executor.spin_once(timeout_sec=0.05)
        raise NoAnswer(self.not_served)

    def warn_about_strangers(self) -> None:
        """Warn if more than one tire node takes a wheel's input: another graph shares it."""
        extra = {w: p.get_subscription_count() for w, p in zip(FOUR_WHEELS, self.watched)
                 if p.get_subscription_count() > 1}
        if extra:
            print(f'{self.program}: warning: ' + ', '.join(
                f'{n} tire nodes {self.stranger.format(w=w)}' for w, n in extra.items())
                + ' (expected 1): tire nodes this run did not start share ROS_DOMAIN_ID '
                f"{os.environ.get('ROS_DOMAIN_ID', '0')}, and their wrenches would mix in; "
                'give this run a ROS_DOMAIN_ID of its own', file=sys.stderr)

    def begin(self, stamp: int) -> None:
        """Start the step of ``stamp`` [ns]: drop late answers, publish ``/clock``."""
        for answers in self.answers:  # late duplicates of earlier steps' re-sent inputs
            answers.clear()
        self.publish_clock(stamp)

    def exchange(self, t: float, stamp: int) -> list[Any]:
        """Wait for the four answers of the step at ``t`` [s], ``stamp`` [ns]; return them."""
        out: list[Any] = [None] * 4
        now = time.monotonic()
        end, retry = now + self.timeout, now + RETRY
        while any(o is None for o in out):
            self.check_stop()
            now = time.monotonic()
            if now > end:
                raise NoAnswer(f'no wrench for t = {t:.3f} s within {self.timeout} s')
            if now > retry:  # best-effort links may drop: send what is unanswered again
                for i in range(4):
                    if out[i] is None:
                        self.resend(i)
                        self.resent += 1
                retry = now + RETRY
            self.executor.spin_once(timeout_sec=0.01)
            for i in range(4):
                m = self.answers[i].pop(stamp, None)
                if out[i] is not None or m is None:
                    continue
                self.received += 1
                out[i] = self.accept(i, m)
        return out
