"""
The tire nodes' ``~/markers`` into the demo's bag, so that Foxglove or RViz shows the forces.

``mujoco_sim_node`` (over DDS) subscribes to each topic of its ``markers`` parameter and
keeps every MarkerArray as it came (serialized), logged at its markers' stamp (the stamp
of the states they describe, simulation time), for :func:`bag_rows`.
"""

from __future__ import annotations

from typing import Any

#: the message type of the markers
MARKER_ARRAY = 'visualization_msgs/msg/MarkerArray'


def record_markers(node: Any, topics: str, log: list[tuple[int, str, bytes]]) -> list[Any]:
    """
    Subscribe to each of the comma-separated ``topics``; append ``(stamp, topic, raw)``.

    Returns the subscriptions. A MarkerArray without markers is not kept.
    """
    from rclpy.serialization import deserialize_message
    from visualization_msgs.msg import MarkerArray

    subs = []
    for topic in (t.strip() for t in topics.split(',')):
        if not topic:
            continue

        def keep(raw: bytes, topic: str = topic) -> None:
            msg = deserialize_message(raw, MarkerArray)
            if msg.markers:
                stamp = max(m.header.stamp.sec * 1_000_000_000 + m.header.stamp.nanosec
                            for m in msg.markers)
                log.append((stamp, topic, bytes(raw)))

        subs.append(node.create_subscription(MarkerArray, topic, keep, 100, raw=True))
    return subs


def bag_rows(log: list[tuple[int, str, bytes]]) -> list[tuple[int, str, str, bytes]]:
    """Return the recorded markers as bag rows ``(log_time_ns, topic, type, raw)``."""
    return [(t, topic, MARKER_ARRAY, raw) for t, topic, raw in log]


def read_markers(bag: str) -> list[tuple[int, Any]]:
    """Return ``(log_time_ns, MarkerArray)`` of every MarkerArray in a bag (rosbags types)."""
    from ..io.bags import read_messages, typestore
    store = typestore()
    return [(t, store.deserialize_cdr(raw, MARKER_ARRAY))
            for _, msgtype, t, raw in read_messages(bag) if msgtype == MARKER_ARRAY]


def render_markers(bag: str, png: str, at: float | None = None) -> float:
    """
    Draw a bag's force markers at one instant, as RViz shows them, into ``png``.

    ``at`` [s] of message time (None: the instant of the largest force in the bag). Two
    views: from the side (x, z) and from above (x, y): per wheel the arrow from the
    contact point along the force, the contact point coloured by its friction use, and
    the text. Returns the instant drawn [s]. Needs matplotlib.
    """
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt

    arrays = read_markers(bag)
    if not arrays:
        raise ValueError(f'{bag}: no {MARKER_ARRAY} messages')
    latest: dict[tuple[str, str], tuple[int, Any]] = {}
    if at is None:
        def size(m: Any) -> float:
            (a, b) = m.points[:2]
            return (b.x - a.x) ** 2 + (b.y - a.y) ** 2 + (b.z - a.z) ** 2
        arrows = [(size(m), t) for t, arr in arrays for m in arr.markers if m.type == 0]
        at_ns = max(arrows)[1]
    else:
        at_ns = int(at * 1e9)
    for t, arr in arrays:          # the markers in force at the instant: the latest of each
        if t > at_ns:
            break
        for m in arr.markers:
            latest[(m.ns, str(m.id))] = (t, m)
    fig, (side, top) = plt.subplots(1, 2, figsize=(12, 5))
    for _, (_, m) in sorted(latest.items()):
        if m.type == 0:
            a, b = m.points[:2]
            for ax, (u0, v0, u1, v1) in ((side, (a.x, a.z, b.x, b.z)),
                                         (top, (a.x, a.y, b.x, b.y))):
                ax.annotate('', (u1, v1), (u0, v0),
                            arrowprops={'arrowstyle': '->', 'color': (0.2, 0.4, 1.0),
                                        'lw': 2})
                ax.plot((u0, u1), (v0, v1), alpha=0.0)     # the arrow inside the limits
        elif m.type == 2:
            p, c = m.pose.position, (m.color.r, m.color.g, m.color.b)
            side.plot(p.x, p.z, 'o', color=c, markersize=9, markeredgecolor='k')
            top.plot(p.x, p.y, 'o', color=c, markersize=9, markeredgecolor='k')
        elif m.type == 9:
            p = m.pose.position
            top.text(p.x, p.y + 0.1, m.text, fontsize=6)
    for ax, label in ((side, 'z [m]'), (top, 'y [m]')):
        ax.set_xlabel('x [m]')
        ax.set_ylabel(label)
        ax.set_aspect('equal', adjustable='datalim')
        ax.grid(True, alpha=0.3)
    frame = next(iter(latest.values()))[1].header.frame_id
    side.set_title(f'from the side (frame {frame})')
    top.set_title('from above: arrow = force, dot = contact point (green..red: friction use)')
    fig.suptitle(f'{bag}: ~/markers at t = {at_ns * 1e-9:.3f} s', fontsize=10)
    fig.tight_layout()
    fig.savefig(png, dpi=110)
    plt.close(fig)
    return at_ns * 1e-9


def main(argv: list[str] | None = None) -> int:
    """``python -m tire_model_ros.demo.marker_record BAG PNG [SECONDS]``: draw the markers."""
    import sys
    args = sys.argv[1:] if argv is None else argv
    if not 2 <= len(args) <= 3 or args[0] in ('-h', '--help'):
        print('usage: python -m tire_model_ros.demo.marker_record BAG PNG [SECONDS]\n\n'
              "Draw a demo bag's force markers (~/markers) at one instant (default: the "
              'largest force) into PNG.')
        return 0 if args and args[0] in ('-h', '--help') else 2
    t = render_markers(args[0], args[1], float(args[2]) if len(args) == 3 else None)
    print(f'{args[1]}: the markers at t = {t:.3f} s')
    return 0


if __name__ == '__main__':
    raise SystemExit(main())
