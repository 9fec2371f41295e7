"""``tire-model bag replay``: compute offline what the node would publish for a bag."""

from __future__ import annotations

import argparse


def add_arguments(rp: argparse.ArgumentParser) -> None:
    """Add the options of ``bag replay``."""
    rp.add_argument('input', help='the bag of kinematics (or, for a node with input: state, '
                    'wheel states) and loads (a rosbag2 folder)')
    rp.add_argument('output', help='the bag of wrenches to write (a new rosbag2 folder)')
    rp.add_argument('--params', metavar='FILE',
                    help="ROS params file of the node (default: the node's defaults)")
    rp.add_argument('--node', default='tire_force_node',
                    help='name of the node whose sections of the params file apply')
    rp.add_argument('--namespace', default='',
                    help="namespace of the node (its topics are the bag's in it)")
    rp.add_argument('--storage', choices=('mcap', 'sqlite3'), default='mcap',
                    help='storage of the output bag')


def main(args: argparse.Namespace) -> int:
    """Run ``bag replay``."""
    from ...serving.params_files import load_params_file, REPLAY_NODE
    from ...serving.replay import replay
    values = (load_params_file(args.params, args.node, args.namespace, REPLAY_NODE)
              if args.params else {})
    res = replay(args.input, args.output, values, args.node, args.namespace, args.storage)
    out = sum(c['wrenches_out'] for c in res.counts.values())
    print(f'{args.output}: {out} wrenches from {res.messages_in} input messages')
    for wheel, c in res.counts.items():
        print(f'  {wheel}: ' + ', '.join(f'{k} {v}' for k, v in c.items()))
        if not c['wrenches_out']:
            kind = 'states' if 'states_in' in c and c['states_in'] else 'kinematics'
            received = c['kinematics_in'] + c.get('states_in', 0)
            why = (f'no {kind} on its topic' if not received
                   else f'every {kind} message was rejected or had no valid load')
            print(f'  {wheel}: no wrench ({why})')
    return 0
