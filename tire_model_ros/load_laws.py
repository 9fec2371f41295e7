"""Load laws of the physical parameters (eq 59-67) and the eq 1-2 sensitivities.

Every law takes the normal load ``fz`` in N (an array of positive loads) and returns an
array in SI units. Rules shared by all laws (documented in the README):

* the laws are evaluated at ``min(max(Fz, LAW_LOAD_MIN), load_range[1])``: a fit is not
  extrapolated above the loads it was identified over (the author's code limits Fz to
  the tested maximum too);
* the peak-friction law is evaluated at ``max(Fz, load_floor)`` (eq 59, the author's code);
* every stiffness is kept >= 0 and every friction >= ``MU_MIN`` after the sensitivities.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING, NamedTuple

import numpy as np

if TYPE_CHECKING:
    from .parameters import TireParameters

from .point import EXP_LIMIT, LAW_LOAD_MIN, MU_MIN  # noqa: E402 - shared constants


class Coefficients:
    """Plain-float coefficients of one :class:`TireParameters`, laid out for evaluation."""

    __slots__ = (
        'load_max', 'fz0', 'load_floor', 'road', 'mux0', 'etax1', 'etax2', 'muy0', 'etay1',
        'etay2', 'dx1', 'dx2', 'dx3', 'dy1', 'dy2', 'dy3', 'epsx', 'epsy', 'log_form',
        'ca_m', 'fz_ca', 'c1', 'c2', 'ck_m', 'fz_ck', 'n', 'tz1', 'tz2', 'm0', 'm1', 'ecc',
        'tx1', 'tx2', 'tx3', 'cg1', 'cg2', 'ply', 'p_ref', 'u_ref', 't_ref', 'sens',
        'mu_du', 'has_sens', 'ln_fz0', 'ln_floor', 'ln_fz_ca', 'ln_fz_ck', 'point',
        'clip_mux', 'clip_muy', 'clip_ca', 'clip_ck', 'min_mux', 'min_muy', 'ca_sign',
        'cg_sign')

    def __init__(self, p: TireParameters) -> None:
        self.load_max = p['load_range'][1]
        self.fz0 = p['friction.nominal_load']
        self.load_floor = p['friction.load_floor']
        self.road = p['friction.road_scale']
        keys = ('peak', 'eta1', 'eta2')
        self.mux0, self.etax1, self.etax2 = (p[f'friction.x.{k}'] for k in keys)
        self.muy0, self.etay1, self.etay2 = (p[f'friction.y.{k}'] for k in keys)
        self.dx1, self.dx2, self.dx3 = p['friction.x.decay']
        self.dy1, self.dy2, self.dy3 = p['friction.y.decay']
        self.epsx = p['friction.x.sliding_factor']
        self.epsy = p['friction.y.sliding_factor']
        self.log_form = p['cornering_stiffness.form'] == 'log'
        self.ca_m = p['cornering_stiffness.saturation']
        self.fz_ca = p['cornering_stiffness.reference_load']
        self.c1 = p['cornering_stiffness.c1']
        self.c2 = p['cornering_stiffness.c2']
        self.ck_m = p['longitudinal_stiffness.reference']
        self.fz_ck = p['longitudinal_stiffness.reference_load']
        self.n = p['longitudinal_stiffness.exponent']
        self.tz1, self.tz2 = p['aligning_moment.trail']
        self.m0 = p['aligning_moment.m0']
        self.m1 = p['aligning_moment.m1']
        self.ecc = p['aligning_moment.eccentricity']
        self.tx1, self.tx2, self.tx3 = p['overturning_moment.arm']
        self.cg1, self.cg2 = p['camber.stiffness']
        self.ply = p['ply_steer']
        self.p_ref = p['operating_point.reference.pressure']
        self.u_ref = p['operating_point.reference.speed']
        self.t_ref = p['operating_point.reference.temperature']
        # sens[q] = (d/dp, d/du, d/dT) of quantity q, eq 1.
        self.sens = {q: tuple(p[f'operating_point.{v}.{q}']
                              for v in ('pressure', 'speed', 'temperature'))
                     for q in ('cornering_stiffness', 'longitudinal_stiffness', 'trail',
                               'overturning_arm', 'camber_stiffness')}
        self.mu_du = p['operating_point.speed.friction']
        self.has_sens = self.mu_du != 0.0 or any(any(s) for s in self.sens.values())
        # logarithms of the reference loads, for the one-log array path
        self.ln_fz0 = math.log(self.fz0)
        self.ln_floor = math.log(self.load_floor) if self.load_floor > 0.0 else None
        self.ln_fz_ca = math.log(self.fz_ca)
        self.ln_fz_ck = math.log(self.fz_ck)
        self._guards()
        #: the coefficients as one flat tuple, in the order tire_model_ros.point.point reads
        sens = self.sens
        self.point = (
            self.load_max, self.fz0, self.load_floor, self.road, self.mux0, self.etax1,
            self.etax2, self.muy0, self.etay1, self.etay2, self.dx1, self.dx2, self.dx3,
            self.dy1, self.dy2, self.dy3, self.epsx, self.epsy, self.log_form, self.ca_m,
            self.fz_ca, self.c1, self.c2, self.ck_m, self.fz_ck, self.n, self.tz1, self.tz2,
            self.m0, self.m1, self.ecc, self.tx1, self.tx2, self.tx3, self.cg1, self.cg2,
            self.ply, self.mu_du, self.has_sens, *sens['cornering_stiffness'],
            *sens['longitudinal_stiffness'], *sens['trail'], *sens['overturning_arm'],
            *sens['camber_stiffness'])

    def _guards(self) -> None:
        # The laws only see loads in [lo, load_max]: bound each exponent there, once, so
        # that the array path skips the guards that cannot trigger for this tire.
        lo = max(LAW_LOAD_MIN, self.load_floor)
        lnr = (math.log(lo) - self.ln_fz0, math.log(self.load_max) - self.ln_fz0)
        ex = _quad_range(self.etax1, self.etax2, *lnr)
        ey = _quad_range(self.etay1, self.etay2, *lnr)
        if self.log_form:
            xa = _quad_range(self.c1, self.c2, 0.0,
                             max(0.0, math.log(self.load_max) - self.ln_fz_ca))
        else:
            xa = _quad_range(self.c1, self.c2, LAW_LOAD_MIN / self.fz_ca,
                             self.load_max / self.fz_ca)
        xk = self.n * (math.log(self.load_max) - self.ln_fz_ck)
        self.clip_mux, self.clip_muy = ex[1] >= EXP_LIMIT, ey[1] >= EXP_LIMIT
        self.clip_ca, self.clip_ck = xa[1] >= EXP_LIMIT, xk >= EXP_LIMIT
        # smallest peak frictions before road scale and speed term (MU_MIN floor needed?)
        self.min_mux = self.mux0 * math.exp(min(ex[0], EXP_LIMIT))
        self.min_muy = self.muy0 * math.exp(min(ey[0], EXP_LIMIT))
        self.ca_sign = xa[1] <= 0.0  # -expm1(x) >= 0 wherever x <= 0
        cg = _quad_range(self.cg2, self.cg1, LAW_LOAD_MIN, self.load_max)
        self.cg_sign = cg[0] >= 0.0

    def offsets(self, pressure: float | None, speed: float | None,
                temperature: float | None) -> tuple[float, float, float]:
        """Deviations (dp [Pa], du [m/s], dT [K]) from the reference operating point."""
        dp = 0.0 if pressure is None else pressure - self.p_ref
        du = 0.0 if speed is None else speed - self.u_ref
        dt = 0.0 if temperature is None else temperature - self.t_ref
        return dp, du, dt

    def correction(self, quantity: str, dp: float, du: float, dt: float) -> float:
        """First-order operating-point correction of eq 1 for one quantity."""
        a, b, c = self.sens[quantity]
        return a * dp + b * du + c * dt


def _quad_range(a: float, b: float, lo: float, hi: float) -> tuple[float, float]:
    """Smallest and largest value of (b + a x) x for x in [lo, hi]."""
    xs = [lo, hi]
    if a != 0.0 and lo < -b / (2 * a) < hi:
        xs.append(-b / (2 * a))
    vals = [(b + a * x) * x for x in xs]
    return min(vals), max(vals)


class LoadLaws(NamedTuple):
    """Physical parameters at a load (arrays or floats, SI units)."""

    mu_px: np.ndarray   #: longitudinal peak friction [-] (eq 59, road scale, speed)
    mu_py: np.ndarray   #: lateral peak friction [-]
    decay_x: np.ndarray  #: longitudinal friction decay D_mu_x [-] (eq 60)
    decay_y: np.ndarray  #: lateral friction decay D_mu_y [-]
    c_alpha: np.ndarray  #: cornering stiffness [N/rad] (eq 63 or the 2007 ratio form)
    c_kappa: np.ndarray  #: longitudinal slip stiffness [N] (eq 64)
    trail: np.ndarray    #: pneumatic trail t_z [m] (eq 65)
    arm: np.ndarray      #: overturning-moment arm t_x [m] (eq 66)
    c_gamma: np.ndarray  #: camber stiffness [N/rad] (eq 67)


def _exp(x: np.ndarray, clip: bool = True) -> np.ndarray:
    # Only overflow needs a guard (numpy's exp underflows quietly to 0), and only where
    # the tire's bounds allow it.
    if clip:
        np.minimum(x, EXP_LIMIT, out=x)
    return np.exp(x, out=x)


def laws(c: Coefficients, fz: np.ndarray, road: float = 1.0, dp: float = 0.0,
         du: float = 0.0, dt: float = 0.0) -> LoadLaws:
    """Evaluate all load laws at the loads ``fz`` [N] (positive).

    ``dp, du, dt`` are the deviations from the reference operating point (eq 1-2) and
    ``road`` the road friction scale. One logarithm of the load serves every law: the
    floors of eq 59 and eq 63 are maxima of log loads, and eq 64 is an exponential of it.
    """
    fz = np.minimum(np.maximum(fz, LAW_LOAD_MIN), c.load_max)
    big_l = np.log(fz)
    lnr = big_l - c.ln_fz0 if c.ln_floor is None else np.maximum(big_l, c.ln_floor) - c.ln_fz0
    scale = c.road * road
    mux = _exp((c.etax2 + c.etax1 * lnr) * lnr, c.clip_mux)
    mux *= c.mux0
    muy = _exp((c.etay2 + c.etay1 * lnr) * lnr, c.clip_muy)
    muy *= c.muy0
    if c.mu_du != 0.0:
        mux += c.mu_du * du
        muy += c.mu_du * du
    mux *= scale
    muy *= scale
    dx = (c.dx1 * fz + c.dx2) * fz + c.dx3
    dy = (c.dy1 * fz + c.dy2) * fz + c.dy3
    # 1 - exp(x) as -expm1(x): near the zero of either form the difference cancels
    if c.log_form:
        lam = np.maximum(big_l - c.ln_fz_ca, 0.0)  # eq 63 holds above Fz_C_alpha_m
        x = (c.c2 + c.c1 * lam) * lam
    else:
        r = fz / c.fz_ca
        x = (c.c1 * r + c.c2) * r
    if c.clip_ca:
        np.minimum(x, EXP_LIMIT, out=x)
    ca = np.expm1(x, out=x)
    ca *= -c.ca_m
    ck = _exp(c.n * (big_l - c.ln_fz_ck), c.clip_ck)
    ck *= c.ck_m
    tz = (c.tz1 * fz + c.tz2) * fz
    tx = (c.tx1 * fz + c.tx2) * fz + c.tx3
    cg = (c.cg2 * fz + c.cg1) * fz
    if c.has_sens:
        ca += c.correction('cornering_stiffness', dp, du, dt)
        ck += c.correction('longitudinal_stiffness', dp, du, dt)
        tz += c.correction('trail', dp, du, dt)
        tx += c.correction('overturning_arm', dp, du, dt)
        cg += c.correction('camber_stiffness', dp, du, dt)
    # the guards below are skipped where the tire's bounds prove them idle (_guards)
    sens = c.has_sens
    if sens or c.mu_du != 0.0 or not c.min_mux * scale > MU_MIN:
        np.maximum(mux, MU_MIN, out=mux)
    if sens or c.mu_du != 0.0 or not c.min_muy * scale > MU_MIN:
        np.maximum(muy, MU_MIN, out=muy)
    if sens or not c.ca_sign:
        np.maximum(ca, 0.0, out=ca)
    if sens:
        np.maximum(ck, 0.0, out=ck)
    if sens or not c.cg_sign:
        np.maximum(cg, 0.0, out=cg)
    return LoadLaws(mux, muy, dx, dy, ca, ck, tz, tx, cg)
