"""
The node's road and marker parameters: the terrain under each wheel, and what RViz sees.

Fields of the one validation vocabulary (:mod:`..core.schema`), part of the node's schema
(:mod:`.node_parameters`). The files are read and checked as a whole by
:func:`tire_model_ros.wheel.road.load_road` (:func:`road_for`): a bad file is refused with
its reason and the road in force stays.
"""

from __future__ import annotations

from collections.abc import Mapping
import os
from typing import Any

from ..core.errors import ParameterError
from ..core.schema import Field
from ..wheel.road import load_road, Road

#: Where each wheel's road plane comes from.
ROAD_SOURCES = ('map', 'topic')
#: The settings that make the road (a change of one of them re-reads the files).
ROAD_KEYS = ('road.heightfield', 'road.heightfield_origin', 'road.heightfield_resolution',
             'road.friction_map', 'road.height', 'road.enveloping_length')

ROAD_FIELDS = (
    Field('road.heightfield', 'str', '',
          'input state: a .npy file of road heights [m] (rows along y, columns along x, in '
          'the frame of the states), bilinear; outside it the road is at road.height. '
          "'' = the flat road."),
    Field('road.heightfield_origin', 'floats', [0.0, 0.0],
          'input state: [x, y] of element [0, 0] of road.heightfield (and of '
          'road.friction_map) [m].', unit='m', length=2, low=-1e7, high=1e7),
    Field('road.heightfield_resolution', 'float', 1.0,
          'input state: the grid spacing of road.heightfield and road.friction_map [m].',
          unit='m', low=1e-4, high=1e3),
    Field('road.friction_map', 'str', '',
          'input state: a .npy file of friction scales (> 0) on the grid of '
          'road.heightfield, multiplying road_friction_scale under each wheel (1 outside). '
          "'' = none."),
    Field('road.enveloping_length', 'float', 0.0,
          'input state: base length l_s of the basic enveloping (an effective road height '
          'and slope averaged over l_s along the wheel heading, after Schmeitz / MF-Swift) '
          '[m]; 0 = point contact. About 0.8 of the contact length.', unit='m', low=0.0,
          high=10.0),
    Field('road.source', 'choice', 'map',
          "input state: each wheel's road plane from the map (road.heightfield, flat "
          'without one) or from the topic W/road (geometry_msgs/PoseStamped: the road point '
          "under the wheel, the orientation's z axis the normal; stale beyond max_load_age "
          'like the load).', choices=ROAD_SOURCES, read_only=True),
    Field('road.wheel_friction_scales', 'floats', None,
          'input state: one friction scale (> 0) per wheel, in the order of wheels, '
          'multiplying road_friction_scale and the map (a simulator that knows its '
          'surfaces sets it). Not set: 1 for every wheel.', low=1e-3, high=10.0),
)

MARKER_FIELDS = (
    Field('marker_rate', 'float', 10.0,
          'Rate of ~/markers (visualization_msgs/MarkerArray: per wheel the force arrow, '
          'the friction-use sphere and a text of slips and load) [Hz]; 0 = off.',
          unit='Hz', low=0.0, high=100.0),
    Field('marker_scale', 'float', 1e-4,
          'Length of the force arrows per newton [m/N].', unit='m/N', low=1e-9, high=1.0,
          strict=False),
)


def _signature(settings: Mapping[str, Any]) -> tuple[Any, ...]:
    """Return the road settings and, for each file, its size and modification time."""
    files = []
    for key in ('road.heightfield', 'road.friction_map'):
        try:
            st = os.stat(settings[key]) if settings[key] else None
        except (OSError, ValueError):   # missing, or not a path (a NUL byte)
            st = None
        files.append(None if st is None else (st.st_size, st.st_mtime_ns))
    return tuple(settings[k] for k in ROAD_KEYS) + tuple(files)


def road_for(settings: Mapping[str, Any], previous: Road | None = None,
             previous_settings: Mapping[str, Any] | None = None) -> Road | None:
    """
    Return the road of checked ``settings``; ``previous`` again if nothing changed.

    Nothing changed: the same road settings and the same files (size and modification
    time: a file rewritten in place, set again, is read again). Raises ParameterError
    naming the parameter (a file that cannot be read, a grid of the wrong shape, size or
    values).
    """
    signature = _signature(settings)
    if (previous_settings is not None and previous is not None
            and getattr(previous, 'signature', None) == signature):
        return previous
    road = load_road(dict(settings))
    if road is not None:
        road.signature = signature    # type: ignore[attr-defined]
    return road


def wheel_friction(settings: Mapping[str, Any]) -> dict[str, float]:
    """Return wheel -> friction scale from ``road.wheel_friction_scales`` (empty: all 1)."""
    scales = settings['road.wheel_friction_scales']
    if scales is None:
        return {}
    wheels = settings['wheels']
    if len(scales) != len(wheels):
        raise ParameterError('road.wheel_friction_scales', list(scales),
                             f'must have one entry per wheel ({len(wheels)})')
    return {w: float(s) for w, s in zip(wheels, scales) if s != 1.0}
