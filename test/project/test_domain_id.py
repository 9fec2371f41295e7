"""
``make run`` and the demos pick a ROS domain of their own (issue 13, item 8).

``scripts/domain_id.sh`` is sourced by ``scripts/demo.sh``, ``scripts/demo_planar.sh``
and the Makefile's ``run``: with no ``ROS_DOMAIN_ID`` set it picks one for the run, a
valid domain (1 to 100: rmw_fastrtps maps domains to UDP ports, and 0 is every other
user's default), and says so; a domain the user set stays; discovery stays on localhost
unless the user chose otherwise.
"""

import os
from pathlib import Path
import re
import subprocess

import pytest

ROOT = Path(__file__).resolve().parents[2]
SCRIPT = ROOT / 'scripts' / 'domain_id.sh'


def source(env_extra: dict[str, str]) -> tuple[dict[str, str], str]:
    """Source the script in a fresh bash; return the variables it leaves and its stderr."""
    env = {k: v for k, v in os.environ.items()
           if k not in ('ROS_DOMAIN_ID', 'ROS_AUTOMATIC_DISCOVERY_RANGE')}
    env.update(env_extra)
    res = subprocess.run(
        ['bash', '-c', f'set -eu; . "{SCRIPT}"; echo "domain=$ROS_DOMAIN_ID"; '
                       'echo "range=$ROS_AUTOMATIC_DISCOVERY_RANGE"'],
        capture_output=True, text=True, env=env, timeout=30, check=True)
    values = dict(line.split('=', 1) for line in res.stdout.splitlines())
    return values, res.stderr


def test_a_run_without_a_domain_picks_a_valid_one_of_its_own_and_says_so():
    picked = set()
    for _ in range(6):
        values, err = source({})
        domain = int(values['domain'])
        assert 1 <= domain <= 100, domain
        assert f'ROS_DOMAIN_ID={domain} (picked for this run' in err, err
        assert values['range'] == 'LOCALHOST'
        assert pasted(err) == values
        picked.add(domain)
    # the pick follows the process id, so that two runs at once do not share a domain
    assert len(picked) > 1, picked


def test_a_domain_and_a_discovery_range_the_user_set_are_kept():
    values, err = source({'ROS_DOMAIN_ID': '42', 'ROS_AUTOMATIC_DISCOVERY_RANGE': 'SUBNET'})
    assert values == {'domain': '42', 'range': 'SUBNET'}
    assert err.startswith('ROS_DOMAIN_ID=42 (as set)')
    assert pasted(err) == values


def pasted(err: str) -> dict[str, str]:
    """Run the line the script tells the user to paste in a fresh shell: what it sets."""
    lines = err.splitlines()
    assert len(lines) == 2 and 'paste' in lines[0], err
    env = {k: v for k, v in os.environ.items()
           if k not in ('ROS_DOMAIN_ID', 'ROS_AUTOMATIC_DISCOVERY_RANGE')}
    res = subprocess.run(['bash', '-c', f'{lines[1].strip()}; echo "domain=$ROS_DOMAIN_ID"; '
                                        'echo "range=$ROS_AUTOMATIC_DISCOVERY_RANGE"'],
                         capture_output=True, text=True, env=env, timeout=30, check=True)
    return dict(line.split('=', 1) for line in res.stdout.splitlines())


@pytest.mark.parametrize('domain', ['0', '57'])
def test_make_run_takes_the_domain_from_the_command_line(domain):
    """``make run DOMAIN=0`` runs the node in domain 0, where a ros2 CLI looks first."""
    res = subprocess.run(['make', '-n', 'run', f'DOMAIN={domain}'], cwd=ROOT,
                         capture_output=True, text=True, timeout=60, check=True)
    commands = res.stdout.replace('\\\n', ' ').splitlines()
    line = next(cmd for cmd in commands if 'domain_id.sh' in cmd)
    assert f'ROS_DOMAIN_ID={domain} ' in line, line


@pytest.mark.parametrize('user', ['scripts/demo.sh', 'scripts/demo_planar.sh', 'Makefile'])
def test_the_demos_and_make_run_source_it(user):
    text = (ROOT / user).read_text()
    if user == 'Makefile':
        run = re.search(r'^run:.*?(?=^\S)', text, re.S | re.M)
        assert run and 'scripts/domain_id.sh' in run.group(0), 'make run picks no domain'
    else:
        assert re.search(r'^\. scripts/domain_id\.sh$', text, re.M), user
