"""
The model boundary and the basic variables (Pacejka 2012, eqs. 4.E1-4.E8).

SAE -> ISO-W, the optional mirror image, the numerical envelope, MFeval's limit checks
and low-speed model (``Solver.parseInputs``), then the normalised load and pressure,
the contact speeds and the scaled frictions every later stage reads.  The float form
(:func:`operating_point`, :func:`basic`) stands beside the array form
(:func:`operating_point_array`, :func:`basic_array`); the two give the same
:class:`Operating` and :class:`Basic` (fields floats, or arrays and floats).
"""

from math import cos, pi, sin, sqrt, tan
from typing import NamedTuple

import numpy as np

from .common import clip, EPSILON, HALF_PI, pick, sign
from .common import sin as sin_array

KAPPA_ENV = 1e6
SPEED_ENV = 1e4
OMEGA_ENV = 1e9
LOAD_ENV = 100.0        # times FNOMIN
PRES_ENV = 1e3          # times NOMPRES
PRES_MIN_ENV = 1e-3     # times NOMPRES (a pressure > 0 but below: taken as this)
MU_MIN = 1e-6
MU_MAX = 100.0
PHIT_ENV = 1e3          # |turn slip| envelope [1/m] (a 1 mm path radius)


class Operating(NamedTuple):
    """The inputs after the boundary, in ISO-W axes (SI units)."""

    kappa: float        # longitudinal slip, limits and low speed applied [-]
    alpha: float        # slip angle, limits and low speed applied [rad]
    gamma: float        # inclination, limited [rad]
    tan_a: float        # tan(alpha)
    Fz: float           # normal load, limited to FZMAX [N]
    Fz_low: float       # normal load, at least FZMIN (the aligning moment's) [N]
    uFz: float          # normal load, envelope only [N]
    ukappa: float       # longitudinal slip, envelope only [-]
    vx: float           # forward speed [m/s]
    p: float            # inflation pressure [Pa]
    mu: float           # road friction scale [-]
    om_in: float        # given wheel spin (0 = not given) [rad/s]
    phit: float         # turn slip, ISO-W (MFeval's phit) [1/m]
    ts: object          # scalar: bool; array: None (no element) or the mask
    red: object         # low-speed smoothing factor; None at speed
    clamped: object     # scalar: bool; array: bool mask
    above: object       # the load was above FZMAX (scalar bool, array mask)


class Basic(NamedTuple):
    """The basic variables of 4.E1-4.E8 (LMUV = 0, Amu = 1)."""

    dpi: float          # (4.E2b)
    dfz: float          # (4.E2a)
    dpi2: float
    dfz2: float
    avx: float          # |Vx|
    vcy: float          # (2.12), (4.E3)
    cos_ap: float       # cos(alpha') (4.E6), (4.E6a)
    LMUX_s: float       # (4.E7), (4.E8)
    LMUY_s: float
    sgn_vx: float
    reverse: object     # Vx < 0
    a_s: float          # alpha* (4.E3)
    g_s: float          # gamma* (4.E4)
    gamma2: float
    g_s2: float


_OPERATING = pick('limits mirror VXLOW INFLPRES NOMPRES FNOMIN PRESMIN PRESMAX FZMIN FZMAX '
                  'KPUMIN KPUMAX ALPMIN ALPMAX CAMMIN CAMMAX')


def operating_point(co, k_in: float, a_in: float, g_in: float, fz_in: float, mu: float,
                    vx: float, p: float, om_in: float, ts_in: float) -> tuple:
    """Apply the boundary, the envelope, the limits and low speed to finite floats."""
    (limits, mirror, VXLOW, INFLPRES, NOMPRES, FNOMIN, PRESMIN, PRESMAX, FZMIN, FZMAX,
     KPUMIN, KPUMAX, ALPMIN, ALPMAX, CAMMIN, CAMMAX) = co.picked[_OPERATING]
    clamped = False
    kappa = -k_in
    alpha = -a_in
    gamma = g_in
    ts = ts_in != 0.0
    phit = -ts_in                                  # ISO-W, MFeval's phit
    if mirror:
        alpha = -alpha
        gamma = -gamma
        phit = -phit
    if phit > PHIT_ENV or phit < -PHIT_ENV:
        phit = PHIT_ENV if phit > 0.0 else -PHIT_ENV
        clamped = True
    if p <= 0.0:
        p = INFLPRES
    Fz = fz_in if fz_in > 0.0 else 0.0          # MFeval: Fz < 0 -> 0
    above = fz_in > FZMAX
    if Fz > LOAD_ENV * FNOMIN:
        Fz = LOAD_ENV * FNOMIN
        clamped = True
    if kappa > KAPPA_ENV or kappa < -KAPPA_ENV:
        kappa = KAPPA_ENV if kappa > 0.0 else -KAPPA_ENV
        clamped = True
    if alpha > HALF_PI or alpha < -HALF_PI:
        alpha = HALF_PI if alpha > 0.0 else -HALF_PI
        clamped = True
    if gamma > HALF_PI or gamma < -HALF_PI:
        gamma = HALF_PI if gamma > 0.0 else -HALF_PI
        clamped = True
    if vx > SPEED_ENV or vx < -SPEED_ENV:
        vx = SPEED_ENV if vx > 0.0 else -SPEED_ENV
        clamped = True
    if p > PRES_ENV * NOMPRES:
        p = PRES_ENV * NOMPRES
        clamped = True
    elif p < PRES_MIN_ENV * NOMPRES:
        p = PRES_MIN_ENV * NOMPRES
        clamped = True
    if om_in > OMEGA_ENV or om_in < -OMEGA_ENV:
        om_in = OMEGA_ENV if om_in > 0.0 else -OMEGA_ENV
        clamped = True
    if not MU_MIN <= mu <= MU_MAX:
        mu = MU_MIN if mu < MU_MIN else MU_MAX
        clamped = True
    uFz = Fz
    ukappa = kappa
    red = None
    Fz_low = Fz
    if limits:                                      # MFeval Solver.parseInputs
        if ts:                                      # MFeval's turn-slip modifications
            phit = phit * cos(alpha)
            if abs(vx) <= VXLOW:
                phit = phit * abs(vx / VXLOW)
            if vx < 0.0:
                phit = -phit
        avx = abs(vx)
        if avx <= VXLOW:
            red = 1.0 - 0.5 * (1.0 + cos(pi * (vx / VXLOW)))
            kappa = kappa * abs(vx / VXLOW)
        speed_sum = avx + abs(tan(alpha) * vx)
        if speed_sum < VXLOW:
            alpha = alpha * (speed_sum / VXLOW)
        if alpha < ALPMIN or alpha > ALPMAX:
            alpha = ALPMIN if alpha < ALPMIN else ALPMAX
            clamped = True
        if gamma < CAMMIN or gamma > CAMMAX:
            gamma = CAMMIN if gamma < CAMMIN else CAMMAX
            clamped = True
        if Fz > FZMAX:
            Fz = FZMAX
            clamped = True
        Fz_low = Fz
        if Fz < FZMIN:
            Fz_low = FZMIN
            clamped = True
        if p < PRESMIN or p > PRESMAX:
            p = PRESMIN if p < PRESMIN else PRESMAX
            clamped = True
        if kappa < KPUMIN or kappa > KPUMAX:
            kappa = KPUMIN if kappa < KPUMIN else KPUMAX
            clamped = True
    return (kappa, alpha, gamma, tan(alpha), Fz, Fz_low, uFz, ukappa, vx, p,   # Operating
            mu, om_in, phit, ts, red, clamped, above)


_BASIC = pick('alpha_star NOMPRES LMUX LMUY fz0p')


def basic(co, alpha: float, gamma: float, tan_a: float, Fz: float, vx: float, p: float,
          mu: float) -> tuple:
    """Return the basic variables of 4.E1-4.E8 (floats), from the fields of the Operating."""
    alpha_star, NOMPRES, LMUX, LMUY, fz0p = co.picked[_BASIC]
    dpi = (p - NOMPRES) / NOMPRES                                # (4.E2b)
    dfz = (Fz - fz0p) / fz0p                                     # (4.E2a)
    avx = abs(vx)
    vcy = tan_a * avx                                              # (2.12), (4.E3)
    cos_ap = vx / (sqrt(vx * vx + vcy * vcy) + EPSILON)            # cos(4.E6), (4.E6a)
    sgn_vx = 1.0 if vx > 0.0 else (-1.0 if vx < 0.0 else 0.0)
    if alpha_star:
        a_s = tan_a * sgn_vx                                       # (4.E3)
        g_s = sin(gamma)                                           # (4.E4)
    else:
        a_s = alpha
        g_s = gamma
    return (dpi, dfz, dpi * dpi, dfz * dfz, avx, vcy, cos_ap,        # Basic
            LMUX * mu, LMUY * mu,                                  # (4.E7), (4.E8)
            sgn_vx, vx < 0.0, a_s, g_s, gamma * gamma, g_s * g_s)


def operating_point_array(co, envelope: bool, k_in, a_in, g_in, fz_in, mu, p, vx, om_in,
                          ts_in) -> Operating:
    """
    Apply the boundary, the envelope, the limits and low speed to one chunk.

    ``k_in`` .. ``fz_in`` are finite 1-D arrays; ``mu``, ``p``, ``vx``, ``om_in``,
    ``ts_in`` floats or arrays of their length; ``envelope`` tells whether any element
    lies outside the numerical envelope (the clips are skipped otherwise).
    """
    NOMPRES = co.NOMPRES
    VXLOW = co.VXLOW
    clamped = np.zeros(k_in.shape, dtype=bool)
    kappa = -k_in
    alpha = -a_in
    gamma = g_in
    ts = None
    phit = 0.0
    if np.any(ts_in != 0.0):
        ts = np.broadcast_to(ts_in != 0.0, k_in.shape)
        phit = np.broadcast_to(-ts_in, k_in.shape)
        if co.mirror:
            phit = -phit
        if envelope:
            phit = clip(phit, -PHIT_ENV, PHIT_ENV, clamped)
    if co.mirror:
        alpha = -alpha
        gamma = -gamma
    p = np.where(p <= 0.0, co.INFLPRES, p) if not isinstance(p, float) else (
        co.INFLPRES if p <= 0.0 else p)
    Fz = fz_in if fz_in.min() > 0.0 else np.where(fz_in > 0.0, fz_in, 0.0)   # MFeval: Fz<0 -> 0
    above = fz_in > co.FZMAX
    if envelope:
        Fz = clip(Fz, -np.inf, LOAD_ENV * co.FNOMIN, clamped)
        kappa = clip(kappa, -KAPPA_ENV, KAPPA_ENV, clamped)
        alpha = clip(alpha, -HALF_PI, HALF_PI, clamped)
        gamma = clip(gamma, -HALF_PI, HALF_PI, clamped)
        vx = clip(vx, -SPEED_ENV, SPEED_ENV, clamped)
        p = clip(p, PRES_MIN_ENV * NOMPRES, PRES_ENV * NOMPRES, clamped)
        om_in = clip(om_in, -OMEGA_ENV, OMEGA_ENV, clamped)
        mu = clip(mu, MU_MIN, MU_MAX, clamped)
    uFz = Fz
    ukappa = kappa
    red = None
    Fz_low = Fz
    tan_a = np.tan(alpha)
    if co.limits:                                   # MFeval Solver.parseInputs
        avx = np.abs(vx) if not isinstance(vx, float) else abs(vx)
        if ts is not None:                          # MFeval's turn-slip modifications
            phit = phit * np.cos(alpha)
            phit = np.where(avx <= VXLOW, phit * np.abs(vx / VXLOW), phit)
            phit = np.where(vx < 0.0, -phit, phit)
        low = avx <= VXLOW
        if isinstance(low, bool):
            if low:
                red = 1.0 - 0.5 * (1.0 + cos(pi * (vx / VXLOW)))
                kappa = kappa * abs(vx / VXLOW)
        elif np.count_nonzero(low):
            red = np.where(low, 1.0 - 0.5 * (1.0 + np.cos(np.pi * (vx / VXLOW))), 1.0)
            kappa = np.where(low, kappa * np.abs(vx / VXLOW), kappa)
        # |Vx| + |Vy| < VXLOW needs |Vx| < VXLOW: at speed nothing is reduced
        alpha_changed = False
        if (avx if isinstance(avx, float) else avx.min()) < VXLOW:
            speed_sum = np.abs(tan_a * vx)
            speed_sum += avx
            slow = speed_sum < VXLOW
            alpha_changed = bool(np.count_nonzero(slow))
            if alpha_changed:
                alpha = np.where(slow, alpha * (speed_sum / VXLOW), alpha)
        if alpha.min() < co.ALPMIN or alpha.max() > co.ALPMAX:
            clamped |= (alpha < co.ALPMIN) | (alpha > co.ALPMAX)
            alpha = np.clip(alpha, co.ALPMIN, co.ALPMAX)
            alpha_changed = True
        if alpha_changed:
            tan_a = np.tan(alpha)
        gamma = clip(gamma, co.CAMMIN, co.CAMMAX, clamped)
        Fz = clip(Fz, -np.inf, co.FZMAX, clamped)
        Fz_low = clip(Fz, co.FZMIN, np.inf, clamped)
        p = clip(p, co.PRESMIN, co.PRESMAX, clamped)
        kappa = clip(kappa, co.KPUMIN, co.KPUMAX, clamped)
    return Operating(kappa, alpha, gamma, tan_a, Fz, Fz_low, uFz, ukappa, vx, p, mu, om_in,
                     phit, ts, red, clamped, above)


def basic_array(co, x: Operating) -> Basic:
    """Return the basic variables of 4.E1-4.E8 (arrays, or floats where uniform)."""
    vx = x.vx
    NOMPRES = co.NOMPRES
    dpi = (x.p - NOMPRES) / NOMPRES                             # (4.E2b)
    dfz = (x.Fz - co.fz0p) / co.fz0p                            # (4.E2a)
    avx = np.abs(vx) if not isinstance(vx, float) else abs(vx)
    vcy = x.tan_a * avx                                         # (2.12), (4.E3)
    cos_ap = vx / (np.sqrt(vx * vx + vcy * vcy) + EPSILON)      # cos(4.E6), (4.E6a)
    sgn_vx = sign(vx)
    if co.alpha_star:
        a_s = x.tan_a * sgn_vx                                  # (4.E3)
        g_s = sin_array(x.gamma)                                # (4.E4)
    else:
        a_s = x.alpha
        g_s = x.gamma
    return Basic(dpi, dfz, dpi * dpi, dfz * dfz, avx, vcy, cos_ap,
                 co.LMUX * x.mu, co.LMUY * x.mu,                # (4.E7), (4.E8)
                 sgn_vx, vx < 0.0, a_s, g_s, x.gamma * x.gamma, g_s * g_s)
