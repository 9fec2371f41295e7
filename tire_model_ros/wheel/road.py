"""
The road under each wheel: a height field, its friction map and the contact plane.

Salaani's paper (and :mod:`.kinematics`) rolls the tire on a flat plane. Everything in
this module is an **extension** of the paper, in the spirit of Project Chrono's terrain
(``ChTerrain::GetHeight``/``GetNormal``/``GetCoefficientFriction``, asked under each
wheel) and of MF-Swift's effective road:

* **Height field** ``z = h(x, y)`` [m] in the world frame of the wheel states (z up): a
  grid of heights, row ``j`` along y and column ``i`` along x, element ``[0, 0]`` at the
  ``origin`` ``(x0, y0)`` and a square cell of side ``resolution`` [m]. Between the grid
  points the height is **bilinear** in the cell; its gradient ``(dh/dx, dh/dy)`` is the
  cell's bilinear gradient (continuous inside a cell, not across its edges). Outside the
  grid (beyond its first and last rows and columns) the road is the flat plane
  ``z = outside_height`` (the node's ``road.height``), slope 0.
* **Friction map**: the same grid of friction scales [-] (> 0), bilinear; outside, 1.
  The scale under a wheel multiplies the node's ``road_friction_scale``.
* **Contact plane** under a wheel: the plane tangent to the road at the point under the
  wheel centre, point ``(x, y, h)`` and unit normal ``n = (-h_x, -h_y, 1) / |.|``. It is
  taken where the wheel's radial line meets the road: a first look-up under the centre
  gives a plane, the second is made at the contact point on that plane (on a uniform
  slope both are the same plane).
* **Basic enveloping** (optional, ``enveloping_length`` ``l_s`` > 0): a tire does not
  feel a road feature shorter than its contact patch as a point contact. MF-Swift's
  effective road (Schmeitz, *A Semi-Empirical Three-Dimensional Model of the Pneumatic
  Tyre Rolling over Arbitrarily Uneven Road Surfaces*, PhD thesis, TU Delft, 2004; and
  Pacejka, *Tire and Vehicle Dynamics*, 3rd ed., sec. 10.2) replaces the road under the
  wheel by an effective height and slope: the mean of a front and a rear cam's heights,
  ``l_s`` apart, and their difference over ``l_s``. This module's basic form replaces
  each cam by the mean road height over its half of the window ``[-a, a]``, ``a = l_s /
  2``, along the wheel heading: the effective height is the triangle-weighted mean
  ``h_e = int h(x + s) (1 - |s|/a) ds / a`` and the longitudinal slope ``(front half's
  mean - rear half's mean) / a``, which is exactly ``dh_e/dx`` (trapezoidal samples at
  most one cell apart, at most 65); the lateral slope is the road's under the centre.
  A step of height H then lifts the effective road smoothly over ``l_s`` (a quadratic
  spline, slope at most ``2 H / l_s``), and the plane's tilt is continuous too: the load
  rises over the patch length instead of jumping. (A flat window, the plain mean, would
  give a slope that jumps as the step enters it, and with it the deflection along the
  normal.)

  Limits (documented in docs/model.md): no elliptical cams, so no "basic curve" shape and
  no swallowing of a short obstacle by the tread (a 1 cm cleat is felt as 1 cm times its
  share of the window); the window length is fixed (Schmeitz's ``l_s`` is a tire
  parameter, about 0.8 of the contact length at the nominal load), it does not grow with
  the deflection; no lateral enveloping (the lateral slope is the point one); the
  effective slope's angle is not fed back as a longitudinal force (MF-Swift's effective
  forward slope ``beta_y`` acts through the contact plane's tilt only, here as well).

Costs: the look-ups read a flat ``array('d')`` with Python floats (no numpy scalars), a
few hundred ns each; :class:`Road` with ``enveloping_length`` 0 costs two look-ups a
state (``benchmarks/road_lookup.py``, docs/benchmarks.md).
"""

from __future__ import annotations

from array import array
from collections.abc import Sequence
import math
from math import sqrt
from typing import Any, NamedTuple

import numpy as np

from ..core.errors import ParameterError

#: The most grid points a map may hold (8 bytes each: 128 MB), height or friction.
MAX_MAP_POINTS = 16_000_000
#: The most samples of the enveloping window.
MAX_WINDOW_SAMPLES = 65
#: a NamedTuple from a tuple, without the generated __new__: about 2x faster per
#: message (benchmarks/wheel_state.py --tricks)
_new = tuple.__new__
UP = (0.0, 0.0, 1.0)


class ContactPlane(NamedTuple):
    """The road plane under one wheel: a point on it, its unit normal, the friction."""

    point: tuple[float, float, float]    #: on the road, world frame [m]
    normal: tuple[float, float, float]   #: unit, pointing up (n_z > 0)
    friction: float                      #: the friction map's scale there [-]


def _grid(name: str, data: Any, positive: bool = False) -> np.ndarray:
    """Return ``data`` as a checked 2-D float64 grid (ParameterError naming ``name``)."""
    try:
        grid = np.asarray(data, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        raise ParameterError(name, type(data).__name__, f'must be numbers ({exc})') from None
    if grid.ndim != 2 or grid.shape[0] < 2 or grid.shape[1] < 2:
        raise ParameterError(name, f'shape {grid.shape}',
                             'must be a 2-D array of at least 2 x 2 (rows along y, columns '
                             'along x)')
    if grid.size > MAX_MAP_POINTS:
        raise ParameterError(name, f'shape {grid.shape}',
                             f'must hold at most {MAX_MAP_POINTS} points (memory bound)')
    finite = np.isfinite(grid)
    if not finite.all():
        j, i = np.argwhere(~finite)[0]
        raise ParameterError(name, f'element [{j}, {i}] = {float(grid[j, i])!r}',
                             'must be finite')
    if positive and not (grid > 0.0).all():
        j, i = np.argwhere(~(grid > 0.0))[0]
        raise ParameterError(name, f'element [{j}, {i}] = {float(grid[j, i])!r}',
                             'must be > 0')
    if not positive and float(np.abs(grid).max()) > 1e4:
        raise ParameterError(name, float(np.abs(grid).max()), 'heights must be within '
                             '+-1e4 m')
    return grid


def load_grid(name: str, path: str, positive: bool = False) -> np.ndarray:
    """
    Read and check a map file (``.npy``, no pickles): ParameterError naming ``name``.

    The size is checked from the file's header before its data are read, so that a huge
    file is refused without loading it.
    """
    try:
        with open(path, 'rb') as f:
            version = np.lib.format.read_magic(f)
            if version == (1, 0):
                shape, _, dtype = np.lib.format.read_array_header_1_0(f)
            else:
                shape, _, dtype = np.lib.format.read_array_header_2_0(f)
            if len(shape) == 2 and shape[0] * shape[1] > MAX_MAP_POINTS:
                raise ParameterError(name, path, f'holds {shape[0]} x {shape[1]} points, '
                                     f'more than {MAX_MAP_POINTS} (memory bound)')
            if dtype.hasobject:
                raise ParameterError(name, path, 'must be an array of numbers, not objects')
        data = np.load(path, allow_pickle=False)
    except ParameterError:
        raise
    except (OSError, ValueError) as exc:
        raise ParameterError(name, path, f'must be a readable .npy file ({exc})') from None
    return _grid(name, data, positive)


class Road:
    """
    A height field (and optionally a friction map) with a flat road around it.

    * ``heights``: 2-D array [m], rows along y, columns along x (None: flat everywhere);
    * ``origin``: ``(x0, y0)`` [m] of element ``[0, 0]``; ``resolution``: the cell side [m];
    * ``outside_height``: z of the road outside the map [m];
    * ``friction``: 2-D array of friction scales [-] on the same grid, or None (1);
    * ``enveloping_length``: ``l_s`` [m] of the basic enveloping, 0 = point contact.

    Raises ParameterError (naming ``road.heightfield`` and friends) for a grid that is
    not 2-D, too big, not finite, or for a friction map of another shape.
    """

    def __init__(self, heights: Any = None, origin: Sequence[float] = (0.0, 0.0),
                 resolution: float = 1.0, outside_height: float = 0.0, friction: Any = None,
                 enveloping_length: float = 0.0) -> None:
        if not (isinstance(resolution, (int, float)) and math.isfinite(resolution)
                and 1e-4 <= resolution <= 1e3):
            raise ParameterError('road.heightfield_resolution', resolution,
                                 'must be a number in [1e-4, 1e3] m')
        try:
            x0, y0 = (float(v) for v in origin)
        except (TypeError, ValueError):
            raise ParameterError('road.heightfield_origin', origin,
                                 'must be two numbers [x, y]') from None
        if not (math.isfinite(x0) and math.isfinite(y0) and abs(x0) <= 1e7
                and abs(y0) <= 1e7):
            raise ParameterError('road.heightfield_origin', origin,
                                 'must be finite, within +-1e7 m')
        if not (math.isfinite(outside_height) and abs(outside_height) <= 1e4):
            raise ParameterError('road.height', outside_height, 'must be within +-1e4 m')
        if not (math.isfinite(enveloping_length) and 0.0 <= enveloping_length <= 10.0):
            raise ParameterError('road.enveloping_length', enveloping_length,
                                 'must be in [0, 10] m')
        self.origin = (x0, y0)
        self._x0, self._y0 = x0, y0
        self.resolution = float(resolution)
        self.outside_height = float(outside_height)
        self.enveloping_length = float(enveloping_length)
        self._inv = 1.0 / self.resolution
        shape = (0, 0)
        if heights is not None:
            grid = _grid('road.heightfield', heights)
            shape = grid.shape
            self._h = array('d', grid.tobytes())
        else:
            self._h = None
        if friction is not None:
            fr = _grid('road.friction_map', friction, positive=True)
            if heights is not None and fr.shape != shape:
                raise ParameterError('road.friction_map', f'shape {fr.shape}',
                                     f'must have the shape of road.heightfield {shape}')
            shape = fr.shape
            self._mu = array('d', fr.tobytes())
        else:
            self._mu = None
        self.rows, self.columns = shape
        # the last cell's far edge: a point on it belongs to that cell
        self._imax = self.columns - 1
        self._jmax = self.rows - 1
        n = 0 if self.enveloping_length <= 0.0 else min(
            MAX_WINDOW_SAMPLES, max(3, 1 + 2 * math.ceil(
                0.5 * self.enveloping_length / self.resolution)))
        self._window = n
        #: ``height(x, y)`` -> (h [m], dh/dx, dh/dy): bilinear, outside_height outside
        self.height = self._height_function()
        #: ``contact_plane(position, heading)`` -> the :class:`ContactPlane` under a wheel
        self.contact_plane = self._contact_plane_function()
        self.heights = (None if self._h is None
                        else np.frombuffer(self._h, dtype=np.float64).reshape(shape))
        self.friction = (None if self._mu is None
                         else np.frombuffer(self._mu, dtype=np.float64).reshape(shape))

    @property
    def is_flat(self) -> bool:
        """Tell whether the road is the flat plane everywhere (no height field)."""
        return self._h is None

    @property
    def extent(self) -> tuple[float, float, float, float]:
        """Return ``(x_min, x_max, y_min, y_max)`` [m] of the grid (empty without one)."""
        x0, y0 = self.origin
        return (x0, x0 + self._imax * self.resolution, y0, y0 + self._jmax * self.resolution)

    def _cell(self, x: float, y: float) -> tuple[int, float, float] | None:
        """Return the flat index of the cell's corner and the fractions, None outside."""
        u = (x - self.origin[0]) * self._inv
        v = (y - self.origin[1]) * self._inv
        imax, jmax = self._imax, self._jmax
        if not (0.0 <= u <= imax and 0.0 <= v <= jmax):
            return None
        i, j = int(u), int(v)
        if i == imax:
            i -= 1
        if j == jmax:
            j -= 1
        return j * self.columns + i, u - i, v - j

    def _height_function(self) -> Any:
        """Return ``height(x, y)`` with everything it reads bound (the per-state cost)."""
        h, inv, x0, y0 = self._h, self._inv, self._x0, self._y0
        imax, jmax, n, out = self._imax, self._jmax, self.columns, self.outside_height
        outside = (out, 0.0, 0.0)
        if h is None:
            def flat(x: float, y: float) -> tuple[float, float, float]:
                """Return the flat road's height [m] and gradient at (x, y)."""
                return outside
            return flat

        def height(x: float, y: float) -> tuple[float, float, float]:
            """
            Return the road height [m] and its gradient ``(dh/dx, dh/dy)`` [-] at (x, y).

            Bilinear in the cell; outside the grid ``(outside_height, 0, 0)``.
            """
            u = (x - x0) * inv
            v = (y - y0) * inv
            if not (0.0 <= u <= imax and 0.0 <= v <= jmax):
                return outside
            i, j = int(u), int(v)
            if i == imax:
                i -= 1
            if j == jmax:
                j -= 1
            fx, fy = u - i, v - j
            k = j * n + i
            h00, h10, h01, h11 = h[k], h[k + 1], h[k + n], h[k + n + 1]
            a = h10 - h00
            b = h01 - h00
            c = h11 - h10 - h01 + h00
            return (h00 + a * fx + b * fy + c * fx * fy, (a + c * fy) * inv,
                    (b + c * fx) * inv)

        return height

    def friction_scale(self, x: float, y: float) -> float:
        """Return the friction map's scale [-] at ``(x, y)``: bilinear, 1 outside."""
        mu = self._mu
        if mu is None:
            return 1.0
        cell = self._cell(x, y)
        if cell is None:
            return 1.0
        k, fx, fy = cell
        n = self.columns
        m00, m10, m01, m11 = mu[k], mu[k + 1], mu[k + n], mu[k + n + 1]
        return (m00 + (m10 - m00) * fx + (m01 - m00) * fy
                + (m11 - m10 - m01 + m00) * fx * fy)

    def _effective(self, x: float, y: float, hx: float, hy: float
                   ) -> tuple[float, float, float]:
        """Return the enveloped height and gradient at ``(x, y)`` for heading ``(hx, hy)``."""
        n = self._window                       # odd: a sample at s = 0
        a = 0.5 * self.enveloping_length
        step = 2.0 * a / (n - 1)
        mid = n // 2
        height = self.height
        weighted = front = rear = 0.0
        for m in range(n):
            s = (m - mid) * step
            z = height(x + s * hx, y + s * hy)[0]
            end = 0.5 if m in (0, mid, n - 1) else 1.0     # trapezoid ends of each half
            weighted += (1.0 - abs(s) / a) * z
            if m <= mid:
                rear += end * z
            if m >= mid:
                front += end * z
        z_e = weighted * step / a              # the triangle's weights sum to a / step
        slope = (front - rear) / mid / a       # (front mean - rear mean) / a
        _, gx, gy = height(x, y)
        lateral = -hy * gx + hx * gy           # the point slope across the heading
        return z_e, slope * hx - lateral * hy, slope * hy + lateral * hx

    def plane(self, x: float, y: float, heading: tuple[float, float] = (1.0, 0.0)
              ) -> tuple[float, float, float]:
        """
        Return the road's (effective) height [m] and gradient at ``(x, y)``.

        ``heading`` is the wheel's horizontal unit heading (world x, y), used by the
        enveloping window only.
        """
        if self._window and self._h is not None:
            return self._effective(x, y, heading[0], heading[1])
        return self.height(x, y)

    def _contact_plane_function(self) -> Any:
        """Return ``contact_plane(position, heading)`` with what it reads bound."""
        height, friction = self.height, self.friction_scale
        has_mu, window, effective = self._mu is not None, self._window, self._effective
        grid, inv, x0, y0 = self._h, self._inv, self._x0, self._y0
        imax, jmax, n = self._imax, self._jmax, self.columns

        def plane(x: float, y: float, h: float, gx: float, gy: float) -> ContactPlane:
            inv_n = 1.0 / sqrt(1.0 + gx * gx + gy * gy)
            return _new(ContactPlane, ((x, y, h), (-gx * inv_n, -gy * inv_n, inv_n),
                                       friction(x, y) if has_mu else 1.0))

        def contact_plane(position: Sequence[float],
                          heading: tuple[float, float] = (1.0, 0.0)) -> ContactPlane:
            """
            Return the contact plane under a wheel centre ``position`` [m] (world frame).

            Looked up under the centre, then once more at the point of that plane below
            the centre along its normal (the contact point of an uncambered wheel).
            ``heading`` (the wheel's horizontal unit heading) orients the enveloping
            window.
            """
            x, y, z = position
            if window:
                def look(px: float, py: float) -> tuple[float, float, float]:
                    return effective(px, py, heading[0], heading[1])
                h, gx, gy = look(x, y)
            else:
                look = height
                u = (x - x0) * inv
                v = (y - y0) * inv
                if grid is None or not (0.0 <= u <= imax and 0.0 <= v <= jmax):
                    return plane(x, y, *height(x, y))
                i, j = int(u), int(v)      # the first look-up, written out (the hot path)
                if i == imax:
                    i -= 1
                if j == jmax:
                    j -= 1
                fx, fy = u - i, v - j
                k = j * n + i
                h00, h10, h01, h11 = grid[k], grid[k + 1], grid[k + n], grid[k + n + 1]
                a = h10 - h00
                b = h01 - h00
                c = h11 - h10 - h01 + h00
                h = h00 + a * fx + b * fy + c * fx * fy
                gx, gy = (a + c * fy) * inv, (b + c * fx) * inv
                if gx == 0.0 and gy == 0.0:
                    return _new(ContactPlane, ((x, y, h), UP,
                                               friction(x, y) if has_mu else 1.0))
                # the foot of the centre on the plane, as below, and the second look-up
                # written out too (in the same cell, its coefficients serve again)
                kf = (z - h) / (1.0 + gx * gx + gy * gy)
                xc, yc = x + kf * gx, y + kf * gy
                u = (xc - x0) * inv
                v = (yc - y0) * inv
                if 0.0 <= u <= imax and 0.0 <= v <= jmax:
                    fx, fy = u - i, v - j
                    if not (0.0 <= fx <= 1.0 and 0.0 <= fy <= 1.0):
                        i, j = int(u), int(v)
                        if i == imax:
                            i -= 1
                        if j == jmax:
                            j -= 1
                        fx, fy = u - i, v - j
                        k = j * n + i
                        h00, h10 = grid[k], grid[k + 1]
                        h01, h11 = grid[k + n], grid[k + n + 1]
                        a = h10 - h00
                        b = h01 - h00
                        c = h11 - h10 - h01 + h00
                    gx, gy = (a + c * fy) * inv, (b + c * fx) * inv
                    h = (h00 + a * fx + b * fy + c * fx * fy
                         + gx * (x - xc) + gy * (y - yc))
                else:
                    h, gx, gy = height(xc, yc)
                    h = h + gx * (x - xc) + gy * (y - yc)
                inv_n = 1.0 / sqrt(1.0 + gx * gx + gy * gy)
                return _new(ContactPlane, ((x, y, h), (-gx * inv_n, -gy * inv_n, inv_n),
                                           friction(x, y) if has_mu else 1.0))
            if gx != 0.0 or gy != 0.0:
                # the foot of the centre on the plane: c - ((c - p) . n) n, p = (x, y, h)
                k = (z - h) / (1.0 + gx * gx + gy * gy)
                xc, yc = x + k * gx, y + k * gy
                h, gx, gy = look(xc, yc)
                h = h + gx * (x - xc) + gy * (y - yc)   # the plane's height under the centre
            return plane(x, y, h, gx, gy)

        return contact_plane


def road_frame(normal: Sequence[float]) -> tuple[tuple[float, float, float, float],
                                                 tuple[float, ...]]:
    """
    Return the road frame of a unit ``normal``: quaternion and rotation world <- road.

    The shortest rotation taking world z to the normal (``q = (z x n, 1 + z . n)``
    normalised): road z is the normal, road x and y the world's tilted with it. The
    rotation is 9 numbers, row by row.
    """
    nx, ny, nz = normal
    w = 1.0 + nz
    inv = 1.0 / math.sqrt(nx * nx + ny * ny + w * w)
    qx, qy, qw = -ny * inv, nx * inv, w * inv
    xx, yy, xy = qx * qx, qy * qy, qx * qy
    wx, wy = qw * qx, qw * qy
    return (qx, qy, 0.0, qw), (1.0 - 2.0 * yy, 2.0 * xy, 2.0 * wy,
                               2.0 * xy, 1.0 - 2.0 * xx, -2.0 * wx,
                               -2.0 * wy, 2.0 * wx, 1.0 - 2.0 * (xx + yy))


def pose_on_plane(plane: ContactPlane, position: Sequence[float],
                  orientation: Sequence[float], road_height: float
                  ) -> tuple[tuple[float, float, float], tuple[float, float, float, float],
                             tuple[float, ...] | None]:
    """
    Return a wheel's pose in the road frame of ``plane``, for the flat-road kinematics.

    The road frame has its origin ``road_height`` below the plane's point and z along the
    normal, so that the flat-road rules of :mod:`.kinematics` (road ``z = road_height``)
    see the tilted plane: ``position' = Q^T (c - p) + (0, 0, road_height)`` and
    ``orientation' = q_Q^* q``. Returns ``(position', orientation', Q)`` with Q the
    rotation world <- road (9 numbers, row by row), or None for a horizontal plane (then
    only the height shifts). The twist, in link axes, is the same in either frame (the
    road does not move).
    """
    px, py, pz = plane.point
    nx, ny, nz = plane.normal
    if nx == 0.0 and ny == 0.0:
        return ((position[0], position[1], position[2] - pz + road_height),
                tuple(orientation), None)  # type: ignore[return-value]
    (ax, ay, _, aw), m = road_frame(plane.normal)
    dx, dy, dz = position[0] - px, position[1] - py, position[2] - pz
    pos = (m[0] * dx + m[3] * dy + m[6] * dz, m[1] * dx + m[4] * dy + m[7] * dz,
           m[2] * dx + m[5] * dy + m[8] * dz + road_height)
    bx, by, bz, bw = orientation
    # conj(q_Q) * q, q_Q = (ax, ay, 0, aw)
    cx, cy = -ax, -ay
    ori = (aw * bx + cx * bw + cy * bz, aw * by - cx * bz + cy * bw,
           aw * bz + cx * by - cy * bx, aw * bw - cx * bx - cy * by)
    return pos, ori, m


def heading_of(orientation: Sequence[float], axis: Sequence[float]) -> tuple[float, float]:
    """
    Return a wheel's horizontal heading (world x, y, unit) from its link quaternion.

    ``axis`` is the spin axis in the link frame; the heading is ``a x z`` normalised, a
    the spin axis in the world ((1, 0) for a wheel lying flat).
    """
    qx, qy, qz, qw = orientation
    bx, by, bz = axis
    n2 = qx * qx + qy * qy + qz * qz + qw * qw
    s = 2.0 / n2 if n2 > 0.0 else 0.0
    a0 = (1.0 - s * (qy * qy + qz * qz)) * bx + s * (qx * qy - qz * qw) * by \
        + s * (qx * qz + qy * qw) * bz
    a1 = s * (qx * qy + qz * qw) * bx + (1.0 - s * (qx * qx + qz * qz)) * by \
        + s * (qy * qz - qx * qw) * bz
    c = math.hypot(a0, a1)
    if not c > 1e-9:
        return 1.0, 0.0
    return a1 / c, -a0 / c


def rotate(m: Sequence[float], v: Sequence[float]) -> tuple[float, float, float]:
    """Return ``M v`` for a rotation M given as 9 numbers, row by row."""
    return (m[0] * v[0] + m[1] * v[1] + m[2] * v[2], m[3] * v[0] + m[4] * v[1] + m[5] * v[2],
            m[6] * v[0] + m[7] * v[1] + m[8] * v[2])


def load_road(settings: dict[str, Any]) -> Road | None:
    """
    Build the node's road from its checked settings; None for the flat road of old.

    ``road.heightfield`` and ``road.friction_map`` are ``.npy`` paths ('' = none),
    ``road.heightfield_origin`` [x, y] [m], ``road.heightfield_resolution`` [m],
    ``road.height`` (outside the map) and ``road.enveloping_length``. Raises
    ParameterError naming the parameter, so that a bad file is refused as a whole.
    """
    hf, fm = settings['road.heightfield'], settings['road.friction_map']
    if not hf and not fm:
        return None
    heights = load_grid('road.heightfield', hf) if hf else None
    friction = load_grid('road.friction_map', fm, positive=True) if fm else None
    return Road(heights, settings['road.heightfield_origin'],
                settings['road.heightfield_resolution'], settings['road.height'],
                friction, settings['road.enveloping_length'])


__all__ = ['ContactPlane', 'MAX_MAP_POINTS', 'Road', 'heading_of', 'load_grid', 'load_road',
           'pose_on_plane', 'road_frame', 'rotate']
