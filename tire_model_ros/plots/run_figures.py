"""
What the MuJoCo demo's PNG plots, as numbers (the figure itself: :mod:`.demo_plot`).

The tire's contact-point deflection is the carcass spring's: the force it carries over its
stiffness, ``u = Fx / k_x`` (``transient.longitudinal_stiffness``), bounded by the
friction the road gives. The transient-slip state ``sigma_kappa kappa'`` is that
deflection only in the linear range: while the wheel slides (a braking stop) it grows with
the slip (-115 mm on a stop), where the carcass is held at ``mu Fz / k_x``. The trajectory
of a car that hardly moves is drawn in millimetres, so that its tick labels stay apart.
"""

from __future__ import annotations

from typing import Any

import numpy as np


def carcass_deflection(h: Any, tire: Any) -> np.ndarray | None:
    """
    Return each wheel's longitudinal carcass deflection ``Fx / k_x`` [m], (n, 4).

    ``h`` is the run's ``tire_model_ros.demo.mujoco_run.History`` (``fx`` in ISO axes: positive
    forward); None for a tire without transient slip (no carcass stiffness).
    """
    k_x = float(tire['transient.longitudinal_stiffness'])
    if not k_x > 0.0:
        return None
    return np.asarray(h['fx'], dtype=float) / k_x


def trajectory_scale(x: np.ndarray, y: np.ndarray) -> tuple[float, str]:
    """Return the factor and unit to draw a trajectory in: m, or mm below 1 m of extent."""
    extent = max(float(np.ptp(x)) if len(x) else 0.0, float(np.ptp(y)) if len(y) else 0.0)
    return (1.0, 'm') if extent >= 1.0 else (1e3, 'mm')


__all__ = ['carcass_deflection', 'trajectory_scale']
