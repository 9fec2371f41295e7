"""
A .tir tyre's own carcass holds a parked car on a grade (issue 21, "Done when").

The closed loop of ``make demo MANEUVER=park_on_grade TIRE=file.tir`` in process (the
MuJoCo car, InProcessWrenchSource, 1 ms steps), with the MFeval example MF 6.1 file read
as it is: its LONGITUDINAL_STIFFNESS / LATERAL_STIFFNESS (with PCFX/PCFY) are the carcass,
no ``transient.*`` set. Physics: the four tires carry the grade's pull m g sin(theta) as
springs, and the car stands; with the steady-state model it would roll back at more
than 1 mm/s (test/demo/test_mujoco_transient.py::test_on_the_grade_the_steady_state_tire_creeps).
"""

import math

from fixtures import mf_data as D
import numpy as np
import pytest
from tire_model_ros import load_tire

G = 9.81


def test_a_tir_tyre_holds_the_car_on_a_ten_percent_grade():
    """
    The pull is carried to 1e-6; measured: settled creep 0.95 mm in 9 s (preset: 0.12 mm).

    The car settles more slowly on the .tir tyre (4.5 mm/s at 1 s, the preset 0.5 mm/s)
    and then stands: below 2e-5 m/s from 3 s on (the brake's viscous deadband, as with the
    preset's 5e-6 m/s).
    """
    pytest.importorskip('mujoco')
    from tire_model_ros.demo import mujoco_drivers as md
    from tire_model_ros.demo.mujoco_run import simulate, summary
    from tire_model_ros.demo.tire_estimates import with_geometry
    from tire_model_ros.demo.wrench_sources import InProcessWrenchSource
    from tire_model_ros.transient.relaxation import CarcassLaw
    tire = with_geometry(load_tire(str(D.tir_path('MagicFormula61_Parameters'))))
    law = CarcassLaw.from_tire(tire)
    assert law.own is not None and law.longitudinal == 0.0        # the file's carcass
    h = simulate(md.park_on_grade(), InProcessWrenchSource(tire), 1e-3)
    pull = 1500.0 * G * math.sin(math.atan(0.1))
    assert h['fx'][-1].sum() == pytest.approx(pull, rel=1e-6)       # uphill, ISO +x
    kx = np.array([law.at(fz)[0] for fz in h['fz'][-1]])
    np.testing.assert_allclose(h['carcass_u'][-1], h['fx'][-1] / kx, rtol=0.05)
    assert summary(h)['creep_settled_m'] < 2e-3
    assert np.abs(h['u'][h['t'] > 3.0]).max() < 2e-5
