"""
Forces you can see: the node's ``~/markers`` (visualization_msgs/MarkerArray).

Per wheel, from its latest served message, three markers in namespace ``W`` (the wheel):

* id 0, ARROW from the contact point along the road's force on the tire, ``marker_scale``
  metres per newton (the arrow's two points: the contact point, and the contact point
  plus ``scale * F``);
* id 1, SPHERE at the contact point, coloured by the friction use ``u``: green (u = 0),
  through yellow, to red (u >= 1), with ``u = sqrt((Fx / Fx_max)^2 + (Fy / Fy_max)^2)``
  of the contact-plane forces against the tire model's friction limits at that load and
  road friction (``TireModel.slip_properties``);
* id 2, TEXT_VIEW_FACING above the contact point: slip ratio, slip angle [deg] and load
  [N] in the node's axis convention.

Stamps: each wheel's markers carry the stamp of its latest served message (message time,
so that a bag or a simulation clock shows them with the states they describe).
Frames: with ``input: state`` the states' world frame (``header.frame_id`` of the
states; the contact point is the wheel centre plus the lever arm, the force is turned
into world axes); with ``input: slips`` the wheel's wrench frame (``frame_id_template``),
whose origin is the contact point. Markers last two periods (``lifetime``), so a wheel
that stops being served fades out. Nothing that is not finite is ever published.
"""

from __future__ import annotations

from collections.abc import Iterable
import math
from typing import Any

from builtin_interfaces.msg import Duration, Time
from geometry_msgs.msg import Point
from visualization_msgs.msg import Marker, MarkerArray

from ..serving.channels import WheelChannel
from ..serving.road_channel import on_road
from ..wheel.road import rotate

ARROW, SPHERE, TEXT = 0, 1, 2


def friction_colour(use: float) -> tuple[float, float, float]:
    """Return (r, g, b) for a friction use: green at 0, yellow at 0.5, red at 1 and over."""
    u = 0.0 if not use > 0.0 else min(use, 1.0)
    return (min(1.0, 2.0 * u), min(1.0, 2.0 * (1.0 - u)), 0.0)


def world_view(inputs: Any, position: Any, wrench: Any, frame: str
               ) -> tuple[tuple[float, float, float], tuple[float, float, float],
                          tuple[float, float, float]]:
    """
    Return the contact point, the force and the contact-plane force of a served state.

    The point and the force are in world axes, the third is ``(Fx, Fy, Fz)`` in the ISO
    contact axes. ``inputs`` are the adapter's (:class:`..wheel.wheel_state.ModelInputs`),
    ``position`` the wheel centre, ``wrench`` the served one in ``frame`` (wheel or world).
    """
    q = inputs.road_rotation
    r = inputs.rotation                    # road (or world) <- link
    f = tuple(wrench[:3])
    if frame == 'wheel':
        f = rotate(r, f)                   # to road axes
        if q is not None:
            f = rotate(q, f)
    lever = inputs.lever_arm if q is None else rotate(q, inputs.lever_arm)
    point = (position[0] + lever[0], position[1] + lever[1], position[2] + lever[2])
    # the contact axes (road axes, or world without a road rotation)
    f_road = f if q is None else _transpose_rotate(q, f)
    cx, cy = inputs.heading
    contact = (cx * f_road[0] + cy * f_road[1], cx * f_road[1] - cy * f_road[0], f_road[2])
    return point, f, contact  # type: ignore[return-value]


def _transpose_rotate(m: Any, v: Any) -> tuple[float, float, float]:
    return (m[0] * v[0] + m[3] * v[1] + m[6] * v[2], m[1] * v[0] + m[4] * v[1] + m[7] * v[2],
            m[2] * v[0] + m[5] * v[1] + m[8] * v[2])


def friction_use(config: Any, fx: float, fy: float, fz: float, friction: float = 1.0
                 ) -> float:
    """Return the friction use of contact forces against the model's limits (0 airborne)."""
    if not fz > 0.0:
        return 0.0
    params = config.params
    props = params.model.slip_properties(params.coefficients, fz,
                                         config.road_friction_scale * friction,
                                         config.pressure or None, None,
                                         config.temperature or None)
    lx, ly = props.longitudinal_friction, props.lateral_friction
    if not (lx > 0.0 and ly > 0.0):
        return 0.0
    return math.sqrt((fx / lx) ** 2 + (fy / ly) ** 2)


def wheel_markers(ch: WheelChannel, config: Any, frame_id: str, scale: float,
                  lifetime: float, convention: str) -> list[Marker]:
    """Return the three markers of one wheel, or none if it has no finite served wrench."""
    served = ch.last_served
    if served is None:
        return []
    position, wrench, stamp_ns = served
    sec, nanosec = divmod(stamp_ns, 1_000_000_000)
    stamp = Time(sec=int(sec), nanosec=int(nanosec))
    if position is None:                   # slips: at the contact point, the wheel frame
        kappa, alpha, load = ch.last_slips
        point, force = (0.0, 0.0, 0.0), tuple(wrench[:3])
        contact = (force[0], force[1], load)
        friction = 1.0
    else:
        i = ch.last_inputs
        point, force, contact = world_view(i, position, wrench, config.wrench_frame)
        kappa, alpha, load, friction = i.kappa, i.alpha, i.fz, i.friction
    values = (*point, *force, kappa, alpha, load)
    if not all(math.isfinite(v) for v in values):
        return []
    use = friction_use(config, contact[0], contact[1], contact[2], friction)
    life = Duration(sec=int(lifetime), nanosec=int((lifetime % 1.0) * 1e9))

    def marker(mid: int, kind: int) -> Marker:
        m = Marker()
        m.header.frame_id = frame_id
        m.header.stamp = stamp
        m.ns, m.id, m.type, m.action = ch.name, mid, kind, Marker.ADD
        m.pose.orientation.w = 1.0
        m.lifetime = life
        m.color.a = 1.0
        return m

    arrow = marker(ARROW, Marker.ARROW)
    tip = tuple(p + scale * f for p, f in zip(point, force))
    arrow.points = [Point(x=point[0], y=point[1], z=point[2]),
                    Point(x=tip[0], y=tip[1], z=tip[2])]
    arrow.scale.x, arrow.scale.y, arrow.scale.z = 0.02, 0.04, 0.06   # shaft, head [m]
    arrow.color.r, arrow.color.g, arrow.color.b = 0.2, 0.4, 1.0
    sphere = marker(SPHERE, Marker.SPHERE)
    sphere.pose.position = Point(x=point[0], y=point[1], z=point[2])
    sphere.scale.x = sphere.scale.y = sphere.scale.z = 0.08
    sphere.color.r, sphere.color.g, sphere.color.b = friction_colour(use)
    text = marker(TEXT, Marker.TEXT_VIEW_FACING)
    text.pose.position = Point(x=point[0], y=point[1], z=point[2] + 0.15)
    text.scale.z = 0.08
    text.color.r = text.color.g = text.color.b = 1.0
    text.text = (f'{ch.name}: kappa {kappa:.3f}, alpha {math.degrees(alpha):.2f} deg, '
                 f'Fz {load:.0f} N, mu use {use:.2f}')
    return [arrow, sphere, text]


def marker_array(channels: Iterable[WheelChannel], config: Any, frames: dict[str, str],
                 scale: float, lifetime: float) -> MarkerArray:
    """Return the MarkerArray of every wheel; ``frames``: wheel -> the frame id to use."""
    msg = MarkerArray()
    for ch in channels:
        msg.markers.extend(wheel_markers(ch, config, frames[ch.name], scale, lifetime,
                                         config.convention))
    return msg


class MarkerPublisher:
    """
    The node's ``~/markers``: a publisher and a steady-clock timer at ``marker_rate``.

    ``frames`` holds, per wheel, the frame of its markers: the states' ``frame_id`` as
    they arrive (``input: state``), or the wheel's wrench frame (``input: slips``).
    """

    def __init__(self, node: Any, service: Any) -> None:
        self.node, self.service = node, service
        self.pub = node.create_publisher(MarkerArray, '~/markers', 10)
        self.frames: dict[str, str] = {}
        self.timer = None
        self.rate = 0.0
        self.restart(service.settings['marker_rate'])

    def restart(self, rate: float) -> None:
        """Run the timer at ``rate`` [Hz] (0: stop it)."""
        if self.timer is not None:
            self.node.destroy_timer(self.timer)
            self.timer = None
        self.rate = float(rate)
        if self.rate > 0.0:
            from rclpy.clock import Clock, ClockType
            self.timer = self.node.create_timer(1.0 / self.rate, self.publish,
                                                clock=Clock(clock_type=ClockType.STEADY_TIME))

    def publish(self) -> None:
        """Publish the markers of every wheel that has been served."""
        service = self.service
        state = service.config.input_mode == 'state'
        frames = {ch.name: (self.frames.get(ch.name, '') if state else ch.frame_id)
                  for ch in service.channels.values()}
        msg = marker_array(service.channels.values(), service.config, frames,
                           service.settings['marker_scale'], 2.0 / self.rate)
        if msg.markers:
            self.pub.publish(msg)


def road_callback(ch: WheelChannel) -> Any:
    """Return the ``W/road`` (geometry_msgs/PoseStamped) callback of one wheel."""
    def callback(msg: Any) -> None:
        p, q = msg.pose.position, msg.pose.orientation
        on_road(ch, msg.header.stamp.sec * 1_000_000_000 + msg.header.stamp.nanosec,
                (p.x, p.y, p.z), (q.x, q.y, q.z, q.w))

    return callback
