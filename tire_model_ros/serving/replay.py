"""
Offline bag replay: what tire_force_node would publish, message for message, no DDS.

The rules are the node's (:mod:`.wheel_service`), applied to a whole bag at
once. Messages are taken in the bag's order, which is the order a recording received them.
For each kinematics message the latest valid load of its wheel received before it is
found by a binary search. Non-finite kinematics are rejected, a missing or stale load
(stamp difference above ``max_load_age``) gives no wrench, and the remaining messages are
evaluated by the core model in one batch per side. Each wrench carries the stamp of the
kinematics message it answers and is logged at that message's log time.

A node configured with ``input: state`` reads wheel states (``W/state``, and ``W/load``
with ``load_source: topic``): :func:`replay_states` runs the node's own per-message code
(:meth:`.wheel_service.WheelService.on_state`, the same calls in the same order), so its
wrenches and counts are the node's; each wrench carries its state's stamp and frame id.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
import sys
from typing import Any

import numpy as np

from .assembly import build_service
from .node_parameters import DEFAULT_NODE_NAME
from .wheel_service import WheelService
from ..core import conventions
from ..core.evaluation import evaluate
from ..io.bags import BagError, BagWriter, read_messages, VECTOR3_STAMPED, WRENCH_STAMPED
from ..io.cdr import (
    decode_lenient,
    encode_stamped,
    ODOMETRY,
    read_odometry,
    read_stamped,
)


@dataclass
class WheelInputs:
    """One wheel's input messages, in bag order (``*_seq``: position in the whole bag)."""

    kin_seq: np.ndarray
    kin_log: np.ndarray
    kin_stamp: np.ndarray
    kin: np.ndarray          #: (n, 3) kappa, alpha, gamma as the messages give them
    load_seq: np.ndarray
    load_stamp: np.ndarray
    load: np.ndarray         #: force.z


@dataclass
class ReplayResult:
    """What a replay produced: per-wheel outputs and counts like the node's diagnostics."""

    topics: dict[str, str]                    #: wheel -> output topic
    log_ns: dict[str, np.ndarray]             #: wheel -> log times of the wrenches
    stamp_ns: dict[str, np.ndarray]           #: wheel -> header stamps
    wrench: dict[str, np.ndarray]             #: wheel -> (n, 6) force and torque
    frame_id: dict[str, str | list[str]]      #: wheel -> frame id (or one a wrench)
    counts: dict[str, dict[str, int]]         #: wheel -> counter -> value
    messages_in: int = 0


def topic(namespace: str, wheel: str, leaf: str) -> str:
    """Resolve ``wheel/leaf`` in ``namespace`` to an absolute topic, as the node does."""
    ns = namespace.strip('/')
    return f'/{ns}/{wheel}/{leaf}' if ns else f'/{wheel}/{leaf}'


def read_inputs(path: str | Path, service: WheelService, namespace: str = '',
                progress: bool | None = None) -> tuple[dict[str, WheelInputs], int]:
    """Read every wheel's kinematics and load messages of a bag."""
    wanted = {}
    for w in service.channels:
        wanted[topic(namespace, w, 'kinematics')] = VECTOR3_STAMPED
        wanted[topic(namespace, w, 'load')] = WRENCH_STAMPED
    show = sys.stderr.isatty() if progress is None else progress
    groups: dict[str, tuple[list[int], list[int], list[bytes]]] = {
        t: ([], [], []) for t in wanted}
    count = 0
    for name, msgtype, log_ns, raw in read_messages(path, list(wanted)):
        seqs, logs, raws = groups[name]
        seqs.append(count)
        logs.append(log_ns)
        raws.append(raw)
        count += 1
        if msgtype != wanted[name]:
            raise BagError(f'{path}: topic {name} has type {msgtype}, expected '
                           f'{wanted[name]}')
        if show and count % 100000 == 0:
            print(f'\r  read {count} input messages', end='', file=sys.stderr, flush=True)
    if show and count >= 100000:
        print(f'\r  read {count} input messages', file=sys.stderr)
    if not any(groups[t][0] for t in wanted):
        raise BagError(f'{path}: none of the topics {sorted(wanted)} is in the bag')
    inputs = {}
    for w in service.channels:
        kseq, klog, kraw = groups[topic(namespace, w, 'kinematics')]
        lseq, _, lraw = groups[topic(namespace, w, 'load')]
        # bytes that are no message: rejected, as the node rejects them
        kstamp, kin, _ = decode_lenient(kraw, 3)
        lstamp, wrench, _ = decode_lenient(lraw, 6)
        inputs[w] = WheelInputs(np.array(kseq, dtype=np.int64), np.array(klog, dtype=np.int64),
                                kstamp, kin, np.array(lseq, dtype=np.int64), lstamp,
                                wrench[:, 2].copy())
    return inputs, count


def replay_inputs(service: WheelService, inputs: dict[str, WheelInputs],
                  namespace: str = '') -> ReplayResult:
    """Apply the node's rules to read inputs and evaluate the model in one batch."""
    cfg = service.config
    limit = cfg.max_load_age_ns
    res = ReplayResult({}, {}, {}, {}, {}, {})
    parts = []
    for w, ch in service.channels.items():
        inp = inputs[w]
        kin, kseq, kstamp, load = inp.kin, inp.kin_seq, inp.kin_stamp, inp.load
        valid = np.isfinite(load)
        lseq, lstamp, lval = inp.load_seq[valid], inp.load_stamp[valid], load[valid]
        finite = np.isfinite(kin).all(axis=1)
        j = np.searchsorted(lseq, kseq) - 1  # latest valid load received before
        has_load = j >= 0
        jj = np.where(has_load, j, 0)
        age = kstamp - (lstamp[jj] if lval.size else 0)
        stale = (has_load & ((age > limit) | (age < -limit)) if limit
                 else np.zeros_like(has_load))
        served = finite & has_load & ~stale
        counts = {'kinematics_in': len(kseq), 'loads_in': len(load),
                  'rejected': int((~finite).sum() + (~valid).sum()),
                  'no_load': int((finite & ~has_load).sum()),
                  'stale': int((finite & stale).sum()), 'wrenches_out': int(served.sum())}
        idx = np.nonzero(served)[0]
        loads = lval[jj[idx]] if lval.size else np.zeros(0)
        used = kin[idx].copy()
        used[:, 2] += cfg.conicity_gamma[ch.side]   # the side's conicity, as the node
        parts.append((w, ch, idx, used, loads, inp.kin_log[idx], kstamp[idx], counts))
    # one batch for all wheels
    k_all = np.concatenate([p[3][:, 0] for p in parts]) if parts else np.zeros(0)
    a_all = np.concatenate([p[3][:, 1] for p in parts]) if parts else np.zeros(0)
    g_all = np.concatenate([p[3][:, 2] for p in parts]) if parts else np.zeros(0)
    f_all = np.concatenate([p[4] for p in parts]) if parts else np.zeros(0)
    k_s, a_s, g_s = conventions.slips_to_sae(cfg.convention, k_all, a_all, g_all)
    # one batch per side: the tire mounted on it (the node's ServiceConfig.mounted)
    row_side = np.repeat(np.array([p[1].side for p in parts], dtype=object),
                         [len(p[2]) for p in parts])
    sae = np.zeros((6, f_all.size))
    clamped = np.zeros(f_all.size, dtype=bool)
    for side in set(row_side.tolist()):
        rows = row_side == side
        out = evaluate(cfg.mounted[side], k_s[rows], a_s[rows], g_s[rows], f_all[rows],
                       road_friction_scale=cfg.road_friction_scale,
                       pressure=cfg.pressure or None, temperature=cfg.temperature or None)
        sae[:, rows] = (out.fx, out.fy, out.fz, out.mx, out.my, out.mz)
        clamped[rows] = out.clamped
    force, torque = conventions.wrench_from_sae(cfg.convention, *sae)
    table = np.column_stack([*force, *torque]) if f_all.size else np.zeros((0, 6))
    lo = 0
    for w, ch, idx, _, loads, logs, stamps, counts in parts:
        hi = lo + len(idx)
        counts['clamped'] = int(clamped[lo:hi].sum()) if hi > lo else 0
        counts['airborne'] = int((loads <= 0).sum())
        res.topics[w] = topic(namespace, w, 'wrench')
        res.log_ns[w], res.stamp_ns[w], res.wrench[w] = logs, stamps, table[lo:hi]
        res.frame_id[w] = ch.frame_id
        res.counts[w] = counts
        lo = hi
    return res


def replay_states(path: str | Path, service: WheelService, namespace: str = ''
                  ) -> ReplayResult:
    """
    Replay the wheel states (and loads) of a bag through the node's per-message code.

    Messages are taken in bag order; each state goes through
    :meth:`.wheel_service.WheelService.on_state` and each load through ``on_load``, as the
    node's callbacks do, and the counts are the node's counters.
    """
    wanted: dict[str, tuple[str, str]] = {}
    for w in service.channels:
        wanted[topic(namespace, w, 'state')] = (w, ODOMETRY)
        if service.config.load_from_topic:
            wanted[topic(namespace, w, 'load')] = (w, WRENCH_STAMPED)
    out: dict[str, tuple[list[int], list[int], list[tuple[float, ...]], list[str]]] = {
        w: ([], [], [], []) for w in service.channels}
    count = 0
    for name, msgtype, log_ns, raw in read_messages(path, list(wanted)):
        w, expected = wanted[name]
        if msgtype != expected:
            raise BagError(f'{path}: topic {name} has type {msgtype}, expected {expected}')
        count += 1
        ch = service.channels[w]
        data = bytes(raw)
        if expected == WRENCH_STAMPED:
            got = read_stamped(data, 6)
            if got is None:
                service.on_undecodable(ch, 'load', f'{len(data)} bytes are not a plain-CDR '
                                       'WrenchStamped')
            else:
                service.on_load(ch, got[0] * 1_000_000_000 + got[1], got[2][2])
            continue
        m = read_odometry(data)
        if m is None:
            service.on_undecodable(ch, 'state', f'{len(data)} bytes are not a plain-CDR '
                                   'nav_msgs/Odometry')
            continue
        stamp = m.sec * 1_000_000_000 + m.nanosec
        frame = service.state_frame_id(ch, m.frame_id, m.child_frame_id, stamp)
        if frame is None:   # an over-long frame id: refused, as the node does
            continue
        _, wrench = service.on_state(ch, stamp, m.position, m.orientation, m.linear,
                                     m.angular)
        if wrench is not None:
            logs, stamps, rows, frames = out[w]
            logs.append(log_ns)
            stamps.append(stamp)
            rows.append(wrench)
            frames.append(frame)
    if count == 0:
        raise BagError(f'{path}: none of the topics {sorted(wanted)} is in the bag')
    res = ReplayResult({}, {}, {}, {}, {}, {}, count)
    for w, ch in service.channels.items():
        logs, stamps, rows, frames = out[w]
        res.topics[w] = topic(namespace, w, 'wrench')
        res.log_ns[w] = np.array(logs, dtype=np.int64)
        res.stamp_ns[w] = np.array(stamps, dtype=np.int64)
        res.wrench[w] = np.array(rows, dtype=float).reshape(len(rows), 6)
        res.frame_id[w] = frames
        res.counts[w] = dict(ch.totals)
    return res


def _encode(stamps: np.ndarray, frame_id: str | list[str], wrench: np.ndarray) -> list[bytes]:
    """Encode a wheel's wrenches: one frame id, or one a wrench (runs encoded together)."""
    if isinstance(frame_id, str):
        return encode_stamped(stamps, frame_id, wrench)
    raws: list[bytes] = []
    lo = 0
    while lo < len(frame_id):
        hi = lo
        while hi < len(frame_id) and frame_id[hi] == frame_id[lo]:
            hi += 1
        raws += encode_stamped(stamps[lo:hi], frame_id[lo], wrench[lo:hi])
        lo = hi
    return raws


def write_result(result: ReplayResult, out_path: str | Path, storage: str = 'mcap') -> int:
    """Write the wrenches to a new bag in log-time order; returns the number written."""
    rows = []
    for w in result.topics:
        raws = _encode(result.stamp_ns[w], result.frame_id[w], result.wrench[w])
        rows += [(int(t), i, w, raw) for i, (t, raw) in enumerate(zip(result.log_ns[w], raws))]
    rows.sort(key=lambda r: (r[0], r[2], r[1]))
    with BagWriter(out_path, storage) as writer:
        for w in result.topics:  # every wheel's topic exists, even with no wrench
            writer.ensure(result.topics[w], WRENCH_STAMPED)
        writer.write_many([(t, result.topics[w], WRENCH_STAMPED, raw) for t, _, w, raw in rows])
    return len(rows)


def replay(in_path: str | Path, out_path: str | Path, values: dict[str, Any] | None = None,
           node_name: str = DEFAULT_NODE_NAME, namespace: str = '', storage: str = 'mcap',
           progress: bool | None = None) -> ReplayResult:
    """Replay a bag offline with the node configured by ``values`` (a params file's)."""
    service = build_service(values or {}, node_name, namespace)
    if service.config.input_mode == 'state':
        result = replay_states(in_path, service, namespace)
    else:
        inputs, count = read_inputs(in_path, service, namespace, progress)
        result = replay_inputs(service, inputs, namespace)
        result.messages_in = count
    write_result(result, out_path, storage)
    return result
