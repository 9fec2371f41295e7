"""
What the node's log says about its wheels' inputs: each new kind of problem, throttled.

The diagnostics report every problem each period; a person reading the node's log (a
terminal, ``out/front_tires.log``) sees it here: the first time a wheel's input is
rejected, stale, without a load or clamped, once, with the problem's text, and the same
kind again at most every :attr:`ProblemLog.period` seconds with its count since. A wheel
whose input topic has had no message for :attr:`ProblemLog.silence` seconds is named once
with what the graph offers instead (``/fl/state`` for a wheel ``front_left``): a wrong
wheel name is otherwise only a silent node. ROS-free: the node passes its wheels'
channels, the clock and the graph's topics.
"""

from __future__ import annotations

from collections.abc import Collection, Iterable, Mapping, Sequence
import difflib

from .channels import WheelChannel

#: The counters of :class:`.channels.WheelChannel` that are problems, and their words.
PROBLEMS = {'rejected': 'inputs rejected', 'stale': 'stale loads',
            'no_load': 'inputs with no load yet', 'clamped': 'inputs clamped'}


class ProblemLog:
    """Turn the wheels' counters into log lines: each kind once, then throttled."""

    def __init__(self, period: float = 30.0, silence: float = 5.0) -> None:
        self.period, self.silence = period, silence
        #: (wheel, counter) -> (time [s] of its last line, total at that line)
        self._said: dict[tuple[str, str], tuple[float, int]] = {}
        self._silent_said: set[str] = set()

    def lines(self, channels: Iterable[WheelChannel], now: float) -> list[str]:
        """Return the lines to log now [s, any steady clock] about the wheels' problems."""
        out = []
        for ch in channels:
            for key, words in PROBLEMS.items():
                total = ch.totals[key]
                said = self._said.get((ch.name, key))
                if total == 0 or (said is not None and (total == said[1]
                                                        or now - said[0] < self.period)):
                    continue
                since = total - (said[1] if said else 0)
                first = 'first ' if said is None else ''
                out.append(f'{ch.name}: {since} {first}{words}'
                           + (f' in the last {now - said[0]:.0f} s' if said else '')
                           + f'; last: {ch.last_problem} (the diagnostics count each)')
                self._said[(ch.name, key)] = (now, total)
        return out

    def silent(self, channel: WheelChannel, topic: str, waited: float,
               graph: Mapping[str, Sequence[str]], own: Collection[str] = ()
               ) -> tuple[bool, str] | None:
        """
        Return the line for a wheel whose input ``topic`` had no message in ``waited`` s.

        ``graph`` maps the graph's topics to their types; the topics of the same last name
        (``state``, ``kinematics``) and type that are none of the node's inputs (``own``)
        are named, the closest first: then the line is a warning (True), a wheel named
        otherwise; without them it is news (False: nothing publishes yet). Once a wheel.
        """
        if (waited < self.silence or channel.name in self._silent_said
                or channel.totals['kinematics_in'] or channel.totals['states_in']):
            return None
        self._silent_said.add(channel.name)
        wanted = graph.get(topic, ())
        kind = wanted[0] if wanted else None
        last = topic.rsplit('/', 1)[-1]
        others = [t for t, types in graph.items() if t not in own and t != topic
                  and t.rsplit('/', 1)[-1] == last and (kind is None or kind in types)]
        others.sort(key=lambda t: -difflib.SequenceMatcher(None, t, topic).ratio())
        offer = (f'; the graph has {", ".join(others[:4])}: is the wheel named otherwise '
                 '(the wheels parameter, or a namespace)?' if others else
                 '; nothing publishes it yet')
        return bool(others), f'{channel.name}: no message on {topic} in {waited:.0f} s{offer}'


__all__ = ['PROBLEMS', 'ProblemLog']
