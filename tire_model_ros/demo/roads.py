"""
The roads of the MuJoCo demo: one height field (and friction map) for the car and its tires.

A maneuver that needs a road (``speed_bump``, ``ramp``, ``split_mu_braking`` of
:mod:`.mujoco_drivers`) names a :class:`DemoRoad`. :func:`write_road` writes it as the
tire node's own files (``heights.npy``, ``friction.npy``) and a params file that sets the
node's ``road.*`` parameters (section ``/**``); ``scripts/demo.sh`` gives that file to the
tire nodes and to ``mujoco_sim_node`` (``-p road_params:=``), which reads the road back
with the node's own loader (:func:`tire_model_ros.wheel.road.load_road`) and puts the same
heights into the MuJoCo world as an ``hfield`` geom (:func:`hfield_xml`,
:func:`set_hfield`): sim and tires see one road. The tires' forces come from the tire
model on that road (MuJoCo's contacts stay disabled); the ``hfield`` is the world's
geometry, for the viewer and for ray casts.

``python -m tire_model_ros.demo.road_files MANEUVER DIR`` writes the files of a
maneuver's road into DIR and prints the params file's path ('' for a maneuver without a
road).
"""

from __future__ import annotations

from dataclasses import dataclass
import math
import os
from typing import Any

import numpy as np
import yaml

from ..wheel.road import load_road, Road


@dataclass(frozen=True)
class DemoRoad:
    """A demo road: heights [m] (rows along y), friction scales or None, the grid."""

    name: str
    heights: np.ndarray | None
    origin: tuple[float, float]
    resolution: float
    friction: np.ndarray | None = None
    enveloping_length: float = 0.0

    def road(self) -> Road:
        """Return the core road of these grids."""
        return Road(self.heights, self.origin, self.resolution, 0.0, self.friction,
                    self.enveloping_length)


def _grid(x_range: tuple[float, float], y_range: tuple[float, float], res: float
          ) -> tuple[np.ndarray, np.ndarray]:
    x = np.arange(x_range[0], x_range[1] + 0.5 * res, res)
    y = np.arange(y_range[0], y_range[1] + 0.5 * res, res)
    return np.meshgrid(x, y)


def speed_bump(height: float = 0.1, length: float = 0.5, at: float = 8.0,
               resolution: float = 0.02) -> DemoRoad:
    """
    Return a bump of ``height`` x ``length`` [m] across the road at x = ``at``.

    A (1 - cos) profile (a round-topped hump, as a speed bump is), the full width of the
    map; the tire envelopes it over a 0.15 m base (``road.enveloping_length``).
    """
    xx, _ = _grid((-4.0, 24.0), (-2.0, 2.0), resolution)
    s = (xx - at) / length
    heights = np.where(np.abs(s) < 0.5, 0.5 * height * (1.0 + np.cos(2.0 * math.pi * s)),
                       0.0)
    return DemoRoad('speed_bump', heights, (-4.0, -2.0), resolution, None, 0.15)


def ramp(grade: float = 0.15, start: float = 6.0, blend: float = 2.0,
         resolution: float = 0.05) -> DemoRoad:
    """
    Return a road that rises by ``grade`` (tan) along +x from x = ``start``.

    The grade comes in over ``blend`` m (a parabola, so the road has no kink): full grade
    from ``start + blend``, up to x = 45 m.
    """
    xx, _ = _grid((-5.0, 45.0), (-3.0, 3.0), resolution)
    d = np.clip(xx - start, 0.0, None)
    heights = np.where(d < blend, 0.5 * grade * d * d / blend, grade * (d - 0.5 * blend))
    return DemoRoad('ramp', heights, (-5.0, -3.0), resolution)


def split_mu(left: float = 0.3, right: float = 1.0, resolution: float = 0.25) -> DemoRoad:
    """
    Return a flat road whose friction scale is ``left`` for y > 0 and ``right`` for y < 0.

    The change is bilinear over one cell (``resolution``) across y = 0, the car's centre
    line: its left wheels run on ``left``, its right ones on ``right``.
    """
    _, yy = _grid((-10.0, 150.0), (-4.0, 4.0), resolution)
    friction = np.where(yy > 0.0, left, right)
    return DemoRoad('split_mu', None, (-10.0, -4.0), resolution, friction)


def write_road(road: DemoRoad, directory: str) -> str:
    """
    Write a road as the tire node's files in ``directory``; return the params file's path.

    The params file (``road.yaml``, section ``/**``) sets ``road.heightfield``,
    ``road.friction_map`` (absolute paths), ``road.heightfield_origin``,
    ``road.heightfield_resolution`` and ``road.enveloping_length``.
    """
    os.makedirs(directory, exist_ok=True)
    directory = os.path.abspath(directory)
    values: dict[str, Any] = {'heightfield': '', 'friction_map': '',
                              'heightfield_origin': [float(v) for v in road.origin],
                              'heightfield_resolution': float(road.resolution),
                              'enveloping_length': float(road.enveloping_length)}
    if road.heights is not None:
        values['heightfield'] = os.path.join(directory, 'heights.npy')
        np.save(values['heightfield'], road.heights)
    if road.friction is not None:
        values['friction_map'] = os.path.join(directory, 'friction.npy')
        np.save(values['friction_map'], road.friction)
    path = os.path.join(directory, 'road.yaml')
    with open(path, 'w') as f:
        yaml.safe_dump({'/**': {'ros__parameters': {'road': values}}}, f)
    return path


def read_road(path: str) -> Road | None:
    """
    Return the road a tire node's params file sets (its ``road.*`` keys), as the node does.

    Raises ParameterError naming the parameter for a bad file (through the node's own
    validation, :func:`tire_model_ros.serving.node_parameters.node_settings`).
    """
    from ..serving.node_parameters import node_settings
    from ..serving.params_files import load_params_file
    values = {k: v for k, v in load_params_file(path, 'mujoco_sim', '/').items()
              if k.startswith('road.')}
    return load_road(node_settings(values))


def maneuver_road(maneuver: Any, params_file: str = '') -> Road | None:
    """
    Return the road of a maneuver as the tire nodes read it (None: the flat road).

    ``params_file`` is the tire nodes' road file (:func:`write_road`); without one the
    maneuver's road is written to a temporary folder and read back, so the in-process
    tires and the world read the very files a tire node would.
    """
    if params_file:
        return read_road(params_file)
    if maneuver.road is None:
        return None
    import tempfile
    return read_road(write_road(maneuver.road, tempfile.mkdtemp(prefix='tire_road_')))


def road_summary(h: Any, maneuver: Any, rest: float | None,
                 settle_time: float = 0.5) -> dict[str, float]:
    """
    Return the road maneuvers' figures of a run (empty for a maneuver without a road).

    ``peak_fz_n`` (the largest wheel load after ``settle_time``) and ``static_fz_n`` (the
    largest wheel load at ``settle_time``, before the car reaches the road's feature);
    ``yaw_at_stop_deg`` (the heading when the car first came to rest, or at the end).
    """
    if maneuver.road is None or not len(h['t']):
        return {}
    t = h['t']
    after = t >= settle_time
    fz = h['fz']
    k = int(np.argmax(after)) if after.any() else 0
    stop = len(t) - 1 if rest is None else int(np.searchsorted(t, rest))
    return {'peak_fz_n': float(fz[after].max()) if after.any() else float(fz.max()),
            'static_fz_n': float(fz[k].max()),
            'yaw_at_stop_deg': math.degrees(float(h['yaw'][min(stop, len(t) - 1)]))}


def hfield_xml(road: Road | None) -> tuple[str, str]:
    """
    Return the MJCF ``<asset>`` and ``<geom>`` of the road's height field ('' without one).

    MuJoCo's height field: ``size = (rx, ry, top, base)``, its rows along y from ``-ry``,
    elevations ``data * top`` above the geom's z; here the geom's z is the lowest height
    and ``top`` the span (the data come from :func:`set_hfield`).
    """
    if road is None or road.heights is None:
        return '', ''
    h = road.heights
    lo, hi = float(h.min()), float(h.max())
    top = max(hi - lo, 1e-6)
    rx = 0.5 * (road.columns - 1) * road.resolution
    ry = 0.5 * (road.rows - 1) * road.resolution
    cx, cy = road.origin[0] + rx, road.origin[1] + ry
    asset = (f'<asset><hfield name="road_field" nrow="{road.rows}" ncol="{road.columns}" '
             f'size="{rx} {ry} {top} 0.1"/></asset>')
    geom = (f'<geom name="road_field" type="hfield" hfield="road_field" '
            f'pos="{cx} {cy} {lo}" contype="0" conaffinity="0" rgba="0.4 0.4 0.4 1"/>')
    return asset, geom


def set_hfield(model: Any, road: Road | None) -> None:
    """Fill the MuJoCo model's ``road_field`` with the road's heights (normalised)."""
    if road is None or road.heights is None:
        return
    h = road.heights
    lo = float(h.min())
    top = max(float(h.max()) - lo, 1e-6)
    model.hfield_data[:] = ((h - lo) / top).ravel()


ROADS = {'speed_bump': speed_bump, 'ramp': ramp, 'split_mu': split_mu}

__all__ = ['DemoRoad', 'ROADS', 'hfield_xml', 'maneuver_road', 'ramp', 'read_road',
           'road_summary', 'set_hfield', 'speed_bump', 'split_mu', 'write_road']
