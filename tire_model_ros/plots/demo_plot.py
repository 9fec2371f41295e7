"""
The demo cars' PNG figures: a run of the planar car, a run of the MuJoCo car.

``vehicle_sim_node`` and ``mujoco_sim_node`` write them at the end of a run (their
``plot`` parameter); matplotlib is imported when a figure is drawn, and needed only then.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from .run_figures import carcass_deflection, trajectory_scale
from ..core.wheels import FOUR_WHEELS

#: the front wheels among FOUR_WHEELS: the steered ones
FRONT = (0, 1)


def write_vehicle_plot(log: dict[str, np.ndarray], path: str, title: str) -> None:
    """PNG: trajectory, speed and yaw rate, and every wheel's Fx and Fy over time."""
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(2, 2, figsize=(11, 8))
    ax[0, 0].plot(log['x'], log['y'])
    ax[0, 0].set(xlabel='x [m]', ylabel='y [m] (left)', title='trajectory')
    ax[0, 0].axis('equal')
    ax[0, 1].plot(log['t'], log['u'], label='u [m/s]')
    ax[0, 1].plot(log['t'], 10 * log['r'], label='yaw rate x 10 [rad/s]')
    ax[0, 1].set(xlabel='t [s]', title='speed and yaw rate')
    ax[0, 1].legend()
    for i, w in enumerate(FOUR_WHEELS):
        ax[1, 0].plot(log['t'], log['fx'][:, i], label=w)
        ax[1, 1].plot(log['t'], log['fy'][:, i], label=w)
    ax[1, 0].set(xlabel='t [s]', ylabel='Fx [N]', title='longitudinal tire forces (ISO)')
    ax[1, 1].set(xlabel='t [s]', ylabel='Fy [N]', title='lateral tire forces (ISO)')
    ax[1, 0].legend()
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)


def write_mujoco_plot(h: Any, path: str, title: str, rest: float | None = None,
                      tire: Any = None, steering: Any = None) -> None:
    """
    PNG: trajectory, speed and yaw rate, and every wheel's Fx, Fy and Fz over time.

    ``h`` is the run's ``History`` (``tire_model_ros.demo.mujoco_run``). With ``rest``,
    the time [s] the car first came to rest, a third row: the chassis displacement from
    its position then [mm], the tires' carcass deflections Fx / k_x [mm]
    (:mod:`.run_figures`; with ``tire``, when it has transient slip) and the wheel spins.
    With ``steering`` (the parking maneuver's ``SteeringMoments``), a last row of them.
    """
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    from matplotlib.ticker import MaxNLocator

    rows = (2 if rest is None else 3) + (steering is not None)
    fig, ax = plt.subplots(rows, 3, figsize=(15, 4 * rows))
    if steering is not None:    # the parking maneuver: the steering-axis moment
        plot_steering_moments(ax[-1], steering, h['steer'])
    t = h['t']
    scale, unit = trajectory_scale(h['x'], h['y'])
    ax[0, 0].plot(scale * h['x'], scale * h['y'])
    ax[0, 0].set(xlabel=f'x [{unit}]', ylabel=f'y [{unit}] (left)', title='trajectory')
    ax[0, 0].axis('equal')
    ax[0, 0].xaxis.set_major_locator(MaxNLocator(5))
    ax[0, 1].plot(t, h['u'], label='u [m/s]')
    ax[0, 1].plot(t, 10 * h['r'], label='yaw rate x 10 [rad/s]')
    ax[0, 1].plot(t, h['ay'], label='a_y [m/s^2]')
    ax[0, 1].plot(t, h['ax'], label='a_x [m/s^2]')
    ax[0, 1].set(xlabel='t [s]', title='speed, yaw rate, accelerations')
    ax[0, 1].legend()
    for i, w in enumerate(FOUR_WHEELS):
        ax[0, 2].plot(t, h['fz'][:, i], label=w)
        ax[1, 0].plot(t, h['fx'][:, i], label=w)
        ax[1, 1].plot(t, h['fy'][:, i], label=w)
        ax[1, 2].plot(t, h['kappa'][:, i], label=w)
    ax[0, 2].set(xlabel='t [s]', ylabel='Fz [N]', title='normal loads')
    ax[1, 0].set(xlabel='t [s]', ylabel='Fx [N]', title='longitudinal tire forces (ISO)')
    ax[1, 1].set(xlabel='t [s]', ylabel='Fy [N]', title='lateral tire forces (ISO)')
    ax[1, 2].set(xlabel='t [s]', ylabel='kappa [-]', title='longitudinal slip (SAE)')
    if rest is not None:
        k = int(np.searchsorted(t, rest))
        ax[2, 0].plot(t[k:], 1e3 * (h['x'][k:] - h['x'][k]), label='x')
        ax[2, 0].plot(t[k:], 1e3 * (h['y'][k:] - h['y'][k]), label='y')
        ax[2, 0].set(xlabel='t [s]', ylabel='[mm]',
                     title=f'chassis moved since it came to rest (t = {rest:.2f} s)')
        deflection = carcass_deflection(h, tire) if tire is not None else None
        for i, w in enumerate(FOUR_WHEELS):
            if deflection is not None:
                ax[2, 1].plot(t, 1e3 * deflection[:, i], label=w)
            ax[2, 2].plot(t, h['spin'][:, i], label=w)
        ax[2, 1].set(xlabel='t [s]', ylabel='Fx / k_x [mm]',
                     title='carcass deflection, longitudinal (ISO)' if deflection is not None
                     else 'carcass deflection: no transient slip')
        ax[2, 2].set(xlabel='t [s]', ylabel='[rad/s]', title='wheel spin')
    for a in ax.flat[2:]:
        a.legend(fontsize=7)
    fig.suptitle(title)
    fig.tight_layout(rect=(0.0, 0.0, 1.0, 0.97))   # the title above the subplots' titles
    fig.savefig(path, dpi=80)
    plt.close(fig)


def plot_steering_moments(ax: Any, m: Any, steer: Any = None) -> None:
    """
    Plot on three axes: both moments, their difference (turn slip's), the steer angle.

    ``m`` holds ``t`` [s] and the front wheels' moments about the steering axis with and
    without turn slip [N m], (n, 2) (``tire_model_ros.demo.steering_moment``).
    """
    for c, name in enumerate(FOUR_WHEELS[j] for j in FRONT):
        ax[0].plot(m.t, m.with_turn_slip[:, c], label=f'{name}, with turn slip')
        ax[0].plot(m.t, m.without_turn_slip[:, c], '--', label=f'{name}, without')
        ax[1].plot(m.t, m.with_turn_slip[:, c] - m.without_turn_slip[:, c], label=name)
    ax[0].set(xlabel='t [s]', ylabel='[N m]',
              title='steering-axis moment (front wheels, world z)')
    ax[1].set(xlabel='t [s]', ylabel='[N m]', title='its turn-slip part (with - without)')
    if steer is not None:
        ax[2].plot(m.t[:len(steer)], np.asarray(steer)[:len(m.t)], label='steer')
    ax[2].set(xlabel='t [s]', ylabel='[rad]', title='road-wheel steer angle (left +)')
