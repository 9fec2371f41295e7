"""The node's ~/markers over DDS: one arrow per wheel from the contact point along the force."""

import math

import numpy as np
import pytest
from test_node_state import S, start, values

pytestmark = pytest.mark.ros
rclpy = pytest.importorskip('rclpy')


def test_markers_show_each_wheels_force_at_its_contact_point(ros, tmp_path):
    from tire_model_ros import load_preset
    from visualization_msgs.msg import Marker, MarkerArray
    tire = load_preset('default')
    r0, cz = tire['geometry.unloaded_radius'], tire['geometry.vertical_stiffness']
    x = np.arange(40) * 0.5 - 10.0
    ramp = tmp_path / 'ramp.npy'
    np.save(ramp, np.tile(0.1 * x, (30, 1)))               # a 10 % ramp up x
    name = 'marker_node'
    scale = 2e-4
    proc, drv = start(ros, tmp_path, name, ['fl', 'fr'], wrench_frame='world',
                      marker_rate=20.0, marker_scale=scale,
                      road={'heightfield': str(ramp), 'heightfield_origin': [-10.0, -7.0],
                            'heightfield_resolution': 0.5})
    arrays = []
    drv.node.create_subscription(MarkerArray, f'/{name}/{name}/markers', arrays.append, 10)
    try:
        n = np.array([-0.1, 0.0, 1.0]) / math.sqrt(1.01)
        centres = {'fl': np.array([1.0, 0.8, 0.1]), 'fr': np.array([1.0, -0.8, 0.1])}
        want = {}
        for k, wheel in enumerate(('fl', 'fr')):
            contact = centres[wheel]
            centre = contact + n * (r0 - 0.012)    # moving up the ramp, along it
            drv.send(wheel, 10 * S, tuple(centre), (0.0, 0.0, 0.0, 1.0),
                     (12.0, 0.2 * (k - 0.5), 1.2), (0.0, 12.0 / r0 * 0.97, 0.0), frame='odom')
            msg = drv.wrench_at(wheel, 10 * S)
            assert msg is not None, proc.output()
            want[wheel] = (contact, values(msg)[:3])
            assert want[wheel][1] @ n == pytest.approx(cz * 0.012, rel=1e-6)

        def complete():
            return any(len([m for m in a.markers if m.type == Marker.ARROW]) == 2
                       for a in arrays)
        assert drv.spin_until(complete, 20.0), proc.output()
        array = next(a for a in arrays
                     if len([m for m in a.markers if m.type == Marker.ARROW]) == 2)
        arrows = {m.ns: m for m in array.markers if m.type == Marker.ARROW}
        assert sorted(arrows) == ['fl', 'fr']
        for wheel, m in arrows.items():
            contact, force = want[wheel]
            assert m.header.frame_id == 'odom'           # the states' world frame
            tail = np.array([m.points[0].x, m.points[0].y, m.points[0].z])
            tip = np.array([m.points[1].x, m.points[1].y, m.points[1].z])
            assert np.all(np.isfinite(tail)) and np.all(np.isfinite(tip))
            np.testing.assert_allclose(tail, contact, atol=1e-9)
            np.testing.assert_allclose(tip - tail, scale * force, rtol=1e-9, atol=1e-9)
        spheres = [m for m in array.markers if m.type == Marker.SPHERE]
        texts = [m for m in array.markers if m.type == Marker.TEXT_VIEW_FACING]
        assert len(spheres) == 2 and len(texts) == 2
        assert all('Fz' in t.text and 'kappa' in t.text for t in texts)
        # friction use of a braking wheel (3 % slip): coloured between green and red
        assert all(0.0 < s.color.r <= 1.0 and 0.0 <= s.color.g <= 1.0 for s in spheres)
    finally:
        assert proc.stop() == 0, proc.output()


def test_slips_markers_sit_at_the_wheel_frame_origin_along_the_wrench(ros, tmp_path):
    from fixtures.ros_harness import Driver, NodeProcess, write_params
    from visualization_msgs.msg import Marker, MarkerArray
    name = 'slip_markers'
    wheels = ['front_left', 'rear_right']
    proc = NodeProcess(write_params(tmp_path / f'{name}.yaml', name, name, wheels=wheels,
                                    marker_rate=20.0,
                                    qos={'input': {'reliability': 'reliable'}}),
                       name, namespace=name)
    drv = Driver(*ros, wheels, namespace=name)
    arrays = []
    drv.node.create_subscription(MarkerArray, f'/{name}/{name}/markers', arrays.append, 10)
    try:
        drv.wait_matched()
        forces = {}
        for k, wheel in enumerate(wheels):
            drv.set_load(wheel, 5 * S, 4000.0 + 500.0 * k)
            drv.send_kinematics(wheel, 5 * S + 1, -0.04, 0.03 * (k + 1), 0.0)
            msg = drv.wrench_at(wheel, 5 * S + 1)
            assert msg is not None, proc.output()
            f = msg.wrench.force
            forces[wheel] = (msg.header.frame_id, np.array([f.x, f.y, f.z]))

        def arrows():   # both wheels' markers of the kinematics sent last (stamp 5 s + 1 ns)
            for a in reversed(arrays):
                found = {m.ns: m for m in a.markers if m.type == Marker.ARROW
                         and (m.header.stamp.sec, m.header.stamp.nanosec) == (5, 1)}
                if len(found) == 2:
                    return found
            return None
        assert drv.spin_until(lambda: arrows() is not None, 20.0), proc.output()
        for wheel, m in arrows().items():
            frame, force = forces[wheel]
            assert m.header.frame_id == frame == f'{name}/{wheel}_tire'   # the wheel frame
            assert (m.header.stamp.sec, m.header.stamp.nanosec) == (5, 1)
            tail = np.array([m.points[0].x, m.points[0].y, m.points[0].z])
            tip = np.array([m.points[1].x, m.points[1].y, m.points[1].z])
            np.testing.assert_allclose(tail, 0.0, atol=0.0)   # the contact point: the origin
            np.testing.assert_allclose(tip, 1e-4 * force, rtol=1e-9, atol=1e-12)
    finally:
        assert proc.stop() == 0, proc.output()
