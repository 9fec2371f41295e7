#!/usr/bin/env python3
"""
Per-wheel cost of the wheel-state path: Odometry bytes in, WrenchStamped bytes out.

Usage: ``python benchmarks/wheel_state.py [--number 20000] [--tricks]`` times, best of
five, each
step the tire node's ``input: state`` mode takes per message, in pure Python: reading the
Odometry (``io.cdr.read_odometry``), ``WheelStateAdapter.inputs`` (kinematics, load from
the deflection, conicity), the model (the scalar path ``evaluate`` takes),
``WheelStateAdapter.wrench`` in the wheel and the world frame, writing the WrenchStamped,
and all of it together; the transient-slip stage around the model (``TransientWheel.before``
and ``after``, the carcass of the Goodyear preset: an extension of the paper, see
docs/model.md) and all of it with that stage; and for comparison the readable
reference of the kinematics, ``test/fixtures/wheel_reference.py``'s ``wheel_kinematics``
(the fast path it is tested against).

``--tricks`` times instead the two speed tricks of the per-message code against their
plain forms, side by side (issue 24, section 5): the finiteness test of n floats as one
``(x * 0.0 + y * 0.0 + ...) != 0.0`` beside ``math.isfinite`` on each (for the n of
every place the package uses it), and building a NamedTuple with ``tuple.__new__``
beside calling the class (for each NamedTuple built so).
"""

from __future__ import annotations

import argparse
import importlib
import math
from pathlib import Path
import sys
import timeit

from tire_model_ros import load_preset
from tire_model_ros.io import cdr
from tire_model_ros.transient.wheel_stage import TransientWheel
from tire_model_ros.wheel.wheel_state import WheelStateAdapter

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / 'test'))
#: the readable reference the fast path is tested against (the test tree's fixture)
wheel_kinematics = importlib.import_module('fixtures.wheel_reference').wheel_kinematics

TIRE = load_preset('default').replace({
    'geometry.unloaded_radius': 0.3382, 'geometry.vertical_stiffness': 2.3e5,
    'geometry.vertical_damping': 500.0, 'rolling_resistance.c0': 0.01, 'conicity': 0.002})
#: the same tire with the Goodyear preset's carcass (transient slip on)
TRANSIENT_TIRE = TIRE.replace({
    name: value for name, value in load_preset('goodyear_p225_60r16').to_flat().items()
    if name.startswith('transient.')})


#: where the package tests n floats for finiteness at once: n -> the places
FINITE_SITES = {1: 'wheel_state (a given load)', 4: 'transient.relaxation.advance',
                6: 'serving.wheel_service (the served wrench)', 8: 'salaani.point',
                9: 'magic_formula.scalar', 13: 'wheel_state (a wheel state)'}


def _best(stmt: str, setup: str, number: int) -> float:
    """Return the best of five timings of ``stmt`` [s per call] (``isfinite`` a global)."""
    return min(timeit.repeat(stmt, setup, number=number, repeat=5,
                             globals={'isfinite': math.isfinite})) / number


def tricks(number: int) -> None:
    """Time each speed trick beside its plain form; print ns per call and the ratio."""
    print(f"{'finiteness of n floats':50s} {'x * 0.0':>9s} {'isfinite':>9s}  plain / trick")
    for n, where in FINITE_SITES.items():
        names = [f'x{k}' for k in range(n)]
        setup = '\n'.join(f'{x} = {1.5 + k}' for k, x in enumerate(names))   # locals
        trick = '(' + ' + '.join(f'{x} * 0.0' for x in names) + ') != 0.0'
        plain = 'not (' + ' and '.join(f'isfinite({x})' for x in names) + ')'
        t, p = _best(trick, setup, number), _best(plain, setup, number)
        print(f'{f"n = {n:2d}, {where}":50s} {t * 1e9:7.1f}ns {p * 1e9:7.1f}ns  {p / t:5.2f}')
    print(f"\n{'NamedTuple of k fields':50s} {'__new__':>9s} {'Class()':>9s}  plain / trick")
    cases = {'ModelInputs (wheel_state, wheel_stage)':
             'from tire_model_ros.wheel.wheel_state import ModelInputs as T',
             'ContactPlane (wheel.road)':
             'from tire_model_ros.wheel.road import ContactPlane as T',
             'TireForces (salaani.point)':
             'from tire_model_ros.salaani.forces import TireForces as T'}
    for name, imp in cases.items():
        setup = (f'{imp}\n'
                 'new = tuple.__new__\n' + '\n'.join(f'a{j} = float({j})' for j in range(30)))
        k = eval_fields(imp)
        args = ', '.join(f'a{j}' for j in range(k))
        t = _best(f'new(T, ({args},))', setup, number)
        p = _best(f'T({args})', setup, number)
        print(f'{f"{name}, k = {k}":50s} {t * 1e9:7.1f}ns {p * 1e9:7.1f}ns  {p / t:5.2f}')


def eval_fields(imp: str) -> int:
    """Return the number of fields of the NamedTuple ``T`` that ``imp`` imports."""
    scope: dict = {}
    exec(imp, scope)  # noqa: S102 - the fixed import lines above
    return len(scope['T']._fields)


def main() -> None:
    """Time each step and print microseconds per wheel message."""
    ap = argparse.ArgumentParser(description=__doc__.strip().splitlines()[0])
    ap.add_argument('--number', type=int, default=20000, help='calls per timing')
    ap.add_argument('--tricks', action='store_true',
                    help='time the speed tricks beside their plain forms instead')
    args = ap.parse_args()
    n = args.number
    if args.tricks:
        tricks(max(n, 100000))
        return
    wheel, world = (WheelStateAdapter(TIRE, side='right', wrench_frame=f)
                    for f in ('wheel', 'world'))
    half = 0.5 * 0.3                                   # a yawed, slightly rolled wheel
    q = (0.02 * math.cos(half), 0.02 * math.sin(half), math.sin(half), math.cos(half))
    state = ((10.0, -3.0, 0.322), q, (19.8, 0.6, -0.02), (0.1, 59.0, 0.3))
    raw = cdr.OdometryWriter('odom', 'front_right_wheel')(5, 6, *state)
    writer = cdr.WrenchStampedWriter('front_right_wheel')
    point, co = TIRE.model.point, TIRE.coefficients
    i = wheel.inputs(*state)
    result = point(co, i.kappa, i.alpha, i.gamma, i.fz, 1.0, None, i.speed, None)
    force, torque = wheel.wrench(i, result)

    def whole() -> bytes:
        m = cdr.read_odometry(raw)
        k = wheel.inputs(m.position, m.orientation, m.linear, m.angular)
        r = point(co, k.kappa, k.alpha, k.gamma, k.fz, 1.0, None, k.speed, None)
        f, t = wheel.wrench(k, r)
        return writer(m.sec, m.nanosec, *f, *t)

    carcass = TransientWheel(TRANSIENT_TIRE)
    assert carcass.active, 'the transient tire has no carcass stiffness'
    co_t = TRANSIENT_TIRE.coefficients
    clock = [0.0]

    def transient_stage() -> object:
        clock[0] += 1e-3                              # 1 kHz stamps
        k = carcass.before(i, clock[0])
        r = point(co_t, k.kappa, k.alpha, k.gamma, k.fz, 1.0, None, k.speed, None)
        return carcass.after(k, r)

    def whole_transient() -> bytes:
        m = cdr.read_odometry(raw)
        k = wheel.inputs(m.position, m.orientation, m.linear, m.angular)
        clock[0] += 1e-3
        k = carcass.before(k, clock[0])
        r = carcass.after(k, point(co_t, k.kappa, k.alpha, k.gamma, k.fz, 1.0, None, k.speed,
                                   None))
        f, t = wheel.wrench(k, r)
        return writer(m.sec, m.nanosec, *f, *t)

    cases = {
        'read_odometry': lambda: cdr.read_odometry(raw),
        'adapter.inputs': lambda: wheel.inputs(*state),
        'model (scalar path)': lambda: point(co, i.kappa, i.alpha, i.gamma, i.fz, 1.0, None,
                                             i.speed, None),
        'adapter.wrench, wheel frame': lambda: wheel.wrench(i, result),
        'adapter.wrench, world frame': lambda: world.wrench(i, result),
        'WrenchStampedWriter': lambda: writer(5, 6, *force, *torque),
        'all of it (bytes in, bytes out)': whole,
        'transient stage + model': transient_stage,
        'all of it, transient slip on': whole_transient,
        'for comparison: wheel_reference': lambda: wheel_kinematics(wheel.geometry, *state),
    }
    for name, fn in cases.items():
        best = min(timeit.repeat(fn, number=n, repeat=5)) / n
        print(f'{name:36s} {best * 1e6:6.2f} us')


if __name__ == '__main__':
    main()
