"""Bag tools: codecs, maneuvers, offline replay against goldens and the node's rules."""

import math
from pathlib import Path
import shutil
import subprocess
import sys

from conftest import ROOT
from fixtures.tolerances import BASELINE
import numpy as np
import pytest
from tire_model_ros import evaluate, load_preset
from tire_model_ros.io.bags import BagError, BagWriter, read_messages, typestore
from tire_model_ros.io.cdr import decode_many, decode_stamped, encode_stamped
from tire_model_ros.io.compare import compare, format_report
from tire_model_ros.io.scenarios import SCENARIOS, write_scenario
from tire_model_ros.serving.assembly import build_service
from tire_model_ros.serving.params_files import load_params_file
from tire_model_ros.serving.replay import replay

DATA = ROOT / 'test' / 'data'
PARAMS = ROOT / 'config' / 'tire_force_node.yaml'
NAMES = sorted(SCENARIOS)


def cli(*args):
    exe = shutil.which('tire-model', path=str(Path(sys.executable).parent))
    return subprocess.run([exe, 'bag', *args], capture_output=True, text=True, timeout=120)


@pytest.mark.parametrize('frame_id', ['', 'a', 'abc', 'front_left_tire', 'abcdefgh'])
def test_codecs_equal_rosbags(frame_id):
    ts = typestore()
    T = ts.types
    vals = np.array([[1.5, -2.25, 3e5, 4.0, 5.0, -6.0], [0.0, -0.0, 1e-300, 7.0, 8.0, 9.0]])
    stamps = np.array([12_345_678_901, 7])
    raws = encode_stamped(stamps, frame_id, vals)
    for raw, stamp, row in zip(raws, stamps, vals):
        sec, nsec = divmod(int(stamp), 1_000_000_000)
        header = T['std_msgs/msg/Header'](stamp=T['builtin_interfaces/msg/Time'](
            sec=sec, nanosec=nsec), frame_id=frame_id)
        v3 = T['geometry_msgs/msg/Vector3']
        msg = T['geometry_msgs/msg/WrenchStamped'](header=header, wrench=T[
            'geometry_msgs/msg/Wrench'](force=v3(*row[:3]), torque=v3(*row[3:])))
        assert bytes(ts.serialize_cdr(msg, 'geometry_msgs/msg/WrenchStamped')) == raw
        assert decode_stamped(raw, 6) == (stamp, tuple(row))
    got_stamps, got = decode_many(raws, 6)
    assert got_stamps.tolist() == stamps.tolist() and np.array_equal(got, vals)
    kin = encode_stamped(stamps, frame_id, vals[:, :3])
    parsed = ts.deserialize_cdr(kin[0], 'geometry_msgs/msg/Vector3Stamped')
    assert (parsed.vector.x, parsed.vector.y, parsed.vector.z) == tuple(vals[0, :3])
    assert parsed.header.frame_id == frame_id


def test_decode_many_mixed_layouts():
    raws = encode_stamped(np.array([1]), 'a', np.ones((1, 3))) + encode_stamped(
        np.array([2]), 'longer_frame', np.full((1, 3), 2.0))
    stamps, vals = decode_many(raws, 3)
    assert stamps.tolist() == [1, 2] and vals.tolist() == [[1.0] * 3, [2.0] * 3]


@pytest.mark.parametrize('name', NAMES)
def test_maneuver_generation_reproduces_the_stored_input(tmp_path, name):
    """The scenario, computed on this CPU, is the stored one at the suite's tolerance."""
    write_scenario(name, tmp_path / 'in')
    reports = compare(tmp_path / 'in', DATA / f'{name}.input', **BASELINE)
    assert reports and all(r.ok for r in reports.values()), format_report(
        reports, **BASELINE)


@pytest.mark.parametrize('name', NAMES)
def test_offline_replay_equals_golden(tmp_path, name):
    values = load_params_file(PARAMS)
    replay(DATA / f'{name}.input', tmp_path / 'out', values, progress=False)
    reports = compare(tmp_path / 'out', DATA / f'{name}.golden', **BASELINE)
    assert reports and all(r.ok for r in reports.values()), format_report(
        reports, **BASELINE)


@pytest.mark.parametrize('name', ['bad_data', 'wheel_lift', 'braking_in_turn'])
def test_replay_equals_the_node_rules_message_by_message(tmp_path, name):
    """Vectorised replay == WheelService (the node's code) fed one message at a time."""
    service = build_service(load_params_file(PARAMS))
    expected = {}
    for topic, _, _, raw in read_messages(DATA / f'{name}.input'):
        wheel, kind = topic.strip('/').split('/')
        ch = service.channels[wheel]
        if kind == 'load':
            stamp, wrench = decode_stamped(raw, 6)
            service.on_load(ch, stamp, wrench[2])
        else:
            stamp, (k, a, g) = decode_stamped(raw, 3)
            outcome, w = service.on_kinematics(ch, stamp, k, a, g)
            if w is not None:
                expected[(f'/{wheel}/wrench', stamp)] = w
    res = replay(DATA / f'{name}.input', tmp_path / 'out', load_params_file(PARAMS),
                 progress=False)
    got = {}
    for wheel, topic in res.topics.items():
        for stamp, row in zip(res.stamp_ns[wheel], res.wrench[wheel]):
            got[(topic, int(stamp))] = row
    assert set(got) == set(expected)
    for key, w in expected.items():
        np.testing.assert_allclose(got[key], w, rtol=1e-12, atol=1e-9)
    for wheel, ch in service.channels.items():
        for counter in ('kinematics_in', 'loads_in', 'wrenches_out', 'rejected', 'stale',
                        'no_load', 'clamped', 'airborne'):
            assert res.counts[wheel][counter] == ch.totals[counter], (wheel, counter)


def test_bad_data_golden_shows_the_rules():
    res = replay(DATA / 'bad_data.input', Path('/tmp') / f'bd-{id(DATA)}', progress=False)
    shutil.rmtree(Path('/tmp') / f'bd-{id(DATA)}')
    fl, rr = res.counts['front_left'], res.counts['rear_right']
    assert fl['rejected'] == 6 and fl['stale'] > 0 and rr['clamped'] == 8 and rr['rejected'] == 1
    for wheel in res.wrench:
        assert np.isfinite(res.wrench[wheel]).all()


def test_golden_signs_are_physical():
    """Braking to lock-up in ISO axes: force backward, up to mu_s * Fz at lock."""
    res = replay(DATA / 'braking_lockup.input', Path('/tmp') / f'bl-{id(DATA)}',
                 progress=False)
    shutil.rmtree(Path('/tmp') / f'bl-{id(DATA)}')
    w = res.wrench['front_left']
    assert (w[1:, 0] <= 0).all() and (w[:, 2] > 0).all()
    assert abs(w[-1, 0]) <= 1.3 * w[-1, 2]


@pytest.mark.parametrize('storage', ['mcap', 'sqlite3'])
def test_storages_round_trip(tmp_path, storage):
    write_scenario('step_steer', tmp_path / 'in', storage=storage)
    assert all(r.ok for r in compare(tmp_path / 'in', DATA / 'step_steer.input',
                                     **BASELINE).values())
    replay(tmp_path / 'in', tmp_path / 'out', load_params_file(PARAMS), storage=storage,
           progress=False)
    assert all(r.ok for r in compare(tmp_path / 'out', DATA / 'step_steer.golden',
                                     **BASELINE).values())
    meta = (tmp_path / 'out' / 'metadata.yaml').read_text()
    assert f'storage_identifier: {storage}' in meta


def test_mcap_tools_read_our_bags():
    mcap_reader = pytest.importorskip('mcap.reader')
    decoder = pytest.importorskip('mcap_ros2.decoder')
    f = next((DATA / 'slip_angle_sweep.golden').glob('*.mcap'))
    with open(f, 'rb') as fh:
        reader = mcap_reader.make_reader(fh, decoder_factories=[decoder.DecoderFactory()])
        decoded = [(ch.topic, m.log_time, d) for _, ch, m, d in reader.iter_decoded_messages()]
        summary = reader.get_summary()
    ours = [(t, log, decode_stamped(raw, 6)) for t, _, log, raw in read_messages(f.parent)]
    assert len(decoded) == len(ours) == summary.statistics.message_count
    for (t1, log1, d), (t2, log2, (stamp, vals)) in zip(decoded, ours):
        assert (t1, log1) == (t2, log2)
        assert d.header.stamp.sec * 10**9 + d.header.stamp.nanosec == stamp
        assert (d.wrench.force.y, d.wrench.torque.z) == (vals[1], vals[5])
    assert {c.compression for c in summary.chunk_indexes} == {'zstd'}


def test_compare_reports_a_difference(tmp_path):
    values = load_params_file(PARAMS)
    values['tire.friction.y.peak'] = 1.1
    replay(DATA / 'step_steer.input', tmp_path / 'other', values, progress=False)
    res = cli('compare', str(tmp_path / 'other'), str(DATA / 'step_steer.golden'))
    assert res.returncode == 1
    assert 'DIFFERENT' in res.stdout and 'force.y' in res.stdout
    same = cli('compare', str(DATA / 'step_steer.golden'), str(DATA / 'step_steer.golden'))
    assert same.returncode == 0 and 'DIFFERENT' not in same.stdout


def test_compare_reports_unpaired_messages(tmp_path):
    rows = [(t, topic, m, bytes(raw)) for topic, m, t, raw in
            read_messages(DATA / 'bad_data.golden')]
    with BagWriter(tmp_path / 'fewer') as w:
        w.write_many(rows[:-3])
    reports = compare(tmp_path / 'fewer', DATA / 'bad_data.golden')
    assert sum(len(r.only_b) for r in reports.values()) == 3


def _truncated(tmp_path):
    src = DATA / 'braking_lockup.input'
    dst = tmp_path / 'truncated'
    shutil.copytree(src, dst)
    f = next(dst.glob('*.mcap'))
    data = f.read_bytes()
    f.write_bytes(data[:len(data) // 2])
    return dst


def _wrong_type(tmp_path):
    ts = typestore()
    raw = bytes(ts.serialize_cdr(ts.types['std_msgs/msg/String'](data='x'),
                                 'std_msgs/msg/String'))
    with BagWriter(tmp_path / 'wrong') as w:
        w.write('/front_left/kinematics', 'std_msgs/msg/String', 1, raw)
    return tmp_path / 'wrong'


def _other_topics(tmp_path):
    with BagWriter(tmp_path / 'other') as w:
        w.write('/elsewhere', 'geometry_msgs/msg/Vector3Stamped', 1,
                encode_stamped(np.array([1]), '', np.zeros((1, 3)))[0])
    return tmp_path / 'other'


def _junk(tmp_path):
    d = tmp_path / 'junk'
    d.mkdir()
    (d / 'metadata.yaml').write_text('not: [a, rosbag')
    return d


@pytest.mark.parametrize('make, message', [
    (_truncated, 'damaged or truncated'),
    (_wrong_type, 'has type std_msgs/msg/String, expected geometry_msgs/msg/Vector3Stamped'),
    (_other_topics, 'none of the topics'),
    (_junk, 'not a readable rosbag2 bag'),
    (lambda p: p / 'missing', 'no such bag'),
])
def test_bad_bags_give_a_clear_error(tmp_path, make, message):
    bag = make(tmp_path)
    with pytest.raises(BagError, match=message):
        replay(bag, tmp_path / 'out', progress=False)
    res = cli('replay', str(bag), str(tmp_path / 'out2'))
    assert res.returncode == 2 and message in res.stderr and str(bag) in res.stderr
    assert 'Traceback' not in res.stderr


def test_replay_cli_with_a_params_file(tmp_path):
    res = cli('replay', str(DATA / 'step_steer.input'), str(tmp_path / 'out'), '--params',
              str(PARAMS))
    assert res.returncode == 0, res.stderr
    assert '1600 wrenches' in res.stdout
    assert all(r.ok for r in compare(tmp_path / 'out', DATA / 'step_steer.golden',
                                     **BASELINE).values())
    bad = cli('replay', str(DATA / 'step_steer.input'), str(tmp_path / 'x'), '--params',
              str(PARAMS), '--node', 'nobody')
    assert bad.returncode == 2 and 'has no section for node /nobody' in bad.stderr


def test_replay_of_a_params_file_for_other_nodes_names_the_node_option(tmp_path):
    """Issue 22, item 2.9: the fix for passenger_car.yaml is --node, not renaming it."""
    res = cli('replay', str(DATA / 'step_steer.input'), str(tmp_path / 'out'), '--params',
              str(ROOT / 'config' / 'passenger_car.yaml'))
    assert res.returncode == 2 and 'Traceback' not in res.stderr
    err = res.stderr
    fix = err.index('pass --node front_tires or --node rear_tires')
    assert fix < err.index('name the node as'), err
    rear = cli('replay', str(DATA / 'step_steer.input'), str(tmp_path / 'rear'), '--params',
               str(ROOT / 'config' / 'passenger_car.yaml'), '--node', 'rear_tires')
    assert rear.returncode == 0, rear.stderr


def test_replay_matches_the_core_for_sae_params(tmp_path):
    (tmp_path / 'p.yaml').write_text(
        '/**:\n  ros__parameters:\n    axis_convention: sae\n    max_load_age: 0.0\n')
    res = replay(DATA / 'step_steer.input', tmp_path / 'out',
                 load_params_file(tmp_path / 'p.yaml'), progress=False)
    topics = ['/front_left/load', '/front_left/kinematics']
    last = {}
    for topic, _, _, raw in read_messages(DATA / 'step_steer.input', topics):
        last[topic] = decode_stamped(raw, 6 if topic.endswith('load') else 3)[1]
    k, a, g = last['/front_left/kinematics']
    fz = last['/front_left/load'][2]
    out = evaluate(load_preset('default'), k, a, g, fz)  # SAE in, SAE out
    got = res.wrench['front_left'][-1]
    assert got[1] == pytest.approx(out.fy, rel=1e-12)
    assert got[2] == -fz and got[5] == pytest.approx(out.mz, rel=1e-12)
    assert math.isfinite(got[5])
