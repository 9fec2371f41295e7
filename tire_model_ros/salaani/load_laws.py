"""
Load laws of the physical parameters (eq 59-67) and the eq 1-2 sensitivities.

Each law is written here once a path: :func:`laws` is the float form (one load, plain
``math``, the scalar path :mod:`.point` calls it) and :func:`laws_array` the array form
(the array path :mod:`.arrays` and :mod:`.sanity` call it), law by law in the same order.
A test holds the two forms of each law equal on random loads. Both take the normal load
``fz`` in N (positive) and return the :class:`LoadLaws` in SI units, under the same rules:

* the laws are evaluated at ``min(max(Fz, LAW_LOAD_MIN), load_range[1])``: a fit is not
  extrapolated above the loads it was identified over (the author's code limits Fz to
  the tested maximum too);
* the peak-friction law is evaluated at ``max(Fz, load_floor)`` (eq 59, the author's code);
* every stiffness is kept >= 0 and every friction >= ``MU_MIN`` after the sensitivities.
"""

from __future__ import annotations

from collections.abc import Sequence
from math import exp, expm1, log
from typing import Any, NamedTuple

import numpy as np

from .coefficients import Coefficients, EXP_LIMIT, LAW_LOAD_MIN, MU_MIN


class LoadLaws(NamedTuple):
    """Physical parameters at a load (floats or arrays, SI units)."""

    mu_px: Any    #: longitudinal peak friction [-] (eq 59, road scale, speed)
    mu_py: Any    #: lateral peak friction [-]
    decay_x: Any  #: longitudinal friction decay D_mu_x [-] (eq 60)
    decay_y: Any  #: lateral friction decay D_mu_y [-]
    c_alpha: Any  #: cornering stiffness [N/rad] (eq 63 or the 2007 ratio form)
    c_kappa: Any  #: longitudinal slip stiffness [N] (eq 64)
    trail: Any    #: pneumatic trail t_z [m] (eq 65)
    arm: Any      #: overturning-moment arm t_x [m] (eq 66)
    c_gamma: Any  #: camber stiffness [N/rad] (eq 67)


def laws(law_flat: tuple, fz: float, road: float = 1.0, dp: float = 0.0, du: float = 0.0,
         dt: float = 0.0) -> tuple[float, ...]:
    """
    Evaluate all load laws at one load ``fz`` [N] (positive): the float form.

    ``law_flat`` is the tire's ``Coefficients.law_flat``, ``dp, du, dt`` are the
    deviations from the reference operating point (eq 1-2) and ``road`` the road friction
    scale. Returns the nine laws as a plain tuple in the order of :class:`LoadLaws` (the
    scalar path unpacks it). Conditional expressions stand for min()/max() (faster in
    CPython, and compiled alike by numba).
    """
    # the names of coefficients.LAW_FIELDS, in order (a test holds them so)
    (load_max, fz0, load_floor, mux0, etax1, etax2, muy0, etay1, etay2, dx1, dx2, dx3, dy1,
     dy2, dy3, log_form, ca_m, fz_ca, c1, c2, ck_m, n_exp, tz1, tz2, tx1, tx2, tx3, cg1, cg2,
     mu_du, has_sens, ln_fz_ca, ln_fz_ck, sens) = law_flat
    fl = load_max if fz > load_max else (LAW_LOAD_MIN if fz < LAW_LOAD_MIN else fz)
    # eq 59, peak friction
    lnr = log((fl if fl > load_floor else load_floor) / fz0)
    ex = (etax2 + etax1 * lnr) * lnr
    ey = (etay2 + etay1 * lnr) * lnr
    mux = (mux0 * exp(ex if ex < EXP_LIMIT else EXP_LIMIT) + mu_du * du) * road
    muy = (muy0 * exp(ey if ey < EXP_LIMIT else EXP_LIMIT) + mu_du * du) * road
    mux = mux if mux > MU_MIN else MU_MIN
    muy = muy if muy > MU_MIN else MU_MIN
    # eq 60, friction decay
    dx = (dx1 * fl + dx2) * fl + dx3
    dy = (dy1 * fl + dy2) * fl + dy3
    # eq 63 or the 2007 ratio form, cornering stiffness; logarithms of ratios as
    # differences, as the array form takes them: fl / fz_ca overflows for a reference load
    # near the smallest double
    ln_fl = log(fl)
    if log_form:
        lam = ln_fl - ln_fz_ca if fl > fz_ca else 0.0  # eq 63 holds above Fz_C_alpha_m
        x = (c2 + c1 * lam) * lam
    else:
        r = fl / fz_ca
        x = (c1 * r + c2) * r
    ca = -ca_m * expm1(x if x < EXP_LIMIT else EXP_LIMIT)  # 1 - exp(x), no cancelling
    # eq 64, longitudinal slip stiffness
    xk = n_exp * (ln_fl - ln_fz_ck)
    ck = ck_m * exp(xk if xk < EXP_LIMIT else EXP_LIMIT)
    # eq 65-67, trail, overturning arm, camber stiffness
    tz = (tz1 * fl + tz2) * fl
    tx = (tx1 * fl + tx2) * fl + tx3
    cg = (cg2 * fl + cg1) * fl
    if has_sens:  # eq 1
        # the names of coefficients.SENS_FIELDS, in order (a test holds them so)
        (s_ca_p, s_ca_u, s_ca_t, s_ck_p, s_ck_u, s_ck_t, s_tz_p, s_tz_u, s_tz_t, s_tx_p,
         s_tx_u, s_tx_t, s_cg_p, s_cg_u, s_cg_t) = sens
        ca += s_ca_p * dp + s_ca_u * du + s_ca_t * dt
        ck += s_ck_p * dp + s_ck_u * du + s_ck_t * dt
        tz += s_tz_p * dp + s_tz_u * du + s_tz_t * dt
        tx += s_tx_p * dp + s_tx_u * du + s_tx_t * dt
        cg += s_cg_p * dp + s_cg_u * du + s_cg_t * dt
    ca = ca if ca > 0.0 else 0.0
    ck = ck if ck > 0.0 else 0.0
    cg = cg if cg > 0.0 else 0.0
    # the names of LoadLaws._fields in order (a test holds them so)
    return (mux, muy, dx, dy, ca, ck, tz, tx, cg)


def _exp(x: np.ndarray, clip: bool = True) -> np.ndarray:
    # exp(x) in place. Only overflow needs a guard (numpy's exp underflows quietly to 0),
    # and only where the tire's bounds allow it.
    if clip:
        np.minimum(x, EXP_LIMIT, out=x)
    return np.exp(x, out=x)


def laws_array(c: Coefficients, fz: np.ndarray, road: float = 1.0, dp: float = 0.0,
               du: float = 0.0, dt: float = 0.0, out: Sequence[np.ndarray] | None = None,
               work: Sequence[np.ndarray] | None = None) -> LoadLaws:
    """
    Evaluate all load laws at the loads ``fz`` [N] (positive): the array form.

    ``dp, du, dt`` are the deviations from the reference operating point (eq 1-2) and
    ``road`` the road friction scale. One logarithm of the load serves every law: the
    floors of eq 59 and eq 63 are maxima of log loads, and eq 64 is an exponential of it.
    ``out`` (nine arrays of the shape of ``fz``, in the order of :class:`LoadLaws`)
    receives the laws and ``work`` (three such arrays) holds the temporaries; each is
    allocated when not given. ``fz`` is not written.
    """
    g = c.guards
    if out is None:
        out = np.empty((9,) + np.shape(fz))
    if work is None:
        work = np.empty((3,) + np.shape(fz))
    mux, muy, dx, dy, ca, ck, tz, tx, cg = out
    fl, big_l, lnr = work
    np.maximum(fz, LAW_LOAD_MIN, out=fl)
    np.minimum(fl, c.load_max, out=fl)
    np.log(fl, out=big_l)
    # eq 59, peak friction
    if g.has_floor:
        np.maximum(big_l, g.ln_floor, out=lnr)
        lnr -= g.ln_fz0
    else:
        np.subtract(big_l, g.ln_fz0, out=lnr)
    _exp(_quadratic(lnr, c.etax1, c.etax2, mux), g.clip_mux)
    mux *= c.mux0
    _exp(_quadratic(lnr, c.etay1, c.etay2, muy), g.clip_muy)
    muy *= c.muy0
    if c.mu_du != 0.0:
        mux += c.mu_du * du
        muy += c.mu_du * du
    mux *= road
    muy *= road
    # eq 60, friction decay
    _quadratic(fl, c.dx1, c.dx2, dx)
    dx += c.dx3
    _quadratic(fl, c.dy1, c.dy2, dy)
    dy += c.dy3
    # eq 63 or the 2007 ratio form, cornering stiffness; 1 - exp(x) as -expm1(x): near the
    # zero of either form the difference cancels
    if c.log_form:
        lam = np.subtract(big_l, g.ln_fz_ca, out=lnr)
        np.maximum(lam, 0.0, out=lam)  # eq 63 holds above Fz_C_alpha_m
        _quadratic(lam, c.c1, c.c2, ca)
    else:
        r = np.divide(fl, c.fz_ca, out=lnr)
        _quadratic(r, c.c1, c.c2, ca)
    if g.clip_ca:
        np.minimum(ca, EXP_LIMIT, out=ca)
    np.expm1(ca, out=ca)
    ca *= -c.ca_m
    # eq 64, longitudinal slip stiffness
    np.subtract(big_l, g.ln_fz_ck, out=ck)
    ck *= c.n_exp
    _exp(ck, g.clip_ck)
    ck *= c.ck_m
    # eq 65-67, trail, overturning arm, camber stiffness
    _quadratic(fl, c.tz1, c.tz2, tz)
    _quadratic(fl, c.tx1, c.tx2, tx)
    tx += c.tx3
    _quadratic(fl, c.cg2, c.cg1, cg)
    sens = c.has_sens
    if sens:  # eq 1
        ca += c.s_ca_p * dp + c.s_ca_u * du + c.s_ca_t * dt
        ck += c.s_ck_p * dp + c.s_ck_u * du + c.s_ck_t * dt
        tz += c.s_tz_p * dp + c.s_tz_u * du + c.s_tz_t * dt
        tx += c.s_tx_p * dp + c.s_tx_u * du + c.s_tx_t * dt
        cg += c.s_cg_p * dp + c.s_cg_u * du + c.s_cg_t * dt
    # the guards below are skipped where the tire's bounds prove them idle
    if sens or c.mu_du != 0.0 or not g.min_mux * road > MU_MIN:
        np.maximum(mux, MU_MIN, out=mux)
    if sens or c.mu_du != 0.0 or not g.min_muy * road > MU_MIN:
        np.maximum(muy, MU_MIN, out=muy)
    if sens or not g.ca_sign:
        np.maximum(ca, 0.0, out=ca)
    if sens:
        np.maximum(ck, 0.0, out=ck)
    if sens or not g.cg_sign:
        np.maximum(cg, 0.0, out=cg)
    return LoadLaws(mu_px=mux, mu_py=muy, decay_x=dx, decay_y=dy, c_alpha=ca, c_kappa=ck,
                    trail=tz, arm=tx, c_gamma=cg)


def _quadratic(x: np.ndarray, a: float, b: float, out: np.ndarray) -> np.ndarray:
    # (a x + b) x into out, in the float operations of the float form's (b + a * x) * x
    np.multiply(x, a, out=out)
    out += b
    out *= x
    return out
