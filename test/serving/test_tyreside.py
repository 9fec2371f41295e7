"""A .tir tyre mounted by its TYRESIDE: mirrored on the other side (replay, wheel state)."""

from pathlib import Path

from fixtures import mf_data as D
import numpy as np
import pytest
from tire_model_ros import evaluate, load_tire
from tire_model_ros.core.conventions import slips_to_sae, wrench_from_sae
from tire_model_ros.io.bags import BagWriter
from tire_model_ros.io.cdr import encode_stamped
from tire_model_ros.serving.replay import replay
from tire_model_ros.wheel.wheel_state import WheelStateAdapter

WHEELS = ('front_left', 'front_right')
TIR = D.tir_path('MagicFormula61_Parameters')     # a real MF 6.1 file, TYRESIDE = 'RIGHT'
FZ = 4000.0
S = 1_000_000_000


def tir_of_side(tmp_path: Path, side: str) -> Path:
    """Return the MF 6.1 file with its TYRESIDE line set to ``side``."""
    text = TIR.read_text()
    assert "TYRESIDE                 =    'RIGHT'" in text
    path = tmp_path / f'mf61_{side.lower()}.tir'
    path.write_text(text.replace("=    'RIGHT'", f"=    '{side}'", 1))
    return path


def iso_wrench(tire, kappa, alpha, gamma, fz):
    """Return evaluate()'s ISO wrench (the node's default axes) of ``tire``."""
    out = evaluate(tire, *slips_to_sae('iso', kappa, alpha, gamma), fz)
    force, torque = wrench_from_sae('iso', out.fx, out.fy, out.fz, out.mx, out.my, out.mz)
    return np.array([*force, *torque], dtype=float)


def zero_slip_bag(path: Path) -> Path:
    """Write loads of FZ and zero-slip kinematics on both front wheels, 5 stamps."""
    stamps = np.array([10 * S + k * 10_000_000 for k in range(5)], dtype=np.int64)
    loads = np.zeros((len(stamps), 6))
    loads[:, 2] = FZ
    with BagWriter(path) as w:
        t = 1
        for wheel in WHEELS:
            for raw in encode_stamped(stamps - 1, wheel, loads):
                w.write(f'/{wheel}/load', 'geometry_msgs/msg/WrenchStamped', t, raw)
                t += 1
            for raw in encode_stamped(stamps, wheel, np.zeros((len(stamps), 3))):
                w.write(f'/{wheel}/kinematics', 'geometry_msgs/msg/Vector3Stamped', t, raw)
                t += 1
    return path


@pytest.mark.parametrize('side, mirrored', [('LEFT', 'front_right'), ('RIGHT', 'front_left')])
def test_replay_mirrors_the_tyre_on_the_side_opposite_its_tyreside(tmp_path, side, mirrored):
    tir = tir_of_side(tmp_path, side)
    res = replay(zero_slip_bag(tmp_path / 'in'), tmp_path / 'out',
                 {'wheels': list(WHEELS), 'tire_file': str(tir)}, progress=False)
    own = iso_wrench(load_tire(tir), 0.0, 0.0, 0.0, FZ)   # the file's tyre as it is
    assert abs(own[1]) > 20.0 and abs(own[3]) > 1.0 and abs(own[5]) > 0.1, own
    mirror = own * np.array([1.0, -1.0, 1.0, -1.0, 1.0, -1.0])   # Fy, Mx, Mz turn round
    for wheel in WHEELS:
        assert len(res.wrench[wheel]) == 5
        want = mirror if wheel == mirrored else own
        np.testing.assert_allclose(res.wrench[wheel], np.tile(want, (5, 1)),
                                   rtol=1e-12, atol=1e-9)


def test_mirror_true_mirrors_every_wheel(tmp_path):
    tir = tir_of_side(tmp_path, 'LEFT')
    res = replay(zero_slip_bag(tmp_path / 'in'), tmp_path / 'out',
                 {'wheels': list(WHEELS), 'tire_file': str(tir), 'tire.mirror': True},
                 progress=False)
    own = iso_wrench(load_tire(tir), 0.0, 0.0, 0.0, FZ)
    mirror = own * np.array([1.0, -1.0, 1.0, -1.0, 1.0, -1.0])
    for wheel in WHEELS:
        np.testing.assert_allclose(res.wrench[wheel][0], mirror, rtol=1e-12, atol=1e-9)


@pytest.mark.parametrize('tyreside', ['LEFT', 'RIGHT', 'SYMMETRIC'])
@pytest.mark.parametrize('vx', [10.0, -10.0, 0.3, -0.3])
def test_a_wheel_state_mirrors_by_side_forwards_and_backwards(tmp_path, tyreside, vx):
    """Left and right wheels, one state without lateral slip: Fy, Mx, Mz opposite."""
    tire = load_tire(tir_of_side(tmp_path, tyreside))
    r0 = tire['geometry.unloaded_radius']
    z = r0 - FZ / tire['geometry.vertical_stiffness']
    omega = vx / r0         # about the wheel's +y axis: about free rolling
    state = ((0.0, 0.0, z), (0.0, 0.0, 0.0, 1.0), (vx, 0.0, 0.0), (0.0, omega, 0.0))
    left = WheelStateAdapter(tire, side='left').serve(*state)
    right = WheelStateAdapter(tire, side='right').serve(*state)
    assert abs(left.force[1]) > 1.0
    m = 1.0 if tyreside == 'SYMMETRIC' else -1.0       # symmetric: never mirrored
    np.testing.assert_allclose((right.force, right.torque),
                               ((left.force[0], m * left.force[1], left.force[2]),
                                (m * left.torque[0], left.torque[1], m * left.torque[2])),
                               rtol=1e-12, atol=1e-9)
    # the tyre's own side sees the file's tyre; a symmetric tyre is never mirrored
    own = left if tyreside == 'LEFT' else right
    np.testing.assert_allclose(own.force, WheelStateAdapter(tire.replace(
        {'TYRESIDE': 'SYMMETRIC'}), side='left').serve(*state).force, rtol=1e-12, atol=1e-9)
    if tyreside == 'SYMMETRIC':
        assert not tire.mounted('left').mirrored and not tire.mounted('right').mirrored
    else:
        assert tire.mounted('right' if tyreside == 'LEFT' else 'left').mirrored
