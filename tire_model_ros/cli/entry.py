"""
The console scripts of the package: the tools, the tire node and the two demo cars.

``tire-model``, ``tire_force_node``, ``vehicle_sim_node`` and ``mujoco_sim_node``.

Each entry point first makes SIGINT and SIGTERM end the process quietly with status 0
(:func:`tire_model_ros.ros.shutdown.exit_on_signal`; the package itself does so first
thing when a console script imports it), and only then imports the program, so that a
signal during the imports of rclpy, numpy and the rest is no traceback. The programs
install their own handling once they start; a program whose main returns after a
signal ends the process at once, without the interpreter's slow teardown of the
middleware. Output piped into a reader that stops early (``tire-model bag compare A B |
head``) ends the program quietly too, with status 141 as a shell reports a program
SIGPIPE ended (:func:`_run`).
"""

from __future__ import annotations

from importlib import import_module
import os
import sys

#: Exit status when the reader of stdout went away: 128 + SIGPIPE, as a shell reports it.
BROKEN_PIPE_STATUS = 141


def _run(module: str) -> int:
    from ..ros.shutdown import end_process, exit_on_signal, REQUEST
    exit_on_signal()
    try:
        try:
            code = import_module(module, __package__).main()
        finally:    # also on SystemExit (argparse's --help): flush while we can catch it
            sys.stdout.flush()
    except BrokenPipeError:
        # the reader (head, less) has what it wanted: no traceback, and no second error
        # when Python flushes stdout at exit (the Python docs' recipe, signal module)
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        return BROKEN_PIPE_STATUS
    if REQUEST.requested:
        end_process(code if isinstance(code, int) else 0)
    return code


def tire_model() -> int:
    """Run ``tire-model``."""
    return _run('.main')


def tire_force_node() -> int:
    """Run ``tire_force_node``."""
    return _run('..ros.node')


def vehicle_sim_node() -> int:
    """Run ``vehicle_sim_node``."""
    return _run('..demo.vehicle_sim_node')


def mujoco_sim_node() -> int:
    """Run ``mujoco_sim_node``."""
    return _run('..demo.mujoco_sim_node')


if __name__ == '__main__':
    sys.exit(tire_model())
