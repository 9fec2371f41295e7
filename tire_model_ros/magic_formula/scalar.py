"""
Scalar Magic Formula evaluation: one wheel, Python floats, ``math`` only.

Axes at the interface (SAE J670 tyre axes: x forward, y right, z down):

* inputs: ``kappa`` = (u - R omega)/u, positive when braking; ``alpha`` =
  atan(v/u), positive when the wheel moves to its right; ``gamma`` inclination,
  positive with the wheel top leaning right; ``fz`` normal load, > 0 pressing on
  the road [N];
* outputs: force and moment of the road on the tyre in SAE axes, ``fz`` echoing the
  load (positive).

The Magic Formula is written in ISO-W axes (x forward, y left, z up; kappa positive
when driving), so the model boundary converts::

    kappa_iso = -kappa_sae    alpha_iso = -alpha_sae    gamma_iso = gamma_sae
    fx_sae = fx_iso    fy_sae = -fy_iso    mx_sae = mx_iso
    my_sae = -my_iso   mz_sae = -mz_iso    (fz: the load, positive in both)

The equations are the steady-state MF 5.2 / 6.1 / 6.2 of Pacejka, *Tire and Vehicle
Dynamics*, 3rd ed. (2012), section 4.3.2, eqs. (4.E1)-(4.E78) ("book"), with the
changes that MFeval 4.3.1 (M. Furlan, ``+mfeval/Solver.m``) made to match the TNO
MF-Tyre 6.1.2.1 solver: equations (A48), (A54)-(A56), (A58), (A60) of Besselink,
Schmeitz & Pacejka, "An improved Magic Formula/Swift tyre model that can handle
inflation pressure changes", Vehicle System Dynamics 48 (2010) ("paper"); Mx and the
MF 5.2 terms from the TNO MF-Tyre equation manuals; the MF 6.2 loaded radius from
the MF-Tyre/MF-Swift 6.2 equation manual (rev. 20130706).

Turn slip (``turn_slip`` = phi_t [1/m]: ISO-W -psi_dot / V_c, psi_dot the yaw rate about
z up, MFeval's phit; SAE like alpha, phi_t,SAE = -phi_t,ISO; mirrored with alpha): book
sec. 4.3.3, the spin phi of eq. 4.76 from phi_t and the camber spin (epsilon_gamma,
4.90), the reductions zeta1 of Fx (4.105, 4.106), zeta2, zeta3 of Fy (4.77-4.79), the
lateral shift SHyp (4.80-4.89) with zeta0 = 0 and zeta4 (4.83, 4.84); sec. 4.3.4, zeta5
of the trail (4.91), zeta6 of the residual torque (4.102), the spin moment Drp from the
moment at vanishing speed Mzp_inf, the parking torque (4.94-4.99), and Cr = zeta7 from
Mzp90 (4.103); as MFeval 4.3.1 computes them: its "equation manual" forms of BDrp, Drp
(from phi_t) and zeta7, its K_zgr0 (QDZ8 QDZ9 dfz + QDZ10 + QDZ11 dfz |gamma|, not the
book's 4.99), phi_t scaled by cos(alpha), by |Vx| / VXLOW at low speed and turned round
in reverse (limits on), V_c' = VXLOW sign(Vx) below VXLOW in 4.76.  ``turn_slip`` None
or 0 is the model without turn slip (every zeta = 1), bit for bit; any other value
evaluates the turn-slip model, whose camber effect on Fy and Mz goes through the camber
spin instead (so phi_t -> 0 on a cambered wheel is not the model without turn slip:
MFeval's model).

MFeval behaviours followed (they are not in the book):

* limit checks (use mode 1xx): alpha, gamma, kappa, pressure saturated to the file's
  ranges, Fz to FZMAX; FZMIN is applied only to the aligning-moment and deflection
  load; the curvature factors Ex, Ey, Et, Exa, Eyk limited to <= 1;
* low speed (|Vx| <= VXLOW, limit checks on): kappa scaled by |Vx|/VXLOW, alpha by
  (|Vx| + |Vy|)/VXLOW when that is below 1, the shifts SHx, SVx, SHy, SVy, SVyk and
  t, Mzr scaled by the smooth factor 1 - 0.5 (1 + cos(pi Vx / VXLOW)); My reduced
  near kappa = -1 and zero at Vx = 0;
* reverse (Vx < 0): Fx0 and My change sign (and Fy0 with alpha*);
* effective rolling radius Re and wheel spin omega = (1 + kappa_iso) Vx / Re solved
  by MFeval's fixed-point iteration (|dRe| <= 1e-9 m) unless ``omega`` is given;
  the MF 5.2 / 6.1 loaded radius from the quadratic load-deflection law, the MF 6.2
  one by MFeval's secant method (tolerance FNOMIN 1e-6).

Deviations, all outside what MFeval can evaluate (it returns NaN, complex numbers or
loops for ever there): a numerical envelope |kappa| <= 1e6, |alpha|, |gamma| <=
pi/2, Fz <= 100 FNOMIN, |Vx| <= 1e4 m/s, 1e-3 <= p/NOMPRES <= 1e3, |omega| <= 1e9 rad/s,
road friction scale in [1e-6, 100], |phi_t| <= 1e3 1/m (``clamped`` is set when it
acts); the Re iteration is capped at 100 steps; no real MF 6.1 deflection -> 0; a zero secant
slope stops the MF 6.2 solver; the pressure factor 1 + PFZ1 dpi of the vertical
stiffness is held at >= 1e-3 and the exponent PKX3 dfz of K_xk (4.E15) at <= 100 (both
act only far outside a file's ranges, with its limits off: MFeval divides by zero or
overflows there).  Turn slip where MFeval divides by zero (a zero
shift DHyp, e.g. at Vx = 0; sin(pi/2 QDRP1) = 0; epsilon_gamma = 1; a spin moment Drp =
0, with K_zgr0 = 0) or takes acos of |Mzp90 / Drp| > 1 (it returns complex numbers):
SHyp = 0, Drp = 0, and Cr = zeta7 = 0 (the residual torque Dr, unreduced by slip
angle), where MFeval gives NaN, infinity or complex values.  Pressure ``None`` or <= 0
and ``omega`` ``None`` or 0 mean "not given", as in MFeval.

Numerical forms (equal to MFeval's mathematically, not always to the last bit):
cos(atan(x)) is evaluated as 1 / sqrt(1 + x^2) (4.E54, 4.E62, 4.E67), and the Re
iteration step R0 (Q_RE0 + Q_V1 (omega R0/V0)^2) - re_defl as A + B omega^2.
"""

from math import isfinite

from .coefficients import Coefficients
from .results import MagicFormulaForces
from .stages import combined, inputs, lateral, longitudinal, moments, radii
from .stages import turn_slip as turn_stage
from .stages.common import new

_NAN = float('nan')
_NAN_RESULT = MagicFormulaForces(*([_NAN] * (len(MagicFormulaForces._fields) - 2)),
                                 False, False)


def point(co: Coefficients, kappa: float, alpha: float, gamma: float, fz: float,
          road_friction_scale: float = 1.0, pressure: float = None,
          speed: float = None, temperature: float = None, *,
          omega: float = None, turn_slip: float = None) -> MagicFormulaForces:
    """
    Evaluate the steady-state Magic Formula for one wheel (SAE axes, SI units).

    * ``co``: the compiled coefficients (:func:`.coefficients.compile_coefficients`);
    * ``kappa``: longitudinal slip (u - R omega)/u, positive braking [-];
    * ``alpha``: slip angle atan(v/u), positive when the wheel moves to its right [rad];
    * ``gamma``: inclination, positive with the wheel top leaning right [rad];
    * ``fz``: normal load, positive pressing on the road [N];
    * ``road_friction_scale``: multiplies the friction scaling factors LMUX and LMUY (and
      with them everything the Magic Formula scales by them: the peak frictions, the
      SVx/SVy shifts, Bt, Br, Dr); 1 = the surface the file was measured on [-];
    * ``pressure``: inflation pressure [Pa]; None (or <= 0) = the file's INFLPRES;
    * ``speed``: forward speed Vx of the wheel centre, negative in reverse [m/s]; None =
      the file's LONGVL (the wheel-state path gives |Vx| and handles reverse itself);
    * ``temperature``: ignored (the Magic Formula has no thermal model);
    * ``omega``: wheel spin rate, positive rolling forward [rad/s]; None (or 0) =
      derived as (1 - kappa) Vx / Re by MFeval's Re iteration;
    * ``turn_slip``: phi_t = -r / V_c, r the yaw rate of the wheel about the SAE z axis
      (down), V_c the contact speed: positive turning left while rolling forward (ISO-W:
      phi_t = -psi_dot / V_c with psi_dot about z up, MFeval's phit, negated) [1/m];
      None or 0 = no turn slip.

    Returns :class:`.results.MagicFormulaForces` in SAE axes. Never raises: a non-finite
    or non-numeric input gives NaN in every float field; fz <= 0 gives zero forces and
    moments.
    """
    try:
        k_in = float(kappa)
        a_in = float(alpha)
        g_in = float(gamma)
        fz_in = float(fz)
        mu = float(road_friction_scale)
        vx = co.LONGVL if speed is None else float(speed)
        p = 0.0 if pressure is None else float(pressure)     # <= 0: INFLPRES
        om_in = 0.0 if omega is None else float(omega)
        ts_in = 0.0 if turn_slip is None else float(turn_slip)
    except (TypeError, ValueError, OverflowError):
        return _NAN_RESULT
    if not (isfinite(k_in) and isfinite(a_in) and isfinite(g_in) and isfinite(fz_in)
            and isfinite(mu) and isfinite(vx) and isfinite(p) and isfinite(om_in)
            and isfinite(ts_in)):
        return _NAN_RESULT
    try:
        x = inputs.operating_point(co, k_in, a_in, g_in, fz_in, mu, vx, p, om_in, ts_in)
        (kappa, alpha, gamma, tan_a, Fz, Fz_low, uFz, ukappa, vx, p, mu, om_in, phit, ts, red,
         clamped, above) = x
        b = inputs.basic(co, alpha, gamma, tan_a, Fz, vx, p, mu)
        (dpi, dfz, dpi2, dfz2, avx, _, cos_ap, LMUX_s, LMUY_s, sgn_vx, reverse, a_s, g_s,
         gamma2, g_s2) = b
        r = radii.rolling(co, om_in, ukappa, vx, uFz, dpi)
        _, cz, om, _, re = r
        spin = turn_stage.spin(co, x, b, om) if ts else None
        Fx0, mux, Kxk = longitudinal.fx0(co, kappa, Fz, red, dpi, dfz, dpi2, dfz2, LMUX_s,
                                         reverse, gamma2, spin)
        y = lateral.fy0(co, tan_a, Fz, red, dpi, dfz, dpi2, LMUY_s, sgn_vx, reverse, a_s,
                        g_s, g_s2, spin)
        Fy0, muy, Kya, SHy, SVy, By, Cy, zeta2, _, _, _, _, _, _, _, _, _ = y
        Fx = combined.fx(co, kappa, dfz, a_s, g_s2, Fx0)
        c = combined.fy(co, kappa, Fz, red, dfz, a_s, g_s, g_s2, Fy0, muy, zeta2,
                        spin is not None)
        Fy = c[0]
        Mx = moments.mx(co, gamma, Fz, dpi, Fy)
        My = moments.my(co, uFz, ukappa, vx, p, avx, gamma2, reverse, Fx)
        if g_s == 0.0 or co.mf52:       # MF 5.2's Mz does not use it; at gamma* = 0: Fy0
            Fy0_g0 = Fy0
        else:
            Fy0_g0 = lateral.fy0_g0(co, Fz, red, LMUY_s, reverse, a_s, g_s, y, spin)
        Mz, t, Mzr, Drp = moments.mz(co, kappa, gamma, Fz, Fz_low, phit, red, dpi, dfz,
                                     dfz2, cos_ap, LMUY_s, sgn_vx, a_s, g_s, gamma2, muy,
                                     Kya, SHy, SVy, By, Cy, zeta2, Kxk, Fx, c, Fy0_g0, spin)
        Rl, rho = radii.loaded(co, gamma, r, Fx, Fy, uFz, Fz, Fz_low)
        length, width = radii.contact_patch(co, cz, uFz)
    except (ArithmeticError, ValueError):     # pathological coefficient sets
        return _NAN_RESULT
    if muy < 0.0 and co.limits:
        muy = -muy
    # --- ISO-W -> SAE (the mirror image: Fy, Mx, Mz, alpha, gamma and their kin turned)
    if co.mirror:
        fy_out, mz_out, mx_out, fy0_out, mzr_out, spin_out = Fy, Mz, -Mx, Fy0, Mzr, Drp
        alpha_out, gamma_out = alpha, -gamma
    else:
        fy_out, mz_out, mx_out, fy0_out, mzr_out, spin_out = -Fy, -Mz, Mx, -Fy0, -Mzr, -Drp
        alpha_out, gamma_out = -alpha, gamma
    if uFz == 0.0:
        Fx = fy_out = mx_out = My = mz_out = Fx0 = fy0_out = spin_out = 0.0
    return new(MagicFormulaForces, (
        Fx, fy_out, uFz, mx_out, -My, mz_out, Fx0, fy0_out, -kappa, alpha_out, gamma_out,
        mux, muy, -Kya, Kxk, t, mzr_out, re, Rl, rho, length, width, om, spin_out,
        clamped, above))
