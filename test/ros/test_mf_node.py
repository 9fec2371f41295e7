"""tire_force_node serving a Magic Formula .tir file, driven over real DDS."""

import time

from fixtures import mf_data as D
from fixtures.ros_harness import call_parameters, Driver, NodeProcess, set_parameters, write_params
import numpy as np
import pytest
from tire_model_ros import evaluate, load_tire
from tire_model_ros.core.conventions import slips_to_sae, wrench_from_sae

pytestmark = pytest.mark.ros
rclpy = pytest.importorskip('rclpy')
WHEELS = ['front_left', 'front_right']
S = 1_000_000_000
TIR = D.tir_path('MagicFormula61_Parameters')


@pytest.fixture(scope='module')
def mf_node(ros, tmp_path_factory):
    name = 'mf_tires'
    params = write_params(tmp_path_factory.mktemp('mf') / 'mf.yaml', name, name,
                          wheels=WHEELS, tire_file=str(TIR), pressure=240000.0,
                          qos={'input': {'reliability': 'reliable'}})
    proc = NodeProcess(params, name, namespace=name)
    driver = Driver(*ros, WHEELS, namespace=name)
    driver.wait_matched()
    yield proc, driver, name
    assert proc.stop() == 0, proc.output()


def expected(tire, kappa, alpha, gamma, fz, pressure=None):
    """Return the ISO wrench of evaluate() on the same tire (the node's default axes)."""
    out = evaluate(tire, *slips_to_sae('iso', kappa, alpha, gamma), fz, pressure=pressure)
    force, torque = wrench_from_sae('iso', out.fx, out.fy, out.fz, out.mx, out.my, out.mz)
    return (*force, *torque)


def values(msg):
    f, t = msg.wrench.force, msg.wrench.torque
    return (f.x, f.y, f.z, t.x, t.y, t.z)


def test_a_tir_file_is_served_as_evaluate_computes_it(mf_node):
    proc, drv, _ = mf_node
    tire = load_tire(TIR)
    assert tire.model_name == 'magic_formula'
    rng = np.random.default_rng(17)
    sent = []
    for i in range(30):
        wheel = WHEELS[i % 2]
        stamp = 100 * S + i * 10_000_000
        fz = float(rng.uniform(1500.0, 9000.0))
        drv.set_load(wheel, stamp - 1, fz)
        kappa, alpha, gamma = (float(rng.uniform(-0.15, 0.15)), float(rng.uniform(-0.2, 0.2)),
                               float(rng.uniform(-0.05, 0.05)))
        drv.send_kinematics(wheel, stamp, kappa, alpha, gamma)
        sent.append((wheel, stamp, kappa, alpha, gamma, fz))
    # the file is a RIGHT tyre: the left wheel mounts its mirror image (TYRESIDE)
    assert tire['TYRESIDE'] == 'RIGHT' and tire.mounted('left').mirrored
    mounted = {'front_left': tire.mounted('left'), 'front_right': tire}
    for wheel, stamp, kappa, alpha, gamma, fz in sent:
        msg = drv.wrench_at(wheel, stamp)
        assert msg is not None, proc.output()
        # the node's pressure parameter reaches the model
        np.testing.assert_allclose(values(msg), expected(mounted[wheel], kappa, alpha, gamma,
                                                         fz, 240000.0), rtol=1e-13, atol=1e-9)
    assert "with tire 'MagicFormula61_Parameters' (magic_formula model)" in proc.output()


def test_every_coefficient_is_a_parameter(ros, mf_node):
    _, _, name = mf_node
    answer = call_parameters(ros, name, lambda c: c.list_parameters(['tire'], 0))
    declared = {n for n in answer.result.names if n.startswith('tire.')}
    schema = load_tire(TIR).model.schema
    assert declared == {f.label for f in schema}
    assert len(declared) > 200


def test_coefficients_change_at_runtime_validated_and_atomic(ros, mf_node):
    proc, drv, name = mf_node
    tire = load_tire(TIR)
    t = 300 * S
    # the file's own side (TYRESIDE = 'RIGHT'): the tyre as evaluate() gives it
    drv.set_load('front_right', t, 5000.0)

    def output(stamp, alpha=0.08):
        drv.send_kinematics('front_right', stamp, 0.02, alpha)
        return values(drv.wrench_at('front_right', stamp))

    base = output(t + 1)
    assert base == pytest.approx(expected(tire, 0.02, 0.08, 0.0, 5000.0, 240000.0), rel=1e-13)
    (res,) = set_parameters(ros, name, {'tire.PDY1': 1.2})
    assert res.successful, res.reason
    changed = output(t + 2)
    want = expected(tire.replace({'PDY1': 1.2}), 0.02, 0.08, 0.0, 5000.0, 240000.0)
    assert changed == pytest.approx(want, rel=1e-13) and changed != base
    # a value outside its field's range: refused with name, value and rule
    (res,) = set_parameters(ros, name, {'tire.PDY1': 1e9})
    assert not res.successful
    assert 'tire.PDY1 = 1000000000.0: must satisfy -10000 <= value <= 10000' in res.reason
    # a degenerate set: refused by the rules across coefficients, naming the coefficient
    (res,) = set_parameters(ros, name, {'tire.PCY1': 0.0})
    assert not res.successful and 'tire.PCY1' in res.reason and 'shape factor' in res.reason
    (res,) = set_parameters(ros, name, {'tire.rolling_resistance.c0': 0.01})
    assert not res.successful and 'its own My' in res.reason
    assert output(t + 3) == changed
    # atomic: one bad value rejects the whole set
    (res,) = set_parameters(ros, name, {'tire.PDY1': 1.0, 'tire.FZMIN': 1e6}, atomic=True)
    assert not res.successful and 'tire.FZMIN' in res.reason
    assert output(t + 4) == changed
    (res,) = set_parameters(ros, name, {'tire.PDY1': 1.0, 'tire.LMUY': 0.8, 'pressure': 0.0},
                            atomic=True)
    assert res.successful, res.reason
    want = expected(tire.replace({'PDY1': 1.0, 'LMUY': 0.8}), 0.02, 0.08, 0.0, 5000.0)
    assert output(t + 5) == pytest.approx(want, rel=1e-13)


def test_startup_with_every_coefficient_declared(ros, tmp_path):
    """The node with ~290 parameters starts and serves within the harness's timeout."""
    name = 'mf_start'
    params = write_params(tmp_path / 'start.yaml', name, name, wheels=WHEELS,
                          tire_file=str(TIR), qos={'input': {'reliability': 'reliable'}})
    began = time.monotonic()
    proc = NodeProcess(params, name, namespace=name)
    try:
        drv = Driver(*ros, WHEELS, namespace=name)
        drv.wait_matched()
        drv.set_load('front_left', 10 * S, 4000.0)
        drv.send_kinematics('front_left', 10 * S + 1, 0.0, 0.05)
        assert drv.wrench_at('front_left', 10 * S + 1) is not None
        assert time.monotonic() - began < 20.0
        rss_kb = int(next(line.split()[1] for line in
                          open(f'/proc/{proc.proc.pid}/status') if line.startswith('VmRSS')))
        assert rss_kb < 400_000, rss_kb
    finally:
        assert proc.stop() == 0, proc.output()
