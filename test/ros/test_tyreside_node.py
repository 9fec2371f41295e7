"""The node mounts a .tir tyre by its TYRESIDE: mirrored on the other side, over DDS."""

import time

from fixtures import mf_data as D
from fixtures.ros_harness import Driver, NodeProcess, set_parameters, write_params
import numpy as np
import pytest
from tire_model_ros import evaluate, load_tire
from tire_model_ros.core.conventions import slips_to_sae, wrench_from_sae

pytestmark = pytest.mark.ros
rclpy = pytest.importorskip('rclpy')
WHEELS = ['front_left', 'front_right']
NAME = 'tyreside'
S = 1_000_000_000
FZ = 4000.0
MIRROR = np.array([1.0, -1.0, 1.0, -1.0, 1.0, -1.0])    # Fy, Mx, Mz turn round


def values(msg):
    f, t = msg.wrench.force, msg.wrench.torque
    return np.array([f.x, f.y, f.z, t.x, t.y, t.z])


def own_wrench(tir):
    """Return evaluate()'s ISO wrench of the file's tyre as it is, at zero slip and FZ."""
    out = evaluate(load_tire(tir), *slips_to_sae('iso', 0.0, 0.0, 0.0), FZ)
    force, torque = wrench_from_sae('iso', out.fx, out.fy, out.fz, out.mx, out.my, out.mz)
    return np.array([*force, *torque], dtype=float)


@pytest.fixture(scope='module')
def left_node(ros, tmp_path_factory):
    """Serve a real MF 6.1 file rewritten to TYRESIDE = 'LEFT' on both front wheels."""
    tmp = tmp_path_factory.mktemp('tyreside')
    text = D.tir_path('MagicFormula61_Parameters').read_text()
    assert "TYRESIDE                 =    'RIGHT'" in text
    tir = tmp / 'mf61_left.tir'
    tir.write_text(text.replace("=    'RIGHT'", "=    'LEFT'", 1))
    params = write_params(tmp / 'p.yaml', NAME, NAME, wheels=WHEELS, tire_file=str(tir),
                          diagnostics_period=0.2,
                          qos={'input': {'reliability': 'reliable'}})
    proc = NodeProcess(params, NAME, namespace=NAME)
    driver = Driver(*ros, WHEELS, namespace=NAME)
    driver.wait_matched()
    yield proc, driver, tir
    assert proc.stop() == 0, proc.output()


def zero_slip(drv, proc, stamp):
    """Return each wheel's wrench at zero slip (kinematics stamped ``stamp``)."""
    for wheel in WHEELS:
        drv.set_load(wheel, stamp - 1, FZ)
        drv.send_kinematics(wheel, stamp, 0.0, 0.0, 0.0)
    out = {}
    for wheel in WHEELS:
        msg = drv.wrench_at(wheel, stamp)
        assert msg is not None, proc.output()
        out[wheel] = values(msg)
    return out


def mirrored_in_diagnostics(drv, after, wheel, want):
    status = drv.status_after(f'{NAME}: {wheel}', after, lambda st: any(
        kv.key == 'mirrored_wheels' and kv.value == want for kv in st.values))
    assert status is not None, f'no diagnostics of {wheel} with mirrored_wheels = {want}'
    return {kv.key: kv.value for kv in status.values}


def test_a_left_tyre_is_mirrored_on_the_right_wheel(left_node):
    proc, drv, tir = left_node
    own = own_wrench(tir)
    assert abs(own[1]) > 20.0 and abs(own[3]) > 1.0 and abs(own[5]) > 0.1, own
    got = zero_slip(drv, proc, 20 * S)
    np.testing.assert_allclose(got['front_left'], own, rtol=1e-12, atol=1e-9)
    np.testing.assert_allclose(got['front_right'], own * MIRROR, rtol=1e-12, atol=1e-9)
    now = time.monotonic()
    for wheel, mirrored in (('front_left', 'no'), ('front_right', 'yes')):
        kv = mirrored_in_diagnostics(drv, now, wheel, 'front_right')
        assert kv['tire_mirrored'] == mirrored


def test_mirror_true_overrides_the_side(ros, left_node):
    proc, drv, tir = left_node
    own = own_wrench(tir)
    try:
        assert all(r.successful for r in set_parameters(ros, NAME, {'tire.mirror': True}))
        now = time.monotonic()
        kv = mirrored_in_diagnostics(drv, now, 'front_left', 'front_left, front_right')
        assert kv['tire_mirrored'] == 'yes'
        got = zero_slip(drv, proc, 30 * S)
        for wheel in WHEELS:
            np.testing.assert_allclose(got[wheel], own * MIRROR, rtol=1e-12, atol=1e-9)
    finally:
        set_parameters(ros, NAME, {'tire.mirror': False})
    got = zero_slip(drv, proc, 40 * S)
    np.testing.assert_allclose(got['front_left'], own, rtol=1e-12, atol=1e-9)
