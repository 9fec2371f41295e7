"""
The one start, spin and stop of the three ROS programs (ros/runtime.py) and the callback guard.

``run`` is called in a child process: it installs the programs' signal handlers, which a
test process must keep for itself.
"""

import subprocess
import sys

import pytest
from tire_model_ros.ros.callbacks import guarded


def _child(body):
    """Run ``body`` (Python, with ``run`` and ``ConfigurationError`` imported) in a child."""
    code = ('import sys\n'
            'from tire_model_ros.ros.runtime import ConfigurationError, program_node, run\n'
            + body)
    return subprocess.run([sys.executable, '-c', code], capture_output=True, text=True,
                          timeout=60)


def test_help_is_answered_without_rclpy():
    out = _child('sys.modules["rclpy"] = None\n'
                 'sys.exit(run(None, ["prog", "--help", "--ros-args", "-p", "x:=1"], '
                 'name="prog", usage=lambda: "usage: prog\\n"))\n')
    assert out.returncode == 0, out.stderr
    assert out.stdout == 'usage: prog\n' and out.stderr == ''


def test_a_configuration_error_is_status_2_with_one_line():
    out = _child('def bad(argv):\n'
                 '    raise ConfigurationError("speed = -1: must be >= 0")\n'
                 'sys.exit(run(bad, ["prog"], name="prog", usage=str))\n')
    assert out.returncode == 2
    assert out.stderr.strip().splitlines() == [
        'prog: invalid configuration: speed = -1: must be >= 0']


def test_arguments_rcl_cannot_parse_are_status_2():
    out = _child('sys.exit(run(program_node("x"), ["prog", "--ros-args", "-p"], name="prog", '
                 'usage=str))\n')
    assert out.returncode == 2 and 'prog: invalid arguments:' in out.stderr
    assert 'Traceback' not in out.stderr


def test_the_work_gets_the_node_and_its_executor_and_gives_the_status():
    out = _child('def work(node, executor):\n'
                 '    print(node.get_name(), type(executor).__name__, '
                 'node.get_parameter("speed").value)\n'
                 '    return 7\n'
                 'sys.exit(run(program_node("worker"), ["prog", "--ros-args", "-p", '
                 '"speed:=2.5"], name="prog", usage=str, work=work))\n')
    assert out.returncode == 7, out.stderr
    assert out.stdout.split() == ['worker', 'SingleThreadedExecutor', '2.5']


class _Channel:

    def __init__(self):
        self.problems = []
        self.last_problem = ''

    def problem(self, kind, text, value):
        self.problems.append((kind, text, value))
        self.last_problem = text


class _Context:

    def __init__(self, ok):
        self._ok = ok

    def ok(self):
        return self._ok


class _Logger:

    def __init__(self):
        self.lines = []

    def error(self, text, throttle_duration_sec=None):
        self.lines.append((text, throttle_duration_sec))


def _fail(data):
    raise ZeroDivisionError(f'{len(data)} bytes')


def test_the_guard_turns_an_exception_into_the_wheels_logged_problem():
    ch, logger = _Channel(), _Logger()
    guarded(_fail, ch, _Context(True), logger)(b'abc')
    assert ch.problems == [('rejected', 'internal error: ZeroDivisionError: 3 bytes', None)]
    assert logger.lines == [('internal error: ZeroDivisionError: 3 bytes', 5.0)]


def test_the_guard_is_silent_while_the_context_shuts_down():
    ch, logger = _Channel(), _Logger()
    guarded(_fail, ch, _Context(False), logger)(b'abc')
    assert ch.problems == [] and logger.lines == []


def test_the_guard_passes_the_data_on():
    seen = []
    guarded(seen.append, _Channel(), _Context(True), _Logger())(b'\x00\x01')
    assert seen == [b'\x00\x01']


@pytest.mark.parametrize('argv, wanted', [
    (['prog', '-h'], True), (['prog', '--help'], True),
    (['prog', '--ros-args', '--help'], False), (['prog'], False)])
def test_help_is_asked_before_the_ros_arguments(argv, wanted):
    from tire_model_ros.ros.arguments import wants_help
    assert wants_help(argv) is wanted
