"""Diagnostics of the tire node: one ``DiagnosticStatus`` per wheel."""

from __future__ import annotations

from typing import Any

from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue

from ..serving.wheel_service import WheelService

LEVELS = {'OK': DiagnosticStatus.OK, 'WARN': DiagnosticStatus.WARN,
          'ERROR': DiagnosticStatus.ERROR}


#: Longest value of a diagnostics key [characters]: a status stays small at any rate.
MAX_VALUE = 2000


def _bounded(text: str) -> str:
    if len(text) <= MAX_VALUE:
        return text
    return text[:MAX_VALUE] + f'... ({len(text) - MAX_VALUE} more characters)'


def array(node_name: str, service: WheelService, stamp: Any,
          connections: dict[str, dict[str, int]] | None = None,
          node_values: dict[str, str] | None = None) -> DiagnosticArray:
    """
    Build the DiagnosticArray of every wheel's report since the previous one.

    ``connections`` adds per-wheel counts of matched endpoints (publishers of its inputs,
    subscribers of its wrench): 0 tells a user that a topic is not connected;
    ``node_values`` are the node's own (the same on every wheel).
    """
    msg = DiagnosticArray()
    msg.header.stamp = stamp
    cfg = service.config
    # the tire as mounted on each wheel's side: which wheels get its mirror image
    mirrored = [ch.name for ch in service.channels.values() if cfg.mounted[ch.side].mirrored]
    for ch in service.channels.values():
        level, message, values = ch.report()
        values['tire'] = cfg.params.name
        values['tire_mirrored'] = 'yes' if ch.name in mirrored else 'no'
        values['mirrored_wheels'] = ', '.join(mirrored) or 'none'
        values['tire_model'] = cfg.params.model_name
        values['tire_warnings'] = _bounded(' | '.join(cfg.params.warnings) or 'none')
        values['axis_convention'] = cfg.convention
        values['last_change'] = service.last_change or 'none'
        values.update(node_values or {})
        values.update({k: str(v) for k, v in (connections or {}).get(ch.name, {}).items()})
        status = DiagnosticStatus(level=LEVELS[level], name=f'{node_name}: {ch.name}',
                                  message=message, hardware_id=ch.name)
        status.values = [KeyValue(key=k, value=v) for k, v in values.items()]
        msg.status.append(status)
    return msg
