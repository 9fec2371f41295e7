"""
Turn slip of a wheel from its rigid-body state: what the wheel-state path gives a model.

Pacejka, *Tire and Vehicle Dynamics*, 3rd ed., sec. 4.3.3: the turn slip is the path
curvature of the wheel, phi_t = -psi_dot / V_c (eq. 4.75, ISO-W), with psi_dot the yaw
rate of the wheel plane about the road normal and V_c the speed of the contact centre;
the model adds the camber part of the spin, -(1 - epsilon_gamma) Omega sin(gamma) / V_c
(eq. 4.76), itself (its epsilon_gamma is a tyre parameter), from the inclination and
speed it is given. This module gives phi_t in the package's SAE axes, like alpha:
``phi = psi_dot / D`` with psi_dot about z up (ISO), positive turning left.

The wheel link's angular velocity omega_w is the yaw of the wheel plane, its camber
rate and its spin: omega_w = psi_dot n + gamma_dot x_c + Omega a, with n the road normal,
a the spin axis and x_c the contact x axis (normal to both). With c = a.n (sin of the
inclination): ``psi_dot = (omega_w.n - c Omega) / (1 - c^2)``, Omega = omega_w.a.

Low speed: ``D`` is V_c = hypot(Vx, Vy) above the slip-speed floor v_low and
``(V_c^2 + v_low^2) / (2 v_low)`` below it (the kinematics' slip-denominator rule, in
the contact speed), so phi stays bounded as V_c -> 0: a wheel steered at standstill has
phi = 2 psi_dot / v_low, and the model's spin moment (the parking torque, bounded by its
value at vanishing speed) acts; nothing divides by zero.

Reverse: the model is evaluated at the forward speed |Vx| (:mod:`.wheel_state`), so it is
given the curvature of the path along the travel, ``phi sign(Vx)``
(:func:`model_turn_slip`), and the wheel-state wrench turns the spin moment back
(:meth:`.wheel_state.WheelStateAdapter.wrench`): the spin moment opposes the yaw rate in
either direction, continuously through standstill. An extension of Salaani's paper,
which has no turn slip.
"""

from __future__ import annotations

from collections.abc import Sequence


def yaw_rate(rotation: Sequence[float], angular_velocity: Sequence[float],
             axis: Sequence[float], spin: float) -> float:
    """
    Return psi_dot [rad/s], the yaw rate of the wheel plane about the road normal (z up).

    ``rotation``: world <- link, 9 numbers row by row; ``angular_velocity``: the link's,
    in link axes [rad/s]; ``axis``: the spin axis in link axes (unit); ``spin``: Omega,
    the angular velocity about it [rad/s]. The road is the world's horizontal plane.
    """
    _, _, _, _, _, _, r20, r21, r22 = rotation
    wx, wy, wz = angular_velocity
    bx, by, bz = axis
    w_n = r20 * wx + r21 * wy + r22 * wz          # omega_w . n, n = world z
    c = r20 * bx + r21 * by + r22 * bz            # a . n
    return (w_n - c * spin) / (1.0 - c * c)       # |c| < 1: a flat wheel is refused


def turn_slip(yaw: float, vx: float, vy: float, slip_speed_floor: float) -> float:
    """
    Return the turn slip phi [1/m], SAE like alpha: ``yaw / D`` (module docstring).

    ``yaw``: psi_dot about z up [rad/s]; ``vx``, ``vy``: the contact centre's velocity in
    the contact axes [m/s]; ``slip_speed_floor``: v_low [m/s], > 0.
    """
    speed = (vx * vx + vy * vy) ** 0.5
    floor = slip_speed_floor
    den = speed if speed >= floor else 0.5 * (speed * speed + floor * floor) / floor
    return yaw / den


def model_turn_slip(phi: float, vx: float) -> float:
    """Return the turn slip a model evaluated at the forward speed |Vx| is given."""
    return phi if vx >= 0.0 else -phi


__all__ = ['model_turn_slip', 'turn_slip', 'yaw_rate']
