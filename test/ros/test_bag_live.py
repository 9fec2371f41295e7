"""
Live regression: scenario bags played through real DDS into the node.

Each is recorded and compared with its golden; also play and record themselves.
"""

from pathlib import Path
import select
import shutil
import subprocess
import sys
import time

from conftest import ROOT
from fixtures.ros_harness import NodeProcess
from fixtures.tolerances import BASELINE
import pytest
from tire_model_ros.core.wheels import FOUR_WHEELS
from tire_model_ros.io.bags import read_messages
from tire_model_ros.io.compare import compare, format_report

pytestmark = pytest.mark.ros
DATA = ROOT / 'test' / 'data'
WRENCHES = [f'/{w}/wrench' for w in FOUR_WHEELS]


def _tool(*args, **kw):
    exe = shutil.which('tire-model', path=str(Path(sys.executable).parent))
    return subprocess.Popen([exe, 'bag', *args], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, **kw)


def _wait_line(proc, text, timeout):
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        ready, _, _ = select.select([proc.stdout], [], [], 0.1)
        if ready:
            line = proc.stdout.readline()
            if text in line:
                return True
            if not line and proc.poll() is not None:
                return False
    return False


def _node_connected(diagnostics, wheels):
    """Return a condition: the node's last report shows every wheel's topics matched."""
    def ready():
        if not diagnostics:
            return False
        status = {st.hardware_id: {kv.key: kv.value for kv in st.values}
                  for st in diagnostics[-1].status}
        return all(w in status and all(int(v) > 0 for k, v in status[w].items() if k in (
            'kinematics_publishers', 'state_publishers', 'load_publishers',
            'wrench_subscribers')) for w in wheels)
    return ready


@pytest.mark.parametrize('name', ['bad_data', 'step_steer', 'bad_data_state',
                                  'wheel_lift_state'])
def test_live_replay_through_the_node_equals_golden(tmp_path, name):
    """
    Play from this process once the node reports the player and recorder matched.

    The node reports, from its side, that the player's publishers and the recorder's
    subscriptions are matched: a publisher can see a subscriber before the subscriber
    sees it, and a first load that came late would let a kinematics message overtake it.
    """
    from diagnostic_msgs.msg import DiagnosticArray
    import rclpy
    from tire_model_ros.ros.bag_live import play
    golden = DATA / f'{name}.golden'
    expected = sum(1 for _ in read_messages(golden))
    config = 'tire_force_node_state.yaml' if name.endswith('_state') else 'tire_force_node.yaml'
    node = NodeProcess(ROOT / 'config' / config, 'tire_force_node',
                       extra=['-p', 'qos.input.reliability:=reliable',
                              '-p', 'diagnostics_period:=0.1'])
    rec = None
    rclpy.init()
    try:
        player = rclpy.create_node('live_player')
        reports = []
        player.create_subscription(DiagnosticArray, '/diagnostics', reports.append, 10)
        rec = _tool('record', str(tmp_path / 'rec'), '--topics', *WRENCHES, '--count',
                    str(expected), '--duration', '60')
        assert _wait_line(rec, 'ready', 30), rec.stderr.read() if rec.poll() is not None else ''
        wheels = [t.split('/')[1] for t in WRENCHES]
        assert play(DATA / f'{name}.input', wait_for_subscribers=20, node=player,
                    ready=_node_connected(reports, wheels)) > 0
        assert _node_connected(reports, wheels)(), 'the node never reported its topics matched'
        rec_out, rec_err = rec.communicate(timeout=90)
        assert rec.returncode == 0, rec_err
    finally:
        if rec is not None and rec.poll() is None:
            rec.kill()
        rclpy.try_shutdown()
        assert node.stop() == 0, node.output()
    recorded = sum(1 for _ in read_messages(tmp_path / 'rec'))
    assert recorded == expected  # nothing lost, nothing extra
    # the golden was made offline, on another CPU: equal at the suite's tolerance (a slips
    # bag is one batch offline and one message at a time live; a state bag runs the node's
    # per-message code both ways, transient slip included)
    reports = compare(tmp_path / 'rec', golden, **BASELINE)
    assert all(r.ok for r in reports.values()), format_report(reports, **BASELINE)
