"""
Replay of damaged bags and of bags a live node would serve in part (issue 14, items 6, 11).

A corrupted byte of an mcap file gives either the replay of the intact file or an error
that names the file: never a silently different replay. A wheel the bag has nothing
usable for (no topic, every input rejected, payloads that are no message) is reported,
and every other wheel is served as the node would serve it; big-endian CDR is served.
Messages are built with rosbags' own serializer (not the package's codec) and expected
wrenches come from the core model.
"""

from pathlib import Path
import random
import shutil
import struct
import subprocess
import sys

from conftest import ROOT
import pytest
from tire_model_ros import evaluate, load_preset
from tire_model_ros.io.bags import (
    bag_topics,
    BagError,
    BagWriter,
    typestore,
    VECTOR3_STAMPED,
    WRENCH_STAMPED,
)
from tire_model_ros.serving.assembly import build_service
from tire_model_ros.serving.replay import read_inputs, replay, replay_inputs

DATA = ROOT / 'test' / 'data'
S = 1_000_000_000


def _result(path):
    service = build_service({})
    inputs, _ = read_inputs(path, service, progress=False)
    res = replay_inputs(service, inputs)
    return {w: (res.stamp_ns[w].tolist(), res.wrench[w].tolist(), res.counts[w])
            for w in res.topics}


def test_random_byte_corruptions_give_the_intact_replay_or_name_the_file(tmp_path):
    source = DATA / 'bad_data.input'
    want = _result(source)
    (mcap,) = source.glob('*.mcap')
    data = mcap.read_bytes()
    rng = random.Random(14)
    outcomes = {'error': 0, 'same': 0}
    for i in range(40):
        bag = tmp_path / f'bag{i}'
        shutil.copytree(source, bag)
        damaged = bytearray(data)
        at = rng.randrange(len(damaged))
        damaged[at] ^= 1 << rng.randrange(8)
        (bag / mcap.name).write_bytes(bytes(damaged))
        try:
            got = _result(bag)
        except BagError as exc:
            outcomes['error'] += 1
            text = str(exc)
            assert str(bag) in text, text
            assert '\n' not in text
            if 'checksum' in text:
                assert 'byte' in text, text   # where the damage is
            continue
        assert got == want, f'byte {at} of {mcap.name} changed the replay without an error'
        outcomes['same'] += 1
    assert outcomes['error'] >= 30, outcomes   # nearly every byte is covered by a CRC


def test_a_truncated_mcap_names_the_file(tmp_path):
    bag = tmp_path / 'bag'
    shutil.copytree(DATA / 'step_steer.input', bag)
    (mcap,) = bag.glob('*.mcap')
    mcap.write_bytes(mcap.read_bytes()[:-100])
    with pytest.raises(BagError, match=str(mcap)):
        _result(bag)


# -- issue 14, item 11 -----------------------------------------------------------------------
def _serialize(typename, stamp_ns, frame, values, little_endian=True):
    ts = typestore()
    T = ts.types
    sec, nsec = divmod(stamp_ns, S)
    header = T['std_msgs/msg/Header'](stamp=T['builtin_interfaces/msg/Time'](
        sec=sec, nanosec=nsec), frame_id=frame)
    v3 = T['geometry_msgs/msg/Vector3']
    if typename == VECTOR3_STAMPED:
        msg = T[typename](header=header, vector=v3(*values))
    else:
        msg = T[typename](header=header, wrench=T['geometry_msgs/msg/Wrench'](
            force=v3(0.0, 0.0, values), torque=v3(0.0, 0.0, 0.0)))
    return bytes(ts.serialize_cdr(msg, typename, little_endian=little_endian))


def _huge_length(raw):
    """Set the frame_id's length (after encapsulation, sec and nanosec) to 2^32 - 1."""
    return raw[:12] + struct.pack('<I', 0xFFFFFFFF) + raw[16:]


def _write_bag(path, wheels):
    """Write a bag; ``wheels`` maps a wheel to its (kinematics, loads) raw messages."""
    rows = []
    log = 1
    for wheel, (kins, loads) in wheels.items():
        for raw in loads:
            rows.append((log, f'/{wheel}/load', WRENCH_STAMPED, raw))
            log += 1
        for raw in kins:
            rows.append((log, f'/{wheel}/kinematics', VECTOR3_STAMPED, raw))
            log += 1
    rows.sort(key=lambda r: r[0])
    with BagWriter(path) as writer:
        writer.write_many(rows)


SLIPS = [(0.0, 0.02, 0.0), (-0.05, 0.01, 0.01), (0.1, -0.04, 0.0)]


def _good(wheel_stamp, little_endian=True):
    kins = [_serialize(VECTOR3_STAMPED, wheel_stamp + i + 1, 'k', s, little_endian)
            for i, s in enumerate(SLIPS)]
    loads = [_serialize(WRENCH_STAMPED, wheel_stamp, 'l', 4000.0, little_endian)]
    return kins, loads


def _iso(tire, kappa, alpha, gamma, fz):
    out = evaluate(tire, -kappa, -alpha, gamma, fz)   # ISO slips to SAE
    # SAE to ISO: y and z flip; out.fz is the load, which pushes the tire up (+z in ISO)
    return [out.fx, -out.fy, out.fz, out.mx, -out.my, -out.mz]


@pytest.mark.parametrize('empty', ['absent', 'all_nan', 'garbage', 'huge_length',
                                   'truncated', 'no_load'])
def test_one_wheel_without_usable_input_does_not_stop_the_others(tmp_path, empty):
    t = 10 * S
    wheels = {'front_left': _good(t), 'front_right': _good(t, little_endian=False),
              'rear_left': _good(t)}
    kins, loads = _good(t)
    rear_right = {
        'absent': None,
        'all_nan': ([_serialize(VECTOR3_STAMPED, t + 1, 'k', (float('nan'), 0.0, 0.0))],
                    loads),
        'garbage': ([b'\x00\x01\x00\x00garbage!', bytes(7), b''], [b'\x00\x01\x00']),
        'huge_length': ([_huge_length(k) for k in kins], [_huge_length(x) for x in loads]),
        'truncated': ([k[:20] for k in kins], loads),
        'no_load': (kins, []),
    }[empty]
    if rear_right is not None:
        wheels['rear_right'] = rear_right
    _write_bag(tmp_path / 'in', wheels)
    res = replay(tmp_path / 'in', tmp_path / 'out', {}, progress=False)
    tire = load_preset('default')
    for wheel in ('front_left', 'front_right', 'rear_left'):   # front_right: big-endian
        assert res.stamp_ns[wheel].tolist() == [t + 1, t + 2, t + 3], wheel
        for row, slips in zip(res.wrench[wheel], SLIPS):
            assert row == pytest.approx(_iso(tire, *slips, 4000.0), rel=1e-12, abs=1e-9)
    assert len(res.stamp_ns['rear_right']) == 0
    assert res.counts['rear_right']['wrenches_out'] == 0
    if empty not in ('absent', 'all_nan'):
        return
    # the command line reports the empty wheel, and still exits 0
    exe = shutil.which('tire-model', path=str(Path(sys.executable).parent))
    cli = subprocess.run([exe, 'bag', 'replay', str(tmp_path / 'in'), str(tmp_path / 'o2')],
                         capture_output=True, text=True, timeout=60)
    assert cli.returncode == 0, cli.stderr
    assert 'rear_right: no wrench' in cli.stdout, cli.stdout
    assert 'Traceback' not in cli.stderr
    # the output bag has every wheel's topic, the empty one's too
    assert '/rear_right/wrench' in bag_topics(tmp_path / 'o2')
