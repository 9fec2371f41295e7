"""
tire_model_ros: tire forces for simulation graphs, from Salaani's analytical model.

A second model, the Magic Formula (``tire_model_ros.magic_formula``), reads the ``.tir``
files vehicle-dynamics users hold their tires in: ``load_tire('tyre.tir')``.

The core is ROS-free (numpy only)::

    from tire_model_ros import load_preset, evaluate
    tire = load_preset('goodyear_p225_60r16')
    out = evaluate(tire, kappa=0.0, alpha=0.05, gamma=0.0, fz=4000.0)   # SAE axes, SI
    out.fy, out.mz

Transient slip and standstill (an extension; carcass stiffnesses ``transient.*``):
``TransientTire(tire).step(state, dt, vx, vsx, vsy, gamma, fz)`` per wheel.

Layers, each importing only the ones below it: ``core`` (model-agnostic), the models
(``salaani``, ``magic_formula``), ``io`` (codecs, bags), ``wheel`` (kinematics, load),
``transient`` (transient slip), ``serving`` (per-wheel rules,
configuration, replay, ROS-free), ``ros`` (rclpy), and the tools ``fitting``, ``plots``,
``demo`` and ``cli``. This module is the public API and provides the package's tire
models (and the ``.tir`` reader) to the registry. Its names are imported when first used,
so that a program's entry point starts fast (and can handle a signal during start-up).
"""

import sys

from .ros import shutdown as _shutdown

# First of all in a process running one of the package's console scripts: a signal
# during start-up ends it quietly (ros/shutdown.py), even during the imports below.
if sys.argv and isinstance(sys.argv[0], str) and _shutdown.is_program(sys.argv[0]):
    try:
        _shutdown.exit_on_signal()
    except ValueError:  # not the main thread: signals are the main thread's business
        pass

from importlib import import_module  # noqa: E402, I100 - after the handler, on purpose
from typing import Any  # noqa: E402

from .core import registry  # noqa: E402

registry.provide('salaani', 'tire_model_ros.salaani:MODEL')
registry.provide('magic_formula', 'tire_model_ros.magic_formula:MODEL')


def _read_tir(path: Any) -> Any:
    """Read a ``.tir`` file (the Magic Formula model, imported when first needed)."""
    return import_module('.magic_formula', __name__).read_tire_file(path)


registry.register_reader('.tir', _read_tir)

#: public name -> module that defines it
_API = {
    'DEFAULT_PRESET': '.core.presets', 'list_presets': '.core.presets',
    'load_preset': '.core.presets', 'load_tire': '.core.presets',
    'ParameterError': '.core.errors', 'evaluate': '.core.evaluation',
    'TireParameters': '.core.parameters', 'TireForces': '.salaani',
    'TransientTire': '.transient.tire',
    'adhesion_function': '.salaani', 'sliding_function': '.salaani',
}
list_models = registry.names

__all__ = sorted([*_API, 'list_models'])
__version__ = '0.1.0'


def __getattr__(name: str) -> Any:
    if name in _API:
        value = getattr(import_module(_API[name], __name__), name)
        globals()[name] = value
        return value
    raise AttributeError(f'module {__name__!r} has no attribute {name!r}')


def __dir__() -> list[str]:
    return sorted([*globals(), *_API])
