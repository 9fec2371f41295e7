"""
The Magic Formula in stages, each equation written once per path.

One file a stage, the float form beside the array form of the same equations
(``fx0`` and ``fx0_array``), passing small named tuples of the basic variables
(:class:`.inputs.Operating`, :class:`.inputs.Basic`, ...).  The float forms pass the
same fields as plain tuples, unpacked by name in each stage: building a named tuple
and reading its fields cost a sixth of the scalar path (cachegrind, 158k -> 134k
instructions a point; docs/benchmarks.md):

* :mod:`.inputs`: the boundary, envelope, limits and low speed, 4.E1-4.E8;
* :mod:`.radii`: effective rolling radius and spin, loaded radius, contact patch;
* :mod:`.turn_slip`: the spin and its reductions (book 4.3.3-4.3.4);
* :mod:`.longitudinal`: pure longitudinal slip, 4.E9-4.E18;
* :mod:`.lateral`: pure lateral slip, 4.E19-4.E30, and Fy0 at zero inclination;
* :mod:`.combined`: combined slip, 4.E50-4.E67;
* :mod:`.moments`: Mx, My, Mz (4.E31-4.E47, 4.E71-4.E78).

:func:`..scalar.point` and :func:`..vectorised.array` are the pipelines.
"""

# imported here, so that the keys of common.pick are the same in every process whichever
# stage a caller imports first (the package runs this before any of its modules)
from . import (  # noqa: F401
    combined,
    common,
    inputs,
    lateral,
    longitudinal,
    moments,
    radii,
    turn_slip,  # noqa: F401
)
