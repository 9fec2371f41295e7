"""The road under each wheel (wheel.road): height field, contact plane, enveloping, friction."""

import math

import numpy as np
import pytest
from tire_model_ros import load_preset
from tire_model_ros.core.errors import ParameterError
from tire_model_ros.wheel.kinematics import quaternion_to_matrix, WheelGeometry
from tire_model_ros.wheel.road import load_grid, MAX_MAP_POINTS, Road
from tire_model_ros.wheel.wheel_state import WheelStateAdapter

TIRE = load_preset('default')
R0 = TIRE['geometry.unloaded_radius']
CZ = TIRE['geometry.vertical_stiffness']
GEO = WheelGeometry.from_parameters(TIRE)
LEVEL = (0.0, 0.0, 0.0, 1.0)


def adapter(road=None, frame='world', **kw):
    return WheelStateAdapter(TIRE, GEO, wrench_frame=frame, road=road, **kw)


def pitch(theta):
    """Return the link quaternion of a wheel pitched by theta about world y."""
    return (0.0, math.sin(theta / 2), 0.0, math.cos(theta / 2))


def test_bilinear_is_exact_on_a_bilinear_surface_and_flat_outside():
    x = np.arange(6) * 0.5 + 1.0
    y = np.arange(4) * 0.5 - 2.0
    xx, yy = np.meshgrid(x, y)               # rows along y, columns along x
    road = Road(0.1 + 0.2 * xx - 0.3 * yy + 0.05 * xx * yy, (1.0, -2.0), 0.5, -0.7)
    for px, py in ((1.0, -2.0), (1.3, -1.1), (3.5, -0.5), (2.26, -1.74)):
        h, gx, gy = road.height(px, py)
        assert h == pytest.approx(0.1 + 0.2 * px - 0.3 * py + 0.05 * px * py, abs=1e-12)
        assert gx == pytest.approx(0.2 + 0.05 * py, abs=1e-12)
        assert gy == pytest.approx(-0.3 + 0.05 * px, abs=1e-12)
    for px, py in ((0.99, -1.0), (3.51, -1.0), (2.0, -2.01), (2.0, -0.49)):
        assert road.height(px, py) == (-0.7, 0.0, 0.0)


@pytest.mark.parametrize('frame', ['world', 'wheel'])
def test_a_wheel_over_a_plateau_gets_the_flat_road_load_at_that_height(frame):
    heights = np.zeros((20, 20))
    heights[5:15, 5:15] = 0.3
    on_map = adapter(Road(heights, (-10.0, -10.0), 1.0), frame)
    flat = adapter(None, frame)
    state = ((5.0, 0.4, 0.0), (-0.2, 5.0 / R0 * 0.98, 0.1))
    for z in (R0 - 0.01, R0 - 0.02, R0 + 0.01):
        got = on_map.serve((0.2, -0.3, 0.3 + z), LEVEL, *state)
        want = flat.serve((0.2, -0.3, z), LEVEL, *state)
        assert got.inputs.fz == pytest.approx(want.inputs.fz, rel=1e-12, abs=1e-9)
        assert got.force == pytest.approx(want.force, rel=1e-12, abs=1e-9)
        assert got.torque == pytest.approx(want.torque, rel=1e-12, abs=1e-9)
    # at C_z times the deflection above the plateau
    assert on_map.serve((0.2, -0.3, 0.3 + R0 - 0.01), LEVEL, (0, 0, 0), (0, 0, 0)
                        ).inputs.fz == pytest.approx(CZ * 0.01, rel=1e-9)


def ramp(slope=0.1):
    x = np.arange(40) * 0.5 - 10.0
    return Road(np.tile(slope * x, (30, 1)), (-10.0, -7.0), 0.5)


@pytest.mark.parametrize('theta', [0.0, -math.atan(0.1)])
def test_on_a_ten_percent_ramp_the_normal_force_is_along_the_map_normal(theta):
    n = np.array([-0.1, 0.0, 1.0]) / math.sqrt(1.01)
    a = adapter(ramp())
    for delta in (0.005, 0.02):
        centre = np.array([1.0, 0.5, 0.1]) + n * (R0 - delta)
        w = a.serve(tuple(centre), pitch(theta), (0.0, 0.0, 0.0), (0.0, 0.0, 0.0))
        force = np.array(w.force)
        # at rest the slip forces fade out: what is left is the load, along the normal
        assert np.linalg.norm(np.cross(force, n)) < 1e-9 * np.linalg.norm(force)
        assert force @ n == pytest.approx(CZ * delta, rel=1e-9)
        assert w.inputs.deflection == pytest.approx(delta, rel=1e-9)


def test_on_a_ramp_the_wheel_and_world_frame_wrenches_are_one_wrench():
    n = np.array([-0.1, 0.0, 1.0]) / math.sqrt(1.01)
    centre = tuple(np.array([1.0, 0.5, 0.1]) + n * (R0 - 0.015))
    q = (0.02, -0.03, 0.2, 0.98)
    state = (centre, q, (6.0, 0.3, 0.1), (0.1, 6.0 / R0 * 1.05, 0.0))
    world = adapter(ramp(), 'world').serve(*state)
    wheel = adapter(ramp(), 'wheel').serve(*state)
    m = np.array(quaternion_to_matrix(np.array(q) / np.linalg.norm(q)))
    assert m @ np.array(wheel.force) == pytest.approx(world.force, rel=1e-9, abs=1e-6)
    assert m @ np.array(wheel.torque) == pytest.approx(world.torque, rel=1e-9, abs=1e-6)
    # the driving force lies in the road plane, the load along its normal
    f = np.array(world.force)
    assert f @ n == pytest.approx(world.inputs.fz, rel=1e-9)


def step_loads(enveloping_length):
    res = 0.001
    x = np.arange(-1.0, 1.0 + res / 2, res)
    heights = np.tile(np.where(x >= 0.0, 0.02, 0.0), (3, 1))
    road = Road(heights, (-1.0, -res), res, enveloping_length=enveloping_length)
    a = adapter(road)
    xs = np.arange(-0.3, 0.3, 0.0025)
    return xs, np.array([a.inputs((px, 0.0, R0 - 0.01), LEVEL, (0, 0, 0), (0, 0, 0)).fz
                         for px in xs])


def test_a_step_rises_over_the_contact_length_with_enveloping_and_jumps_without():
    jump = CZ * 0.02
    xs, point = step_loads(0.0)
    assert np.max(np.diff(point)) > 0.3 * jump          # one step of 2.5 mm
    assert point[0] == pytest.approx(CZ * 0.01, rel=1e-9)
    assert point[-1] == pytest.approx(CZ * 0.03, rel=1e-9)
    xs, env = step_loads(0.2)
    assert np.max(np.diff(env)) < 0.1 * jump
    # the 10-90 % rise takes more than half the window (the contact point moves onto the
    # step as the plane tilts, so the rise comes earlier than a centred window's)
    rise = env - CZ * 0.01
    width = xs[np.argmax(rise > 0.9 * jump)] - xs[np.argmax(rise > 0.1 * jump)]
    assert width > 0.5 * 0.2
    # outside the window, the flat road's loads
    assert env[xs < -0.1 - 1e-9] == pytest.approx(CZ * 0.01, rel=1e-6)
    assert env[xs > 0.1 + 1e-9] == pytest.approx(CZ * 0.03, rel=1e-6)
    assert np.all(np.diff(env) > -1e-3 * jump)


def test_the_friction_map_scales_the_road_friction_under_the_wheel():
    mu = np.ones((10, 10))
    mu[:, 5:] = 0.3
    road = Road(None, (-5.0, -5.0), 1.0, friction=mu)
    state = ((8.0, 0.5, 0.0), (0.0, 8.0 / R0 * 0.8, 0.0))     # braking hard, sliding
    low = adapter(road).serve((2.0, 0.0, R0 - 0.02), LEVEL, *state)
    high = adapter(road).serve((-2.0, 0.0, R0 - 0.02), LEVEL, *state)
    assert low.inputs.friction == pytest.approx(0.3, abs=1e-12)
    assert low.force == pytest.approx(adapter(road_friction_scale=0.3).serve(
        (2.0, 0.0, R0 - 0.02), LEVEL, *state).force, rel=1e-12)
    assert high.force == pytest.approx(adapter().serve(
        (-2.0, 0.0, R0 - 0.02), LEVEL, *state).force, rel=1e-12)
    assert abs(low.force[0]) < 0.5 * abs(high.force[0])


@pytest.mark.parametrize(('data', 'reason'), [
    (np.array([[0.0, 1.0], [np.nan, 0.0]]), "element [1, 0] = nan': must be finite"),
    (np.zeros(5), 'must be a 2-D array'),
    (np.zeros((1, 5)), 'at least 2 x 2'),
    (np.full((2, 2), 2e4), 'within +-1e4 m'),
])
def test_a_bad_height_field_is_refused_with_its_reason(data, reason):
    with pytest.raises(ParameterError, match='road.heightfield') as err:
        Road(data, (0.0, 0.0), 1.0)
    assert reason in str(err.value)


def test_a_bad_friction_map_is_refused():
    with pytest.raises(ParameterError, match='road.friction_map.*must be > 0'):
        Road(np.zeros((3, 3)), friction=np.array([[1.0, 0.0, 1.0]] * 3))
    with pytest.raises(ParameterError, match='must have the shape of road.heightfield'):
        Road(np.zeros((3, 3)), friction=np.ones((3, 4)))


def test_a_map_file_over_the_memory_bound_is_refused_from_its_header(tmp_path):
    path = tmp_path / 'huge.npy'
    rows = MAX_MAP_POINTS // 1000 + 1
    with open(path, 'wb') as f:   # the header of a huge array, without its data
        np.lib.format.write_array_header_1_0(
            f, {'descr': '<f8', 'fortran_order': False, 'shape': (rows, 1000)})
    with pytest.raises(ParameterError, match='memory bound'):
        load_grid('road.heightfield', str(path))
    obj = tmp_path / 'objects.npy'
    np.save(obj, np.array([[1, 'a'], [2, 'b']], dtype=object), allow_pickle=True)
    with pytest.raises(ParameterError, match='not objects'):
        load_grid('road.heightfield', str(obj))
    with pytest.raises(ParameterError, match='readable .npy'):
        load_grid('road.heightfield', str(tmp_path / 'missing.npy'))


def test_the_contact_plane_is_the_tangent_plane_at_the_foot_of_the_centre():
    """Its written-out fast path against the two look-ups of the rule, anywhere on a map."""
    rng = np.random.default_rng(7)
    x = np.arange(60) * 0.05
    xx, yy = np.meshgrid(x, x)
    road = Road(0.15 * xx + 0.03 * np.sin(9 * xx) * np.cos(7 * yy), (0.0, 0.0), 0.05)
    for px, py in rng.uniform(-0.2, 3.2, size=(400, 2)):
        z = road.height(px, py)[0] + 0.3
        h, gx, gy = road.height(px, py)
        if gx or gy:
            k = (z - h) / (1 + gx * gx + gy * gy)
            xc, yc = px + k * gx, py + k * gy
            h, gx, gy = road.height(xc, yc)
            h += gx * (px - xc) + gy * (py - yc)
        n = np.array([-gx, -gy, 1.0]) / math.sqrt(1 + gx * gx + gy * gy)
        plane = road.contact_plane((px, py, z))
        assert plane.point == pytest.approx((px, py, h), abs=1e-12)
        assert plane.normal == pytest.approx(tuple(n), abs=1e-12)
        # the foot lies on the plane, straight below the centre along the normal
        foot = np.array([px, py, z]) - ((z - h) * n[2]) * n
        assert (foot - np.array(plane.point)) @ n == pytest.approx(0.0, abs=1e-12)
