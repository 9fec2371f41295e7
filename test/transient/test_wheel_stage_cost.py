"""
What the transient stage saves per message changes no result (transient/wheel_stage.py).

A tire file's own carcass (an MF 6.x ``.tir``: a model call at the load) is evaluated
once per load, and the diagnostics are built when read: stepping a stage with both
gives, message by message, bit for bit what a stage without them gives (the same float
operations), over loads that repeat, change, and go airborne, with and without the
low-speed damping.
"""

from conftest import ROOT
import pytest
from tire_model_ros.core.presets import load_tire
from tire_model_ros.transient.wheel_stage import _last_value, TransientWheel
from tire_model_ros.wheel.wheel_state import WheelStateAdapter

MF61 = ROOT / 'test' / 'data' / 'magic_formula' / 'tir' / 'MagicFormula61_Parameters.tir'
H = 0.30


def _states():
    """(stamp, state) of a wheel braking to a stop, its centre bobbing: loads repeat."""
    out = []
    for k in range(60):
        vx = max(0.0, 12.0 - 0.25 * k)
        z = H + (0.002 if k % 7 == 0 else 0.0) + (0.5 if k == 30 else 0.0)   # 30: in the air
        out.append((0.01 * k, ((0.0, 0.0, z), (0.0, 0.0, 0.0, 1.0), (vx, 0.3, 0.0),
                               (0.0, 0.9 * vx / H, 0.0))))
    return out


@pytest.mark.parametrize('convention', ['iso', 'sae'])
def test_the_carcass_once_per_load_and_lazy_diagnostics_change_nothing(convention):
    tire = load_tire(MF61)
    adapter = WheelStateAdapter(tire, convention=convention)
    cached = TransientWheel(tire.mounted('left'), convention)
    plain = TransientWheel(tire.mounted('left'), convention)
    assert cached.active and cached.law.own is not None
    plain._law = plain.law                       # the file's carcass at every message
    calls = []
    own = plain.law.own
    cached._law = cached.law._replace(own=_last_value(_counting(own, calls)))
    for stamp, st in _states():
        i = adapter.inputs(*st)
        a, b = cached.before(i, stamp), plain.before(i, stamp)
        assert a == b
        result = adapter._model(a)
        assert cached.after(a, result) == plain.after(b, result)
        assert cached.diagnostics == plain.diagnostics
    loads = [adapter.inputs(*st).fz for _, st in _states()]
    distinct_runs = sum(1 for k, fz in enumerate(loads) if fz > 0.0
                        and (k == 0 or loads[k - 1] != fz))
    assert 2 <= len(calls) <= distinct_runs < sum(fz > 0.0 for fz in loads)


def _counting(function, calls):
    def counted(fz):
        calls.append(fz)
        return function(fz)
    return counted


def test_diagnostics_read_between_before_and_after_keep_the_damping():
    """Read after before(), then after() adds the damping: the reading is updated."""
    tire = load_tire(MF61)
    adapter = WheelStateAdapter(tire, convention='iso')
    one, two = (TransientWheel(tire.mounted('left'), 'iso') for _ in range(2))
    damped = 0
    for stamp, st in _states()[:48]:          # down to 0 m/s: the damping is on
        i = adapter.inputs(*st)
        a, b = one.before(i, stamp), two.before(i, stamp)
        early = one.diagnostics                 # built here, before the damping is known
        result = adapter._model(a)
        assert one.after(a, result) == two.after(b, result)
        assert one.diagnostics == two.diagnostics
        assert early[:4] == one.diagnostics[:4] and early.dt == one.diagnostics.dt
        damped += one.diagnostics.damping_x != 0.0 or one.diagnostics.damping_y != 0.0
    assert damped
