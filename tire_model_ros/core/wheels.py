"""
Wheels as users name them: the usual four, and the side each one is on.

The side matters only where a modelled effect mirrors between left and right tires: the
conicity (:func:`model_inclination`). A wheel whose name tells no side (a single-track
model's ``front``, a centre wheel) is on the ``center``, where nothing mirrors.
"""

from __future__ import annotations

from collections.abc import Sequence
import re

from ..core.conventions import side_sign

#: The wheels of a car, in the order every four-wheel array of the package uses.
FOUR_WHEELS = ('front_left', 'front_right', 'rear_left', 'rear_right')
#: Letters that name a position along the car in short wheel names (fl, rr, lf, ml, ...):
#: front, rear, middle, back, hind.
_POSITIONS = set('frmbh')


def side_of(name: str) -> str:
    """
    Return the side a wheel name tells: ``left``, ``right`` or ``center``.

    ``left``/``right`` anywhere in the name (any case: ``front_left``, ``LeftRear``), or a
    short token: ``l``/``r`` alone (``rear_l``) or with a position letter (``fl``, ``FR``,
    ``lf``, ``rl`` = rear left, ``rr`` = rear right). Anything else is ``center``.
    """
    low = name.lower()
    is_left, is_right = 'left' in low, 'right' in low
    if is_left != is_right:
        return 'left' if is_left else 'right'
    if is_left:
        return 'center'
    for token in re.split(r'[^a-z0-9]+', low):
        if token == 'l' or (len(token) == 2 and 'l' in token
                            and set(token) - {'l'} <= _POSITIONS):
            return 'left'
        if token == 'r' or (len(token) == 2 and 'r' in token and set(token) <= _POSITIONS):
            return 'right'
    return 'center'


def default_sides(wheels: Sequence[str]) -> list[str]:
    """Return the sides the wheel names tell (:func:`side_of`)."""
    return [side_of(w) for w in wheels]


def model_inclination(gamma: float, conicity: float, side: str) -> float:
    """
    Return the inclination the tire model sees: ``gamma + (+1 left, -1 right) conicity``.

    ``gamma`` [rad] is the wheel's inclination (SAE = ISO, top leaning right positive) and
    ``conicity`` [rad] the tire's ``conicity`` parameter: the equivalent inclination of a
    conical tire mounted on the LEFT of the vehicle (a center wheel sees none). A conical
    tire pushes toward its cone's apex whichever way it rolls; mounted on the right it is
    turned about the vertical, so its apex points the other way and the equivalent
    inclination changes sign. Identical left and right tires therefore push in opposite
    directions and cancel on the vehicle, while ply steer (a slip-angle offset inside the
    model, which turning the tire and reversing its rolling both mirror, so that it does
    not mirror) acts alike on both sides (Salaani, the paper's "Conicity and Plysteer"
    section; Pacejka, *Tire and Vehicle Dynamics*, 3rd ed., ch. 4). An extension: the
    paper describes conicity but does not model it.
    """
    return gamma + side_sign(side) * conicity
