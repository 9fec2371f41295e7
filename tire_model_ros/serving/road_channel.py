"""
A wheel's road plane from the simulator: the ``W/road`` topic (``road.source: topic``).

A simulator that has its own terrain sends, per wheel, a ``geometry_msgs/PoseStamped``:
the position is the road point under the wheel, the orientation's z axis the road normal
(world frame of the states), stamped like the state. The plane replaces the map for that
wheel, under the load's rules: before the first plane, or with one further than
``max_load_age`` from the state's stamp (either side), no wrench. A plane message that is
not finite, whose quaternion norm is out of [1e-3, 1e3] or whose normal points less than
0.1 up (a wall, or a road upside down) is rejected and the previous plane stays.
"""

from __future__ import annotations

from collections.abc import Sequence
import math

from .channels import WheelChannel
from ..wheel.road import ContactPlane

#: the least z component of a road normal from the topic (about 84 degrees of slope)
MIN_NORMAL_Z = 0.1


def plane_from_pose(position: Sequence[float], orientation: Sequence[float]) -> ContactPlane:
    """
    Return the contact plane of a road pose; ValueError naming the rule if unusable.

    The normal is the z axis of the (normalised) quaternion ``(x, y, z, w)``.
    """
    px, py, pz = (float(v) for v in position)
    qx, qy, qz, qw = (float(v) for v in orientation)
    if not all(math.isfinite(v) for v in (px, py, pz, qx, qy, qz, qw)):
        raise ValueError(f'pose ({px!r}, {py!r}, {pz!r}), ({qx!r}, {qy!r}, {qz!r}, '
                         f'{qw!r}): must be finite')
    n2 = qx * qx + qy * qy + qz * qz + qw * qw
    if not 1e-6 <= n2 <= 1e6:
        raise ValueError(f'orientation norm {math.sqrt(n2)!r}: must be in [1e-3, 1e3]')
    s = 2.0 / n2
    normal = (s * (qx * qz + qy * qw), s * (qy * qz - qx * qw), 1.0 - s * (qx * qx + qy * qy))
    if not normal[2] >= MIN_NORMAL_Z:
        raise ValueError(f'road normal {normal!r}: its z must be >= {MIN_NORMAL_Z} (a road, '
                         'not a wall)')
    return ContactPlane((px, py, pz), normal, 1.0)


def on_road(ch: WheelChannel, stamp_ns: int, position: Sequence[float],
            orientation: Sequence[float]) -> bool:
    """Take one ``W/road`` message; False (counted, reported) if rejected."""
    try:
        plane = plane_from_pose(position, orientation)
    except (TypeError, ValueError) as exc:
        ch.problem('rejected', f'road rejected: {exc}', stamp_ns)
        return False
    ch.road_plane, ch.road_stamp_ns = plane, stamp_ns
    return True


def road_refused(ch: WheelChannel, stamp_ns: int, limit_ns: int, max_age: float) -> bool:
    """Tell (and record on ``ch``) whether the wheel's road plane cannot serve the state."""
    if ch.road_stamp_ns is None:
        ch.problem('no_load', 'no road (W/road) received yet', stamp_ns)
        return True
    age = stamp_ns - ch.road_stamp_ns
    if limit_ns and (age > limit_ns or age < -limit_ns):
        ch.problem('stale', (f'road stale: {age * 1e-9:.3f} s old' if age > 0 else
                             f'road from the future: {-age * 1e-9:.3f} s ahead')
                   + f' of the state stamp, beyond max_load_age {max_age:g} s', stamp_ns)
        return True
    return False
