"""Result type of a Magic Formula evaluation."""

from typing import NamedTuple


class MagicFormulaForces(NamedTuple):
    """
    Forces, moments and model extras of one evaluation (SAE J670 tyre axes).

    Axes: x forward, y to the right, z down; forces and moments are those of the road
    on the tyre, about the contact centre.  ``fz`` echoes the normal load (> 0).

    Fields (units):
        fx, fy: longitudinal and lateral force [N].
        fz: normal load used, echoed (0 when the input was <= 0) [N].
        mx: overturning moment [N m].
        my: rolling resistance moment [N m].
        mz: aligning moment [N m].
        fx0, fy0: pure-slip longitudinal and lateral forces (before the combined-slip
            weighting functions Gxa, Gyk) [N].
        kappa_used, alpha_used, gamma_used: slip ratio (positive braking), slip angle
            and inclination actually evaluated, after the low-speed reduction and the
            file's limits (SAE signs) [-, rad, rad].
        mu_x, mu_y: peak friction coefficients (Pacejka 2012 eqs. 4.E13, 4.E23) [-].
        cornering_stiffness: C_alpha = -dFy/dalpha at zero slip (the MF K_ya),
            positive for a normal tyre [N/rad].
        longitudinal_stiffness: C_kappa = -dFx/dkappa at zero slip (the MF K_xk),
            positive for a normal tyre [N].
        pneumatic_trail: trail t of the aligning moment (4.E73), positive behind
            the contact centre [m].
        residual_torque: residual aligning moment Mzr (4.E75), SAE sign [N m].
        effective_rolling_radius: Re [m].
        loaded_radius: Rl, wheel centre to road [m].
        deflection: vertical tyre deflection rho [m] (MFeval reports 1e-6 m at zero
            load).
        contact_length: 2a [m].
        contact_width: 2b [m].
        omega: wheel spin rate used, positive when rolling forward [rad/s].
        spin_moment: the part of ``mz`` that is the turn-slip spin moment (Drp of
            Pacejka 2012 sec. 4.3.4 through the residual torque, the parking torque at
            standstill), SAE sign; 0 without turn slip [N m].
        clamped: an input was outside the file's limits (or the numerical envelope)
            and was clipped.
        above_load_range: the normal load exceeds FZMAX.

    """

    fx: float
    fy: float
    fz: float
    mx: float
    my: float
    mz: float
    fx0: float
    fy0: float
    kappa_used: float
    alpha_used: float
    gamma_used: float
    mu_x: float
    mu_y: float
    cornering_stiffness: float
    longitudinal_stiffness: float
    pneumatic_trail: float
    residual_torque: float
    effective_rolling_radius: float
    loaded_radius: float
    deflection: float
    contact_length: float
    contact_width: float
    omega: float
    spin_moment: float
    clamped: bool
    above_load_range: bool


#: Names of the float fields (all but the two flags).
FLOAT_FIELDS = MagicFormulaForces._fields[:-2]
