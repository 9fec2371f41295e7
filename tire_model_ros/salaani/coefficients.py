"""
The coefficients of one Salaani tire, by name, prepared once for evaluation.

:func:`compile_coefficients` turns a checked parameter set into a :class:`Coefficients`
NamedTuple of plain floats and flags, built by field name. The scalar path
(:mod:`.point`) unpacks its ``flat`` copy at its top and the float form of the load laws
its ``law_flat`` (a test holds the unpacked names to the fields);
the array path (:mod:`.arrays`, :mod:`.load_laws`) reads the fields by name. Its last
field, :class:`ArrayGuards`, holds what the array path derives from the parameters once
per tire: logarithms of the reference loads and the bounds that let it skip guards that
cannot trigger.
"""

from __future__ import annotations

from collections.abc import Mapping
import math
from typing import Any, NamedTuple

#: Smallest peak friction kept (a frictionless road is the limit, but sigma needs mu > 0).
MU_MIN = 1e-6
#: exp() arguments are clipped above at EXP_LIMIT so that no law can overflow.
EXP_LIMIT = 700.0
#: Laws are evaluated at a load of at least this [N], so that no logarithm sees 0.
LAW_LOAD_MIN = 1e-100


class ArrayGuards(NamedTuple):
    """
    What the array path derives from the coefficients once per tire.

    Logarithms of the reference loads (one logarithm of the load then serves every law)
    and the bounds of each law over the load range, which let the array path skip the
    guards that cannot trigger for this tire.
    """

    ln_fz0: float       #: ln(fz0)
    has_floor: bool     #: load_floor > 0
    ln_floor: float     #: ln(load_floor) (0 without a floor)
    ln_fz_ca: float     #: ln(fz_ca)
    ln_fz_ck: float     #: ln(fz_ck)
    clip_mux: bool      #: the eq 59 exponent can reach EXP_LIMIT in the load range (x)
    clip_muy: bool      #: the same, lateral
    clip_ca: bool       #: the C_alpha exponent can reach EXP_LIMIT
    clip_ck: bool       #: the C_kappa exponent can reach EXP_LIMIT
    min_mux: float      #: smallest eq 59 friction in the load range, before road scale (x)
    min_muy: float      #: the same, lateral
    ca_sign: bool       #: C_alpha >= 0 everywhere in the load range without clipping
    cg_sign: bool       #: C_gamma >= 0 everywhere in the load range without clipping


class Coefficients(NamedTuple):
    """Plain-float coefficients of one tire (SI units; the schema's names in brackets)."""

    load_max: float     #: [load_range][1] [N]
    fz0: float          #: [friction.nominal_load] [N]
    load_floor: float   #: [friction.load_floor] [N]
    mux0: float         #: [friction.x.peak]
    etax1: float        #: [friction.x.eta1]
    etax2: float        #: [friction.x.eta2]
    muy0: float         #: [friction.y.peak]
    etay1: float        #: [friction.y.eta1]
    etay2: float        #: [friction.y.eta2]
    dx1: float          #: [friction.x.decay][0] [1/N^2]
    dx2: float          #: [friction.x.decay][1] [1/N]
    dx3: float          #: [friction.x.decay][2]
    dy1: float          #: [friction.y.decay][0]
    dy2: float          #: [friction.y.decay][1]
    dy3: float          #: [friction.y.decay][2]
    epsx: float         #: [friction.x.sliding_factor]
    epsy: float         #: [friction.y.sliding_factor]
    log_form: bool      #: [cornering_stiffness.form] is log (eq 63), else the 2007 ratio
    ca_m: float         #: [cornering_stiffness.saturation] [N/rad]
    fz_ca: float        #: [cornering_stiffness.reference_load] [N]
    c1: float           #: [cornering_stiffness.c1]
    c2: float           #: [cornering_stiffness.c2]
    ck_m: float         #: [longitudinal_stiffness.reference] [N]
    fz_ck: float        #: [longitudinal_stiffness.reference_load] [N]
    n_exp: float        #: [longitudinal_stiffness.exponent]
    tz1: float          #: [aligning_moment.trail][0] [m/N^2]
    tz2: float          #: [aligning_moment.trail][1] [m/N]
    m0: float           #: [aligning_moment.m0]
    m1: float           #: [aligning_moment.m1]
    ecc: float          #: [aligning_moment.eccentricity] [m]
    tx1: float          #: [overturning_moment.arm][0] [m/N^2]
    tx2: float          #: [overturning_moment.arm][1] [m/N]
    tx3: float          #: [overturning_moment.arm][2] [m]
    cg1: float          #: [camber.stiffness][0] [1/rad]
    cg2: float          #: [camber.stiffness][1] [1/(N rad)]
    ply: float          #: [ply_steer] [rad]
    p_ref: float        #: [operating_point.reference.pressure] [Pa]
    u_ref: float        #: [operating_point.reference.speed] [m/s]
    t_ref: float        #: [operating_point.reference.temperature] [K]
    mu_du: float        #: [operating_point.speed.friction] [1/(m/s)]
    has_sens: bool      #: any eq 1-2 sensitivity is non-zero
    s_ca_p: float       #: d(cornering_stiffness)/d(pressure), and so on: eq 1
    s_ca_u: float
    s_ca_t: float
    s_ck_p: float
    s_ck_u: float
    s_ck_t: float
    s_tz_p: float
    s_tz_u: float
    s_tz_t: float
    s_tx_p: float
    s_tx_u: float
    s_tx_t: float
    s_cg_p: float
    s_cg_u: float
    s_cg_t: float
    #: the coefficients the float form of the load laws reads, as a plain tuple in the
    #: order of LAW_FIELDS (it unpacks 34 names rather than all of ``flat``)
    law_flat: tuple
    guards: ArrayGuards  #: what the array path derives from these, once per tire
    #: every field above as a plain tuple, for the scalar path's unpacking (a tuple
    #: subclass such as this one unpacks through the iterator protocol, 2.5x slower)
    flat: tuple


#: The names of ``Coefficients.law_flat``: fields of Coefficients, two logarithms of its
#: ArrayGuards, and ``sens``, the fifteen eq 1 sensitivities s_ca_p ... s_cg_t in order.
LAW_FIELDS = ('load_max', 'fz0', 'load_floor', 'mux0', 'etax1', 'etax2', 'muy0', 'etay1',
              'etay2', 'dx1', 'dx2', 'dx3', 'dy1', 'dy2', 'dy3', 'log_form', 'ca_m', 'fz_ca',
              'c1', 'c2', 'ck_m', 'n_exp', 'tz1', 'tz2', 'tx1', 'tx2', 'tx3', 'cg1', 'cg2',
              'mu_du', 'has_sens', 'ln_fz_ca', 'ln_fz_ck', 'sens')
#: The names of ``sens`` in ``law_flat``.
SENS_FIELDS = ('s_ca_p', 's_ca_u', 's_ca_t', 's_ck_p', 's_ck_u', 's_ck_t', 's_tz_p', 's_tz_u',
               's_tz_t', 's_tx_p', 's_tx_u', 's_tx_t', 's_cg_p', 's_cg_u', 's_cg_t')


def quad_range(a: float, b: float, lo: float, hi: float) -> tuple[float, float]:
    """Smallest and largest value of (b + a x) x for x in [lo, hi]."""
    xs = [lo, hi]
    if a != 0.0 and lo < -b / (2 * a) < hi:
        xs.append(-b / (2 * a))
    vals = [(b + a * x) * x for x in xs]
    return min(vals), max(vals)


def compile_coefficients(v: Mapping[str, Any]) -> Coefficients:
    """Build the :class:`Coefficients` of a checked parameter set (flat names)."""
    keys = ('pressure', 'speed', 'temperature')
    sens = {q: [v[f'operating_point.{var}.{q}'] for var in keys]
            for q in ('cornering_stiffness', 'longitudinal_stiffness', 'trail',
                      'overturning_arm', 'camber_stiffness')}
    mu_du = v['operating_point.speed.friction']
    load_max = v['load_range'][1]
    fz0, load_floor = v['friction.nominal_load'], v['friction.load_floor']
    dx1, dx2, dx3 = v['friction.x.decay']
    dy1, dy2, dy3 = v['friction.y.decay']
    tz1, tz2 = v['aligning_moment.trail']
    tx1, tx2, tx3 = v['overturning_moment.arm']
    cg1, cg2 = v['camber.stiffness']
    log_form = v['cornering_stiffness.form'] == 'log'
    c1, c2 = v['cornering_stiffness.c1'], v['cornering_stiffness.c2']
    fz_ca = v['cornering_stiffness.reference_load']
    fz_ck = v['longitudinal_stiffness.reference_load']
    n_exp = v['longitudinal_stiffness.exponent']
    mux0, etax1, etax2 = (v[f'friction.x.{k}'] for k in ('peak', 'eta1', 'eta2'))
    muy0, etay1, etay2 = (v[f'friction.y.{k}'] for k in ('peak', 'eta1', 'eta2'))
    ln_fz0 = math.log(fz0)
    # The laws only see loads in [lo, load_max]: bound each exponent there, once, so that
    # the array path skips the guards that cannot trigger for this tire.
    lo = max(LAW_LOAD_MIN, load_floor)
    lnr = (math.log(lo) - ln_fz0, math.log(load_max) - ln_fz0)
    ex = quad_range(etax1, etax2, *lnr)
    ey = quad_range(etay1, etay2, *lnr)
    if log_form:
        xa = quad_range(c1, c2, 0.0, max(0.0, math.log(load_max) - math.log(fz_ca)))
    else:
        xa = quad_range(c1, c2, LAW_LOAD_MIN / fz_ca, load_max / fz_ca)
    xk = n_exp * (math.log(load_max) - math.log(fz_ck))
    cg = quad_range(cg2, cg1, LAW_LOAD_MIN, load_max)
    s_ca, s_ck, s_tz = (sens['cornering_stiffness'], sens['longitudinal_stiffness'],
                        sens['trail'])
    s_tx, s_cg = sens['overturning_arm'], sens['camber_stiffness']
    named = Coefficients(
        load_max=load_max, fz0=fz0, load_floor=load_floor, mux0=mux0, etax1=etax1,
        etax2=etax2, muy0=muy0, etay1=etay1, etay2=etay2, dx1=dx1, dx2=dx2, dx3=dx3,
        dy1=dy1, dy2=dy2, dy3=dy3, epsx=v['friction.x.sliding_factor'],
        epsy=v['friction.y.sliding_factor'], log_form=log_form,
        ca_m=v['cornering_stiffness.saturation'], fz_ca=fz_ca, c1=c1, c2=c2,
        ck_m=v['longitudinal_stiffness.reference'], fz_ck=fz_ck, n_exp=n_exp, tz1=tz1,
        tz2=tz2, m0=v['aligning_moment.m0'], m1=v['aligning_moment.m1'],
        ecc=v['aligning_moment.eccentricity'], tx1=tx1, tx2=tx2, tx3=tx3, cg1=cg1, cg2=cg2,
        ply=v['ply_steer'], p_ref=v['operating_point.reference.pressure'],
        u_ref=v['operating_point.reference.speed'],
        t_ref=v['operating_point.reference.temperature'], mu_du=mu_du,
        has_sens=mu_du != 0.0 or any(any(s) for s in sens.values()),
        s_ca_p=s_ca[0], s_ca_u=s_ca[1], s_ca_t=s_ca[2], s_ck_p=s_ck[0], s_ck_u=s_ck[1],
        s_ck_t=s_ck[2], s_tz_p=s_tz[0], s_tz_u=s_tz[1], s_tz_t=s_tz[2], s_tx_p=s_tx[0],
        s_tx_u=s_tx[1], s_tx_t=s_tx[2], s_cg_p=s_cg[0], s_cg_u=s_cg[1], s_cg_t=s_cg[2],
        guards=ArrayGuards(
            ln_fz0=ln_fz0, has_floor=load_floor > 0.0,
            ln_floor=math.log(load_floor) if load_floor > 0.0 else 0.0,
            ln_fz_ca=math.log(fz_ca), ln_fz_ck=math.log(fz_ck),
            clip_mux=ex[1] >= EXP_LIMIT, clip_muy=ey[1] >= EXP_LIMIT,
            clip_ca=xa[1] >= EXP_LIMIT, clip_ck=xk >= EXP_LIMIT,
            min_mux=mux0 * math.exp(min(ex[0], EXP_LIMIT)),
            min_muy=muy0 * math.exp(min(ey[0], EXP_LIMIT)),
            ca_sign=xa[1] <= 0.0,  # -expm1(x) >= 0 wherever x <= 0
            cg_sign=cg[0] >= 0.0),
        law_flat=(), flat=())
    by_name = {**named._asdict(), **named.guards._asdict(),
               'sens': tuple(getattr(named, f) for f in SENS_FIELDS)}
    named = named._replace(law_flat=tuple(by_name[f] for f in LAW_FIELDS))
    return named._replace(flat=tuple(named)[:-1])


def offsets(co: Coefficients, pressure: float | None, speed: float | None,
            temperature: float | None) -> tuple[float, float, float]:
    """
    Deviations (dp [Pa], du [m/s], dT [K]) from the reference operating point.

    None stands for the reference itself (no deviation).
    """
    dp = 0.0 if pressure is None else pressure - co.p_ref
    du = 0.0 if speed is None else speed - co.u_ref
    dt = 0.0 if temperature is None else temperature - co.t_ref
    return dp, du, dt
