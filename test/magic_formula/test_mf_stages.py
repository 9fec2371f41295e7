"""
Each Magic Formula stage: its float form and its array form agree on the same inputs.

The inputs of a stage are built by the float forms of the stages before it, one point
at a time, and stacked into arrays for the array form, so that a mismatch names the
stage and its equations, not one of the 23 outputs.  Batches: four of the MFeval example
tyres (MF 5.2, 6.1, 6.2, the book's), use modes 111, 121, 211, 221, at speed (forward
and reverse) and below VXLOW, with and without turn slip, random slips, loads (zero
among them), pressures, inclinations, road friction and given wheel spins.

Tolerance: |array - float| <= 1e-12 |float| + 1e-12 max|float| over the batch (the
array forms evaluate sin and cos by the half-angle tangent and group some products
differently; nothing else differs).
"""

from fixtures import mf_data as D
import numpy as np
import pytest
from tire_model_ros import load_tire
from tire_model_ros.magic_formula.stages import (
    combined,
    inputs,
    lateral,
    longitudinal,
    moments,
    radii,
    turn_slip,
)

REL = 1e-12
N = 48
TYRES = ('MagicFormula52_Parameters', 'MagicFormula61_Parameters',
         'MagicFormula62_Parameters', 'PacejkaBook_Defaults')
MODES = (111, 121, 211, 221)
EQUATIONS = {
    'operating_point': 'boundary, envelope, limits, low speed', 'basic': '4.E1-4.E8',
    'rolling': 'Re, omega (paper 1, 5, 7)', 'spin': 'turn slip phi (4.76, 4.90)',
    'fx0': '4.E9-4.E18', 'fy0': '4.E19-4.E30', 'fy0_g0': 'Fy0 at gamma = 0 (4.E32)',
    'fx': '4.E50-4.E57', 'fy': '4.E58-4.E67', 'mx': 'Mx', 'my': 'My (A48)',
    'mz': '4.E31-4.E47, 4.E71-4.E78', 'loaded': 'loaded radius', 'patch': 'contact patch',
}


def _raw_inputs(co, regime, turn, seed):
    rng = np.random.default_rng(seed)
    f0, p0, vlow = co.FNOMIN, co.NOMPRES, co.VXLOW
    fz = rng.uniform(0.0, 2.0 * f0, N)
    fz[::11] = 0.0
    if regime == 'speed':
        vx = np.where(rng.random(N) < 0.25, rng.uniform(-20.0, -5.0, N),
                      rng.uniform(5.0, 40.0, N))
    else:
        vx = rng.uniform(-0.9, 0.9, N) * vlow
    p = rng.uniform(0.7, 1.3, N) * p0
    p[::7] = 0.0
    om = np.where(rng.random(N) < 0.2, rng.uniform(10.0, 100.0, N), 0.0)
    ts = rng.uniform(-1.0, 1.0, N) if turn else np.zeros(N)
    ts[ts == 0.0] = 0.5 if turn else 0.0
    return (rng.uniform(-0.8, 0.8, N), rng.uniform(-0.5, 0.5, N),
            rng.uniform(-0.15, 0.15, N), fz, rng.uniform(0.5, 1.2, N), vx, p, om, ts)


def _stack(items):
    """Stack the float forms' named tuples into one of arrays (None stays None)."""
    if items[0] is None:
        return None
    cls = type(items[0])
    fields = []
    for name, *values in zip(cls._fields, *items):
        if name == 'red':
            fields.append(None if all(v is None for v in values)
                          else np.array([1.0 if v is None else v for v in values]))
        elif name == 'ts':
            fields.append(np.array(values) if any(values) else None)
        else:
            fields.append(np.array(values))
    return cls(*fields)


def _batches():
    for stem in TYRES:
        tire = load_tire(D.tir_path(stem))
        for mode in MODES:
            co = tire.replace({'evaluation_mode': mode}).coefficients
            for regime in ('speed', 'low'):
                for turn in (False, True):
                    seed = TYRES.index(stem) * 1000 + mode + (regime == 'low') * 7 + turn
                    yield f'{stem}/{mode}/{regime}/turn={turn}', co, turn, \
                        _raw_inputs(co, regime, turn, seed)


def _float_chain(co, raw, turn):
    """Run the float forms point by point; return {stage: [inputs, outputs]} stacked."""
    out = {k: [] for k in EQUATIONS}
    for args in zip(*(a.tolist() for a in raw)):
        k, a, g, fz, mu, vx, p, om, ts = args
        # the float forms return plain tuples (cheaper): named here to read their fields
        x = inputs.Operating._make(inputs.operating_point(co, k, a, g, fz, mu, vx, p, om, ts))
        b = inputs.Basic._make(inputs.basic(co, x.alpha, x.gamma, x.tan_a, x.Fz, x.vx, x.p,
                                            x.mu))
        r = radii.Rolling._make(radii.rolling(co, x.om_in, x.ukappa, x.vx, x.uFz, b.dpi))
        s = turn_slip.spin(co, x, b, r.om) if x.ts else None
        lon = longitudinal.Longitudinal._make(longitudinal.fx0(
            co, x.kappa, x.Fz, x.red, b.dpi, b.dfz, b.dpi2, b.dfz2, b.LMUX_s, b.reverse,
            b.gamma2, s))
        y = lateral.Lateral._make(lateral.fy0(
            co, x.tan_a, x.Fz, x.red, b.dpi, b.dfz, b.dpi2, b.LMUY_s, b.sgn_vx, b.reverse,
            b.a_s, b.g_s, b.g_s2, s))
        g0 = 0.0 if co.mf52 else lateral.fy0_g0(co, x.Fz, x.red, b.LMUY_s, b.reverse,
                                                b.a_s, b.g_s, y, s)
        fx = combined.fx(co, x.kappa, b.dfz, b.a_s, b.g_s2, lon.Fx0)
        c = combined.CombinedY._make(combined.fy(
            co, x.kappa, x.Fz, x.red, b.dfz, b.a_s, b.g_s, b.g_s2, y.Fy0, y.muy, y.zeta2,
            s is not None))
        values = {
            'operating_point': x, 'basic': b, 'rolling': r, 'spin': s, 'fx0': lon, 'fy0': y,
            'fy0_g0': g0, 'fx': fx, 'fy': c, 'mx': moments.mx(co, x.gamma, x.Fz, b.dpi, c.Fy),
            'my': moments.my(co, x.uFz, x.ukappa, x.vx, x.p, b.avx, b.gamma2, b.reverse, fx),
            'mz': moments.mz(co, x.kappa, x.gamma, x.Fz, x.Fz_low, x.phit, x.red, b.dpi, b.dfz,
                             b.dfz2, b.cos_ap, b.LMUY_s, b.sgn_vx, b.a_s, b.g_s, b.gamma2, y.muy,
                             y.Kya, y.SHy, y.SVy, y.By, y.Cy, y.zeta2, lon.Kxk, fx, c, g0, s),
            'loaded': radii.loaded(co, x.gamma, r, fx, c.Fy, x.uFz, x.Fz, x.Fz_low),
            'patch': radii.contact_patch(co, r.cz, x.uFz)}
        for key, value in values.items():
            out[key].append(value)
    return {k: (_stack(v) if hasattr(v[0], '_fields') or v[0] is None else np.array(v))
            for k, v in out.items()}


BATCHES = list(_batches())
CHAINS = {label: _float_chain(co, raw, turn) for label, co, turn, raw in BATCHES}


def _check(bad, label, stage, field, got, want):
    want = np.asarray(want, dtype=float)
    got = np.broadcast_to(np.asarray(got, dtype=float), want.shape)
    scale = float(np.max(np.abs(want))) if want.size else 0.0
    err = np.abs(got - want)
    tol = REL * np.abs(want) + REL * scale
    if not np.all(err <= tol):
        i = int(np.argmax(err - tol))
        bad.append(f'{label} {stage} ({EQUATIONS[stage]}) {field}: array {got[i]!r}, '
                   f'float {want[i]!r} (element {i})')


def _array_forms(co, f, raw):
    """Evaluate every array form on the stacked inputs of the float chain ``f``."""
    x, b, r, s, y, c = (f['operating_point'], f['basic'], f['rolling'], f['spin'],
                        f['fy0'], f['fy'])
    fz_zero = x.Fz == 0.0
    fz_zero = fz_zero if fz_zero.any() else None
    n = len(x.Fz)
    lon = longitudinal.fx0_array(co, x, b, s, fz_zero, np.empty(n))
    m = moments.mz_coefficients_array(co, x, b, y, s, fz_zero)
    Mz, Mzr, spin_moment = moments.mz_array(co, x, b, y, m, f['fx0'].Kxk, f['fx'], c,
                                            f['fy0_g0'] if not co.mf52 else None, s,
                                            t := np.empty(n))
    return {
        'operating_point': inputs.operating_point_array(co, True, *raw[:5], raw[6], raw[5],
                                                        raw[7], raw[8]),
        'basic': inputs.basic_array(co, x),
        'rolling': radii.rolling_array(co, x.om_in, x.ukappa, x.vx, x.uFz, b.dpi),
        'spin': turn_slip.spin_array(co, x, b, r.om) if s is not None else None,
        'fx0': lon, 'fy0': lateral.fy0_array(co, x, b, s, fz_zero),
        'fy0_g0': None if co.mf52 else lateral.fy0_g0_array(co, x, b, y, s),
        'fx': combined.fx_array(co, x.kappa, b.dfz, b.a_s, b.g_s2, f['fx0'].Fx0,
                                np.empty(n)),
        'fy': combined.fy_array(co, x, b, y.Fy0, y.muy, y.zeta2, s is not None),
        'mx': moments.mx_array(co, x.gamma, x.Fz, b.dpi, c.Fy),
        'my': moments.my_array(co, x.uFz, x.ukappa, x.vx, x.p, b.avx, b.gamma2, b.reverse,
                               f['fx']),
        'mz': (Mz, t, Mzr, 0.0 if spin_moment is None else spin_moment),
        'loaded': radii.loaded_array(co, x.gamma, r, f['fx'], c.Fy, x.uFz, x.Fz_low, fz_zero),
        'patch': radii.contact_patch_array(co, r.cz, x.uFz)}


@pytest.mark.parametrize('stage', list(EQUATIONS))
def test_float_and_array_form_agree(stage):
    bad = []
    checked = 0
    for label, co, _, raw in BATCHES:
        f = CHAINS[label]
        want, got = f[stage], _array_forms(co, f, raw)[stage]
        if stage == 'fy0_g0' and co.mf52 or stage == 'spin' and want is None:
            continue
        checked += 1
        if stage == 'loaded':
            keep = ~got[2] if got[2] is not None else slice(None)   # MF 6.2 degenerate
            for j, field in enumerate(('Rl', 'rho')):
                _check(bad, label, stage, field, got[j][keep], want[:, j][keep])
        elif stage in ('mz', 'patch'):
            names = ('Mz', 't', 'Mzr', 'spin moment') if stage == 'mz' else ('2a', '2b')
            for j, field in enumerate(names):
                _check(bad, label, stage, field, got[j], want[:, j])
        elif isinstance(want, np.ndarray):
            _check(bad, label, stage, stage, got, want)
        else:
            for field, w, g in zip(type(want)._fields, want, got):
                if field == 'phit' and want.ts is None or g is None and field.startswith('SVyk'):
                    continue
                if field in ('red', 'ts'):
                    assert (w is None) == (g is None), (label, stage, field)
                    if w is None:
                        continue
                _check(bad, label, stage, field, g, w)
    assert checked >= len(TYRES) * len(MODES) * 2
    assert not bad, '\n'.join(bad[:20])
