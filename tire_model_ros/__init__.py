"""tire_model_ros: Salaani's analytical tire model (Tire Sci. Technol. 36(1), 2008).

The core is ROS-free (numpy only)::

    from tire_model_ros import load_preset, evaluate
    tire = load_preset('goodyear_p225_60r16')
    out = evaluate(tire, kappa=0.0, alpha=0.05, gamma=0.0, fz=4000.0)   # SAE axes, SI
    out.fy, out.mz
"""

from .parameters import ParameterError, TireParameters
from .presets import DEFAULT_PRESET, list_presets, load_preset
from .salaani import TireForces, adhesion_function, evaluate, sliding_function

__all__ = ['DEFAULT_PRESET', 'ParameterError', 'TireForces', 'TireParameters',
           'adhesion_function', 'evaluate', 'list_presets', 'load_preset',
           'sliding_function']
__version__ = '0.1.0'
