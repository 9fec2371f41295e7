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

from math import acos, atan, cbrt, cos, exp, pi, sin, sqrt, tan

from .coefficients import Coefficients, EPSILON
from .results import MagicFormulaForces

_NAN = float('nan')
_NEVER = None                     # see the local-slot note in point()
_new_result = tuple.__new__      # builds the named tuple without argument parsing
_NAN_RESULT = MagicFormulaForces(*([_NAN] * (len(MagicFormulaForces._fields) - 2)),
                                 False, False)
_MATLAB_EPS = 2.220446049250313e-16   # added to a given omega, as MFeval does
_HALF_PI = pi / 2
_TWO_OVER_PI = 2 / pi
_RE_TOL = 1e-9          # MFeval's Re convergence tolerance [m]
_RE_ITER = 100
_SECANT_ITER = 18       # MFeval's solve_secant: calls 3..20
_KAPPA_ENV = 1e6
_SPEED_ENV = 1e4
_OMEGA_ENV = 1e9
_LOAD_ENV = 100.0       # times FNOMIN
_PRES_ENV = 1e3         # times NOMPRES
_PRES_MIN_ENV = 1e-3    # times NOMPRES (a pressure > 0 but below: taken as this)
_MU_MIN = 1e-6
_PHIT_ENV = 1e3         # |turn slip| envelope [1/m] (a 1 mm path radius)
_PFZ_MIN = 1e-3         # least pressure factor 1 + PFZ1 dpi of the vertical stiffness
_EXP_LIMIT = 100.0      # largest exponent PKX3 dfz of K_xk (4.E15)
_MU_MAX = 100.0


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
    # Working variables are named first so that CPython gives them the low local
    # slots: the ~270 coefficient names unpacked below would otherwise push them
    # past slot 255, where every access needs an EXTENDED_ARG prefix (~15 % slower).
    # The branch is never taken.
    if _NEVER:
        (k_in, a_in, g_in, fz_in, mu, vx, p, om_in, R0, clamped, Fz, above, uFz, ukappa, low,
         red_smooth, Fz_low, avx, speed_sum, dpi, dfz, dpi2, dfz2, vcy, cos_ap, LMUX_s, LMUY_s,
         sgn_vx, a_s, g_s, gamma2, g_s2, Cx, mux, Dx, Kxk, Bx, SHx, SVx, kx, Ex, u, Fx0, Cy,
         pky_p, fz_n, pky2_p, Kya, pvy34, SVyg, Kya0, Kyg0, shy_0, SHy, svy_0, SVy, alphay,
         muy_p, muy, Dy, pey_0, Ey, By, Fy0, Fy0_g0, Kya_g0, SHy_g0, SVy_g0, alphay_g0, Dy_g0,
         Ey_g0, By_g0, Fz_m, SHt, Kya_p, alphar, alphat, Dt, Bt, Ct, Et, Dr, Br, Exa, Bxa, Gxa0,
         Gxa, Fx, DVyk, SVyk, SHyk, Eyk, Byk, Gyk0, Gyk, Fy, Fz_x, r, fy_n, fz_xn, q6, Mx, Fz_y,
         v_n, v_n2, My, fz_yn, hi, lo, kk, ta, alphar_eq, alphat_eq, s, Mzr, t, Mz, cz, fz_r,
         re_defl, c_w, om, w, romega, re, wv, A, B, re_old, n, speed_f, fx_f, p_f, cam, tan_g,
         den, x0, x1, y0, y1, rho, i, rl, q, sfyg, rho_fr, num, rho_g, rr, fy_f, y, x, rho1, Rl,
         v, ext, c, disc, ncz, fz_c, f, a_half, b_half, fy_out, mz_out, mx_out, fy0_out, mzr_out,
         alpha_out, gamma_out, p_fz, ts_in, phit, ts, eps_g, vc_p, phi, zeta1, zeta2, zeta3,
         Bxp, Byp, Kya0_t, Kyao_p, DHyp, BHyp, SHyp, zeta4, zeta5, zeta6, Mzp_inf, DDrp,
         Kzgr0, BDrp, Drp, Mzp90, ratio, zeta7, SVyk_mz, den_t, om_t, rphi,
         spin_out) = _NEVER
    (mf52, mf62, limits, alpha_star, mirror, LONGVL, VXLOW, UNLOADED_RADIUS, WIDTH,
     ASPECT_RATIO, RIM_RADIUS, INFLPRES, NOMPRES, FNOMIN, VERTICAL_STIFFNESS, BREFF, DREFF,
     FREFF, Q_RE0, Q_V1, Q_V2, Q_FZ2, Q_FCX, Q_FCY, PFZ1, BOTTOM_OFFST, Q_FCY2, Q_CAM1, Q_CAM2,
     Q_CAM3, Q_FYS1, Q_FYS2, Q_FYS3, Q_RA1, Q_RA2, Q_RB1, Q_RB2, PRESMIN, PRESMAX, FZMIN,
     FZMAX, KPUMIN, KPUMAX, ALPMIN, ALPMAX, CAMMIN, CAMMAX, LFZO, LCX, LMUX, LEX, LKX, LHX,
     LVX, LCY, LMUY, LEY, LKY, LHY, LVY, LTR, LRES, LXAL, LYKA, LVYKA, LS, LKYC, LKZC, LVMX,
     LMX, LMY, PCX1, PDX1, PDX2, PDX3, PEX1, PEX2, PEX3, PEX4, PKX1, PKX2, PKX3, PHX1, PHX2,
     PVX1, PVX2, PPX1, PPX2, PPX3, PPX4, RBX1, RBX2, RBX3, RCX1, REX1, REX2, RHX1, QSX1, QSX2,
     QSX3, QSX4, QSX5, QSX6, QSX7, QSX8, QSX9, QSX10, QSX11, QSX12, QSX13, QSX14, PPMX1, PCY1,
     PDY1, PDY2, PDY3, PEY1, PEY2, PEY3, PEY4, PEY5, PKY1, PKY2, PKY3, PKY4, PKY5, PKY6, PKY7,
     PHY1, PHY2, PHY3, PVY1, PVY2, PVY3, PVY4, PPY1, PPY2, PPY3, PPY4, PPY5, RBY1, RBY2, RBY3,
     RBY4, RCY1, REY1, REY2, RHY1, RHY2, RVY1, RVY2, RVY3, RVY4, RVY5, RVY6, QSY1, QSY2, QSY3,
     QSY4, QSY5, QSY6, QSY7, QSY8, QBZ1, QBZ2, QBZ3, QBZ4, QBZ5, QBZ9, QBZ10, QCZ1, QDZ1, QDZ2,
     QDZ3, QDZ4, QDZ6, QDZ7, QDZ8, QDZ9, QDZ10, QDZ11, QEZ1, QEZ2, QEZ3, QEZ4, QEZ5, QHZ1,
     QHZ2, QHZ3, QHZ4, PPZ1, PPZ2, SSZ1, SSZ2, SSZ3, SSZ4, fz0p, q_fz1, q_a1, q_a2, rtw,
     fz_tol, PDXP1, PDXP2, PDXP3, PKYP1, PDYP1, PDYP2, PDYP3, PDYP4, PHYP1, PHYP2, PHYP3,
     PHYP4, PECP1, PECP2, QDTP1, QCRP1, QCRP2, QBRP1, QDRP1, LMP) = co
    try:
        k_in = float(kappa)
        a_in = float(alpha)
        g_in = float(gamma)
        fz_in = float(fz)
        mu = float(road_friction_scale)
        vx = LONGVL if speed is None else float(speed)
        p = INFLPRES if pressure is None else float(pressure)
        om_in = 0.0 if omega is None else float(omega)
        ts_in = 0.0 if turn_slip is None else float(turn_slip)
    except (TypeError, ValueError, OverflowError):
        return _NAN_RESULT
    if (k_in * 0.0 + a_in * 0.0 + g_in * 0.0 + fz_in * 0.0 + mu * 0.0 + vx * 0.0
            + p * 0.0 + om_in * 0.0 + ts_in * 0.0) != 0.0:
        return _NAN_RESULT
    try:
        R0 = UNLOADED_RADIUS
        clamped = False

        # --- model boundary: SAE -> ISO-W, optional mirror image, numerical envelope
        kappa = -k_in
        alpha = -a_in
        gamma = g_in
        ts = ts_in != 0.0
        phit = -ts_in                                  # ISO-W, MFeval's phit
        if mirror:
            alpha = -alpha
            gamma = -gamma
            phit = -phit
        if phit > _PHIT_ENV or phit < -_PHIT_ENV:
            phit = _PHIT_ENV if phit > 0.0 else -_PHIT_ENV
            clamped = True
        if p <= 0.0:
            p = INFLPRES
        Fz = fz_in if fz_in > 0.0 else 0.0          # MFeval: Fz < 0 -> 0
        above = fz_in > FZMAX
        if Fz > _LOAD_ENV * FNOMIN:
            Fz = _LOAD_ENV * FNOMIN
            clamped = True
        if kappa > _KAPPA_ENV or kappa < -_KAPPA_ENV:
            kappa = _KAPPA_ENV if kappa > 0.0 else -_KAPPA_ENV
            clamped = True
        if alpha > _HALF_PI or alpha < -_HALF_PI:
            alpha = _HALF_PI if alpha > 0.0 else -_HALF_PI
            clamped = True
        if gamma > _HALF_PI or gamma < -_HALF_PI:
            gamma = _HALF_PI if gamma > 0.0 else -_HALF_PI
            clamped = True
        if vx > _SPEED_ENV or vx < -_SPEED_ENV:
            vx = _SPEED_ENV if vx > 0.0 else -_SPEED_ENV
            clamped = True
        if p > _PRES_ENV * NOMPRES:
            p = _PRES_ENV * NOMPRES
            clamped = True
        elif p < _PRES_MIN_ENV * NOMPRES:
            p = _PRES_MIN_ENV * NOMPRES
            clamped = True
        if om_in > _OMEGA_ENV or om_in < -_OMEGA_ENV:
            om_in = _OMEGA_ENV if om_in > 0.0 else -_OMEGA_ENV
            clamped = True
        if not _MU_MIN <= mu <= _MU_MAX:
            mu = _MU_MIN if mu < _MU_MIN else _MU_MAX
            clamped = True
        uFz = Fz
        ukappa = kappa

        # --- limits and low-speed model (MFeval Solver.parseInputs)
        low = False
        red_smooth = 1.0
        Fz_low = Fz
        if limits:
            if ts:                                  # MFeval's turn-slip modifications
                phit = phit * cos(alpha)
                if abs(vx) <= VXLOW:
                    phit = phit * abs(vx / VXLOW)
                if vx < 0.0:
                    phit = -phit
            avx = abs(vx)
            if avx <= VXLOW:
                low = True
                red_smooth = 1.0 - 0.5 * (1.0 + cos(pi * (vx / VXLOW)))
                kappa = kappa * abs(vx / VXLOW)
            speed_sum = avx + abs(tan(alpha) * vx)
            if speed_sum < VXLOW:
                alpha = alpha * (speed_sum / VXLOW)
            if alpha < ALPMIN:
                alpha = ALPMIN
                clamped = True
            elif alpha > ALPMAX:
                alpha = ALPMAX
                clamped = True
            if gamma < CAMMIN:
                gamma = CAMMIN
                clamped = True
            elif gamma > CAMMAX:
                gamma = CAMMAX
                clamped = True
            if Fz > FZMAX:
                Fz = FZMAX
                clamped = True
            Fz_low = Fz
            if Fz < FZMIN:
                Fz_low = FZMIN
                clamped = True
            if p < PRESMIN:
                p = PRESMIN
                clamped = True
            elif p > PRESMAX:
                p = PRESMAX
                clamped = True
            if kappa < KPUMIN:
                kappa = KPUMIN
                clamped = True
            elif kappa > KPUMAX:
                kappa = KPUMAX
                clamped = True

        # --- basic quantities (book 4.E1, 4.E2, 4.E3-4.E8; LMUV = 0, Amu = 1)
        dpi = (p - NOMPRES) / NOMPRES                                  # (4.E2b)
        dfz = (Fz - fz0p) / fz0p                                       # (4.E2a)
        dpi2 = dpi * dpi
        dfz2 = dfz * dfz
        avx = abs(vx)
        vcy = tan(alpha) * avx                                         # (2.12), (4.E3)
        cos_ap = vx / (sqrt(vx * vx + vcy * vcy) + EPSILON)            # cos(4.E6), (4.E6a)
        LMUX_s = LMUX * mu                                             # (4.E7), (4.E8)
        LMUY_s = LMUY * mu
        sgn_vx = 1.0 if vx > 0.0 else (-1.0 if vx < 0.0 else 0.0)
        if alpha_star:
            a_s = tan(alpha) * sgn_vx                                  # (4.E3)
            g_s = sin(gamma)                                           # (4.E4)
        else:
            a_s = alpha
            g_s = gamma
        gamma2 = gamma * gamma
        g_s2 = g_s * g_s

        # --- effective rolling radius and wheel spin (paper eqs. 1, 5, 7; book 2.5)
        p_fz = 1.0 + PFZ1 * dpi                                        # (paper 5)
        if p_fz < _PFZ_MIN:     # envelope: a stiffness that pressure would make <= 0
            p_fz = _PFZ_MIN
        cz = VERTICAL_STIFFNESS * p_fz
        fz_r = uFz / FNOMIN
        re_defl = (FNOMIN / cz) * (DREFF * atan(BREFF * fz_r) + FREFF * fz_r)
        c_w = R0 / LONGVL
        if om_in != 0.0:
            om = om_in + _MATLAB_EPS
            w = om * c_w
            romega = R0 * (Q_RE0 + Q_V1 * (w * w))
            re = romega - re_defl
        else:
            # (paper 1, 7): Re = R0 (Q_RE0 + Q_V1 (omega c_w)^2) - re_defl = A + B omega^2
            wv = ukappa * vx + vx                                      # (1 + kappa) Vx
            A = R0 * Q_RE0 - re_defl
            B = R0 * Q_V1 * c_w * c_w
            re = R0 * 0.965
            re_old = R0
            om = 0.0
            n = 0
            while abs(re_old - re) > _RE_TOL and n < _RE_ITER:
                re_old = re
                om = wv / re if re != 0.0 else 0.0
                if om > _OMEGA_ENV or om < -_OMEGA_ENV:
                    om = _OMEGA_ENV if om > 0.0 else -_OMEGA_ENV
                re = A + B * (om * om)
                n += 1
            w = om * c_w
            romega = R0 * (Q_RE0 + Q_V1 * (w * w))

        # --- turn slip: the spin phi (book 4.75, 4.76 as MFeval: V_c' = V_c, VXLOW sign(Vx)
        # below VXLOW; phi = -phit - (1 - epsilon_gamma) omega sin(gamma) / V_c')
        if ts:
            eps_g = PECP1 * (1.0 + PECP2 * dfz)                        # (4.90)
            vc_p = sqrt(vx * vx + vcy * vcy)
            if avx < VXLOW:
                vc_p = -VXLOW if vx < 0.0 else VXLOW
            om_t = om_in if om_in != 0.0 else om
            phi = -phit - ((1.0 - eps_g) * om_t * sin(gamma) / vc_p if vc_p != 0.0 else 0.0)
            zeta2 = 1.0
            zeta3 = 1.0

        # --- pure longitudinal slip (4.E9-4.E18)
        Cx = PCX1 * LCX                                                # (4.E11)
        mux = ((PDX1 + PDX2 * dfz) * (1.0 + PPX3 * dpi + PPX4 * dpi2)
               * (1.0 - PDX3 * gamma2) * LMUX_s)                       # (4.E13)
        if Fz == 0.0:
            mux = 0.0
        Dx = mux * Fz                                                  # (4.E12)
        if ts:
            Bxp = PDXP1 * (1.0 + PDXP2 * dfz) / sqrt(1.0 + (PDXP3 * kappa) ** 2)  # (4.106)
            zeta1 = 1.0 / sqrt(1.0 + (Bxp * R0 * phi) ** 2)            # (4.105), cos(atan)
            Dx = Dx * zeta1
        Kxk = (Fz * (PKX1 + PKX2 * dfz)                                # (4.E15), envelope:
               * exp(PKX3 * dfz if PKX3 * dfz < _EXP_LIMIT else _EXP_LIMIT)  # e^100 at most
               * (1.0 + PPX1 * dpi + PPX2 * dpi2) * LKX)
        Bx = Kxk / (Cx * Dx + (EPSILON if Dx >= 0.0 else -EPSILON))    # (4.E16)
        SHx = (PHX1 + PHX2 * dfz) * LHX                                # (4.E17)
        SVx = Fz * (PVX1 + PVX2 * dfz) * LVX * LMUX_s                  # (4.E18)
        if ts:
            SVx = SVx * zeta1
        if low:
            SVx = SVx * red_smooth
            SHx = SHx * red_smooth
        kx = kappa + SHx                                               # (4.E10)
        Ex = ((PEX1 + PEX2 * dfz + PEX3 * dfz2)
              * (1.0 - PEX4 * (1.0 if kx > 0.0 else (-1.0 if kx < 0.0 else 0.0))) * LEX)
        if limits and Ex > 1.0:                                        # (4.E14)
            Ex = 1.0
        u = Bx * kx
        Fx0 = Dx * sin(Cx * atan(u - Ex * (u - atan(u)))) + SVx        # (4.E9)
        if vx < 0.0:
            Fx0 = -Fx0

        # --- pure lateral slip (4.E19-4.E30; MF 5.2 terms from the MF-Tyre manual)
        Cy = PCY1 * LCY                                                # (4.E21)
        pky_p = 1.0 + PPY1 * dpi
        fz_n = Fz / fz0p
        pky2_p = 1.0 + PPY2 * dpi
        Kya = (PKY1 * fz0p * pky_p * (1.0 - PKY3 * abs(g_s))
               * sin(PKY4 * atan(fz_n / ((PKY2 + PKY5 * g_s2) * pky2_p))) * LKY)   # (4.E25)
        pvy34 = Fz * (PVY3 + PVY4 * dfz)
        SVyg = pvy34 * g_s * LKYC * LMUY_s                             # (4.E28)
        if ts:
            zeta3 = 1.0 / sqrt(1.0 + (PKYP1 * R0 * R0 * phi * phi) ** 2)   # (4.79), cos(atan)
            Byp = PDYP1 * (1.0 + PDYP2 * dfz) / sqrt(1.0 + (PDYP3 * tan(alpha)) ** 2)  # (4.78)
            rphi = R0 * abs(phi)
            zeta2 = 1.0 / sqrt(1.0 + (Byp * (rphi + PDYP4 * sqrt(rphi))) ** 2)  # (4.77)
            Kya = Kya * zeta3
            SVyg = SVyg * zeta2
        if mf52:
            Kya0 = PKY1 * fz0p * sin(PKY4 * atan(Fz / (PKY2 * fz0p))) * LKYC
            Kyg0 = (PHY3 * Kya0 + pvy34) * LKYC
        else:
            Kyg0 = Fz * (PKY6 + PKY7 * dfz) * (1.0 + PPY5 * dpi) * LKYC  # (4.E30)
        shy_0 = (PHY1 + PHY2 * dfz) * LHY
        if ts:
            # lateral shift of the spin (4.80-4.89): Kya0 at gamma = 0, K_yRp0 = Kyg0 /
            # (1 - epsilon_gamma); zeta0 = 0 and zeta4 = 1 + SHyp - SVyg / Kya' (4.83, 4.84)
            Kya0_t = (PKY1 * fz0p * pky_p * sin(PKY4 * atan(fz_n / (PKY2 * pky2_p)))
                      * zeta3 * LKY)
            Kyao_p = Kya0_t + (EPSILON if Kya0_t >= 0.0 else -EPSILON)
            DHyp = (PHYP2 + PHYP3 * dfz) * sgn_vx                      # (4.86)
            den_t = PHYP1 * DHyp * Kyao_p * (1.0 - eps_g)
            if den_t != 0.0:
                BHyp = Kyg0 / den_t                                    # (4.88), (4.89)
                u = BHyp * R0 * phi
                SHyp = DHyp * sin(PHYP1 * atan(u - (PHYP4 if not (limits and PHYP4 > 1.0)
                                                    else 1.0) * (u - atan(u)))) * sgn_vx
            else:
                SHyp = 0.0                                             # MFeval: NaN
            zeta4 = 1.0 + SHyp - SVyg / (Kya + (EPSILON if Kya >= 0.0 else -EPSILON))
        if mf52:
            SHy = shy_0 + PHY3 * g_s * LKYC
        elif ts:
            SHy = shy_0 + zeta4 - 1.0                                  # (4.E27), zeta0 = 0
        else:                                                          # (4.E27), zeta = 1
            SHy = (shy_0 + (Kyg0 * g_s - SVyg) / (Kya + (EPSILON if Kya >= 0.0 else -EPSILON))
                   + 1.0) - 1.0
        svy_0 = Fz * (PVY1 + PVY2 * dfz) * LVY * LMUY_s
        if ts:
            svy_0 = svy_0 * zeta2
        SVy = svy_0 + SVyg                                             # (4.E29)
        if low:
            SVy = SVy * red_smooth
            SHy = SHy * red_smooth
        alphay = a_s + SHy                                             # (4.E20)
        muy_p = (PDY1 + PDY2 * dfz) * (1.0 + PPY3 * dpi + PPY4 * dpi2)
        muy = muy_p * (1.0 - PDY3 * g_s2) * LMUY_s                     # (4.E23)
        Dy = muy * Fz                                                  # (4.E22)
        if ts:
            Dy = Dy * zeta2
        pey_0 = PEY1 + PEY2 * dfz
        Ey = (pey_0 * (1.0 + PEY5 * g_s2 - (PEY3 + PEY4 * g_s) * (1.0 if alphay >= 0.0 else -1.0))
              * LEY)                                                   # (4.E24)
        if limits and Ey > 1.0:
            Ey = 1.0
        By = Kya / (Cy * Dy + (EPSILON if Dy >= 0.0 else -EPSILON))    # (4.E26)
        u = By * alphay
        Fy0 = Dy * sin(Cy * atan(u - Ey * (u - atan(u)))) + SVy        # (4.E19)
        if alpha_star and vx < 0.0:
            Fy0 = -Fy0
        if Fz == 0.0:
            muy = 0.0

        # Fy0 at gamma = 0 for the aligning moment (4.E32, 4.E74; MFeval sub0 call)
        if g_s == 0.0:
            Fy0_g0 = Fy0
        else:
            Kya_g0 = (PKY1 * fz0p * pky_p * sin(PKY4 * atan(fz_n / (PKY2 * pky2_p))) * LKY)
            if ts:
                Kya_g0 = Kya_g0 * zeta3
            if mf52:
                SHy_g0 = shy_0
            elif ts:
                SHy_g0 = shy_0 + (1.0 + SHyp) - 1.0                    # zeta4 at gamma = 0
            else:
                SHy_g0 = (shy_0 + 1.0) - 1.0                       # (4.E27) at gamma* = 0
            SVy_g0 = svy_0
            if low:
                SVy_g0 = SVy_g0 * red_smooth
                SHy_g0 = SHy_g0 * red_smooth
            alphay_g0 = a_s + SHy_g0
            Dy_g0 = muy_p * LMUY_s * Fz
            if ts:
                Dy_g0 = Dy_g0 * zeta2
            Ey_g0 = pey_0 * (1.0 - PEY3 * (1.0 if alphay_g0 >= 0.0 else -1.0)) * LEY
            if limits and Ey_g0 > 1.0:
                Ey_g0 = 1.0
            By_g0 = Kya_g0 / (Cy * Dy_g0 + (EPSILON if Dy_g0 >= 0.0 else -EPSILON))
            u = By_g0 * alphay_g0
            Fy0_g0 = Dy_g0 * sin(Cy * atan(u - Ey_g0 * (u - atan(u)))) + SVy_g0
            if alpha_star and vx < 0.0:
                Fy0_g0 = -Fy0_g0

        # --- aligning moment coefficients (4.E31-4.E47; Dt paper A60, Bt paper A58)
        if limits:
            Fz_m = Fz_low if Fz > 0.0 else 0.0
        else:
            Fz_m = Fz
        SHt = QHZ1 + QHZ2 * dfz + (QHZ3 + QHZ4 * dfz) * g_s            # (4.E35)
        Kya_p = Kya + (EPSILON if Kya >= 0.0 else -EPSILON)            # (4.E39)
        alphar = a_s + (SHy + SVy / Kya_p)                             # (4.E37), (4.E38)
        alphat = a_s + SHt                                             # (4.E34)
        Dt = ((QDZ1 + QDZ2 * dfz) * (1.0 - PPZ1 * dpi) * (1.0 + QDZ3 * gamma + QDZ4 * gamma2)
              * Fz_m * (R0 / fz0p) * LTR)                              # (A60)
        if ts:
            zeta5 = 1.0 / sqrt(1.0 + (QDTP1 * R0 * phi) ** 2)          # (4.91), cos(atan)
            Dt = Dt * zeta5
        Bt = ((QBZ1 + QBZ2 * dfz + QBZ3 * dfz2) * (1.0 + QBZ4 * gamma + QBZ5 * abs(gamma))
              * LKY / LMUY_s)                                          # (A58)
        Ct = QCZ1                                                      # (4.E41)
        Et = (QEZ1 + QEZ2 * dfz + QEZ3 * dfz2) * (
            1.0 + (QEZ4 + QEZ5 * g_s) * _TWO_OVER_PI * atan(Bt * Ct * alphat))  # (4.E44)
        if limits and Et > 1.0:
            Et = 1.0
        if ts:   # (4.E47) with zeta0 = 0 and zeta2; zeta8 - 1 = Drp is added below
            Dr = (Fz_m * R0 * (QDZ6 + QDZ7 * dfz) * LRES * zeta2 * LMUY_s * sgn_vx
                  * cos(a_s))
        else:
            Dr = ((Fz_m * R0 * ((QDZ6 + QDZ7 * dfz) * LRES
                                + ((QDZ8 + QDZ9 * dfz) * (1.0 + PPZ2 * dpi)
                                   + (QDZ10 + QDZ11 * dfz) * abs(g_s)) * g_s * LKZC)
                   * LMUY_s * sgn_vx * cos(a_s) + 1.0) - 1.0)          # (4.E47), zeta8 = 1
        Br = QBZ9 * LKY / LMUY_s + QBZ10 * By * Cy                     # (4.E45)
        if ts:
            zeta6 = 1.0 / sqrt(1.0 + (QBRP1 * R0 * phi) ** 2)          # (4.102), cos(atan)
            Br = Br * zeta6

        # --- combined slip (4.E50-4.E67)
        Exa = REX1 + REX2 * dfz                                        # (4.E56)
        if limits and Exa > 1.0:
            Exa = 1.0
        u = RBX2 * kappa
        Bxa = (RBX1 + RBX3 * g_s2) * (1.0 / sqrt(1.0 + u * u)) * LXAL   # (4.E54), cos(atan)
        u = Bxa * RHX1
        Gxa0 = cos(RCX1 * atan(u - Exa * (u - atan(u))))               # (4.E52)
        u = Bxa * (a_s + RHX1)                                         # (4.E53)
        Gxa = cos(RCX1 * atan(u - Exa * (u - atan(u)))) / Gxa0         # (4.E51)
        Fx = Gxa * Fx0                                                 # (4.E50)

        u = RVY4 * a_s
        DVyk = muy * Fz * (RVY1 + RVY2 * dfz + RVY3 * g_s) * (1.0 / sqrt(1.0 + u * u))  # (4.E67)
        SVyk = DVyk * sin(RVY5 * atan(RVY6 * kappa)) * LVYKA           # (4.E66)
        SHyk = RHY1 + RHY2 * dfz                                       # (4.E65)
        Eyk = REY1 + REY2 * dfz                                        # (4.E64)
        if limits and Eyk > 1.0:
            Eyk = 1.0
        u = RBY2 * (a_s - RBY3)
        Byk = (RBY1 + RBY4 * g_s2) * (1.0 / sqrt(1.0 + u * u)) * LYKA   # (4.E62)
        u = Byk * SHyk
        Gyk0 = cos(RCY1 * atan(u - Eyk * (u - atan(u))))               # (4.E60)
        u = Byk * (kappa + SHyk)                                       # (4.E61)
        Gyk = cos(RCY1 * atan(u - Eyk * (u - atan(u)))) / Gyk0         # (4.E59)
        if low:
            SVyk = SVyk * red_smooth
        if ts:
            SVyk_mz = SVyk                  # MFeval's Mz (MF 5.2) takes it without zeta2
            SVyk = SVyk * zeta2                                        # (4.E67) zeta2
        Fy = Gyk * Fy0 + SVyk                                          # (4.E58)

        # --- overturning moment (MF-Tyre 6.1 equation manual; = draft paper eq. 49)
        Fz_x = Fz
        if Fz_x < FZMIN:                                               # MFeval low-load rule
            r = Fz_x / FZMIN
            Fz_x = Fz_x * (r * r)
        fy_n = Fy / FNOMIN
        fz_xn = Fz_x / FNOMIN
        q6 = QSX6 * fz_xn
        Mx = (R0 * Fz_x * LMX * (
            QSX1 * LVMX - QSX2 * gamma * (1.0 + PPMX1 * dpi) + QSX3 * fy_n
            + QSX4 * cos(QSX5 * atan(q6 * q6)) * sin(QSX7 * gamma + QSX8 * atan(QSX9 * fy_n))
            + QSX10 * atan(QSX11 * fz_xn) * gamma)
            + R0 * LMX * (Fy * (QSX13 + QSX14 * abs(gamma)) - Fz_x * QSX12 * gamma * abs(gamma)))

        # --- rolling resistance moment (paper A48; MF 5.2: MF-Tyre manual)
        Fz_y = uFz
        if Fz_y < FZMIN:                                               # MFeval low-load rule
            Fz_y = Fz_y * (Fz_y / FZMIN)
        v_n = vx / LONGVL
        v_n2 = v_n * v_n
        if mf52:
            My = -R0 * Fz_y * LMY * (QSY1 + QSY2 * (Fx / FNOMIN) + QSY3 * abs(v_n)
                                     + QSY4 * (v_n2 * v_n2))
        else:
            fz_yn = Fz_y / FNOMIN
            My = (-R0 * FNOMIN * LMY * (QSY1 + QSY2 * (Fx / FNOMIN) + QSY3 * abs(v_n)
                                        + QSY4 * (v_n2 * v_n2) + (QSY5 + QSY6 * fz_yn) * gamma2)
                  * ((fz_yn ** QSY7 if fz_yn > 0.0 else 0.0) * (p / NOMPRES) ** QSY8))
        if vx < 0.0:
            My = -My
        if vx == 0.0:
            My = 0.0
        else:                                                          # MFeval low-speed My
            hi = VXLOW / avx - 1.0
            lo = -1.0 - VXLOW - hi
            if lo <= ukappa <= hi:
                My = My * sin((_HALF_PI * (ukappa + 1.0)) / (hi + 1.0))
            if ukappa < lo:
                My = -My

        # --- aligning moment, combined slip (4.E71-4.E78; paper A54-A56)
        kk = (Kxk / Kya_p) * (Kxk / Kya_p) * (kappa * kappa)
        ta = tan(alphar)
        alphar_eq = atan(sqrt(ta * ta + kk))                       # (A54)
        if alphar <= 0.0:
            alphar_eq = -alphar_eq if alphar < 0.0 else 0.0 * alphar_eq
        ta = tan(alphat)
        alphat_eq = atan(sqrt(ta * ta + kk))                       # (A55)
        if alphat <= 0.0:
            alphat_eq = -alphat_eq if alphat < 0.0 else 0.0 * alphat_eq
        s = R0 * (SSZ1 + SSZ2 * fy_n + (SSZ3 + SSZ4 * dfz) * gamma) * LS   # (A56)
        u = Br * alphar_eq
        if ts:
            # spin moment (4.94-4.99, 4.103; BDrp, Drp and zeta7 as MFeval's manual forms)
            Mzp_inf = QCRP1 * abs(muy) * R0 * Fz_m * sqrt(Fz_m / fz0p) * LMP   # (4.95)
            if Mzp_inf < 0.0:
                Mzp_inf = 1e-6
            DDrp = sin(_HALF_PI * QDRP1)                               # (4.94), CDrp = QDRP1
            Kzgr0 = Fz_m * R0 * (QDZ8 * QDZ9 * dfz + (QDZ10 + QDZ11 * dfz * abs(gamma))) * LKZC
            Drp = 0.0
            if DDrp != 0.0 and eps_g != 1.0 and Mzp_inf != 0.0:
                DDrp = Mzp_inf / DDrp
                BDrp = Kzgr0 / (QDRP1 * DDrp * (1.0 - eps_g))
                Drp = DDrp * sin(QDRP1 * atan(BDrp * R0 * phit))
            Mzp90 = Mzp_inf * _TWO_OVER_PI * atan(QCRP2 * R0 * abs(phit)) * Gyk   # (4.103)
            ratio = Mzp90 / abs(Drp) if Drp != 0.0 else 2.0
            zeta7 = _TWO_OVER_PI * acos(ratio) if -1.0 <= ratio <= 1.0 else 0.0
            Dr = (Dr + (1.0 + Drp)) - 1.0                              # (4.E47), zeta8
            zeta7 = cos(zeta7 * atan(u))
            Mzr = Dr * zeta7                                           # (4.E75), Cr = zeta7
            Drp = Drp * zeta7                                          # its spin moment
        else:
            Mzr = Dr / sqrt(1.0 + u * u)                               # (4.E75), Cr = 1
            Drp = 0.0
        u = Bt * alphat_eq
        t = Dt * cos(Ct * atan(u - Et * (u - atan(u)))) * cos_ap       # (4.E73)
        t = t * LFZO                                                   # MFeval (TNO dteval)
        if low:
            t = t * red_smooth
            Mzr = Mzr * red_smooth
            Drp = Drp * red_smooth
        if mf52:
            Mz = -t * (Fy - (SVyk_mz if ts else SVyk)) + Mzr + s * Fx  # MF-Tyre 5.2 manual
        else:
            Mz = -t * (Gyk * Fy0_g0) + Mzr + s * Fx                    # (4.E71), (4.E72), (4.E74)
        if limits and muy < 0.0:
            muy = -muy

        # --- loaded radius and deflection
        if mf62:
            # MF 6.2 vertical force law, solved for Rl by MFeval's secant method
            # (start 0.95 R0 and R0, stop at |residual| <= 1e-6 FNOMIN)
            speed_f = Q_V2 * (R0 / LONGVL) * abs(om)
            fx_f = (Q_FCX * Fx) / FNOMIN
            fx_f = fx_f * fx_f
            p_f = p_fz
            cam = abs(gamma)
            tan_g = abs(tan(gamma))
            den = (Q_CAM1 * romega + Q_CAM2 * (romega * romega)) * gamma
            den = den * den
            x0 = R0 * 0.95
            x1 = R0
            y0 = y1 = 0.0
            rho = 0.0
            for i in range(_SECANT_ITER + 2):
                rl = x0 if i == 0 else (x1 if i == 1 else x1 - (x1 - x0) / (y1 - y0) * y1)
                q = rl / romega
                sfyg = (Q_FYS1 + Q_FYS2 * q + Q_FYS3 * (q * q)) * gamma
                rho_fr = romega - rl
                if rho_fr < 0.0:
                    rho_fr = 0.0
                if den != 0.0:
                    num = (Q_CAM1 * rl + Q_CAM2 * (rl * rl)) * gamma
                    rho_g = num * num * (rtw / 8.0) * tan_g / den - Q_CAM3 * rho_fr * cam
                else:
                    rho_g = 0.0
                rho = rho_fr + rho_g
                if not rho >= 1e-12:
                    rho = 1e-12
                rr = rho / R0
                fy_f = rr ** Q_FCY2 * ((Q_FCY * (Fy - sfyg)) / FNOMIN)
                y = ((1.0 + speed_f - fx_f - fy_f * fy_f) * p_f
                     * (q_fz1 * rr + Q_FZ2 * (rr * rr)) * FNOMIN - uFz)
                if i == 0:
                    y0 = y
                    continue
                if i == 1:
                    y1 = y
                    x = x1
                    rho1 = rho
                    if y1 == y0:
                        break
                    continue
                x = rl
                rho1 = rho
                if not abs(y) > fz_tol:
                    break
                if abs(y1) < abs(y0):
                    x0 = x1
                    y0 = y1
                x1 = x
                y1 = y
                if y1 == y0:
                    break
            Rl = x
            rho = rho1
            if Fz == 0.0:
                rho = 1e-6
        else:
            # MF 5.2 / 6.1: Fz = (Q_FZ2 (rho/R0)^2 + Q_FZ1 rho/R0) * corrections (book A3.3)
            w = (Q_FCX * Fx) / FNOMIN
            v = (Q_FCY * Fy) / FNOMIN
            ext = (1.0 + Q_V2 * (R0 / LONGVL) * abs(om) - w * w - v * v) * (
                p_fz) * FNOMIN
            c = -(Fz_low / ext) if ext != 0.0 else 0.0
            disc = q_fz1 * q_fz1 - 4.0 * Q_FZ2 * c
            x = (-q_fz1 + sqrt(disc)) / (2.0 * Q_FZ2) if disc >= 0.0 and Q_FZ2 != 0.0 else 0.0
            rho = x * R0 if x * R0 > 0.0 else 0.0
            Rl = romega - rho if romega - rho > 0.0 else 0.0
            if Fz_low == 0.0:
                rho = 1e-6

        # --- contact patch (paper eqs. 9, 10; MF 5.2: MF-Tyre manual)
        ncz = cz
        fz_c = uFz
        if R0 - fz_c / ncz - (RIM_RADIUS + BOTTOM_OFFST) < 0.0:       # MFeval bottoming
            fz_c = (R0 - RIM_RADIUS - BOTTOM_OFFST) * ncz
            if fz_c < 0.0:
                fz_c = 0.0
        if mf52:
            f = fz_c / FNOMIN
            a_half = R0 * (q_a2 * f + q_a1 * sqrt(f))
            b_half = WIDTH / 2.0
        else:
            f = fz_c / (ncz * R0)
            a_half = R0 * (Q_RA2 * f + Q_RA1 * sqrt(f))
            b_half = WIDTH * (Q_RB2 * f + Q_RB1 * cbrt(f))

        # --- ISO-W -> SAE
        fy_out = -Fy
        mz_out = -Mz
        mx_out = Mx
        fy0_out = -Fy0
        mzr_out = -Mzr
        spin_out = -Drp
        alpha_out = -alpha
        gamma_out = gamma
        if mirror:
            fy_out = -fy_out
            mz_out = -mz_out
            mx_out = -mx_out
            fy0_out = -fy0_out
            mzr_out = -mzr_out
            spin_out = -spin_out
            alpha_out = -alpha_out
            gamma_out = -gamma_out
        if uFz == 0.0:
            Fx = fy_out = mx_out = My = mz_out = Fx0 = fy0_out = spin_out = 0.0
        return _new_result(MagicFormulaForces, (
            Fx, fy_out, uFz, mx_out, -My, mz_out, Fx0, fy0_out, -kappa, alpha_out, gamma_out,
            mux, muy, -Kya, Kxk, t, mzr_out, re, Rl, rho, 2.0 * a_half, 2.0 * b_half, om,
            spin_out, clamped, above))
    except (ArithmeticError, ValueError):     # pathological coefficient sets
        return _NAN_RESULT
