"""
What a tire model is to the rest of the package: the :class:`TireModel` protocol.

A tire model is one folder (``tire_model_ros/salaani/``, ...) that provides:

* ``name``: the key of the registry and of ``model:`` in a tire file;
* ``schema``: the :class:`.schema.Schema` of its parameters (prefix ``tire.``), which
  must have a ``name`` string field;
* :meth:`TireModel.check`: the rules across parameters, and the physical sense of the set
  over its load range (a law that vanishes where the tire is used is an error);
  :meth:`TireModel.warnings`: what is physical but unusual about a set;
* :meth:`TireModel.coefficients`: validated parameters to named coefficients, once per set;
* :meth:`TireModel.load_range`: the loads the parameters were identified over;
* ``point`` and ``array``: plain functions (not methods, for speed) with the signature
  ``(coefficients, kappa, alpha, gamma, fz, road_friction_scale, pressure, speed,
  temperature)``; ``point`` takes Python floats and ``array`` numpy arrays that
  broadcast. ``pressure`` [Pa], ``speed`` [m/s] and ``temperature`` [K] may be None: the
  tire's reference operating point.
* ``result``: the NamedTuple both return. Its first six fields are :data:`WRENCH_FIELDS`,
  its last two :data:`FLAG_FIELDS`; the model's own quantities sit in between, by name.
* ``has_turn_slip``: True if ``point`` and ``array`` take a keyword ``turn_slip`` (phi_t
  [1/m], SAE like alpha; None or 0: none) and evaluate it (the Magic Formula's sec. 4.3.3
  of Pacejka 2012); False (Salaani's paper has none): ``evaluate`` and the node ignore a
  turn slip, and the node says so once.
* ``handles_low_speed``: True if the model itself makes its zero-slip forces (ply steer,
  conicity, camber thrust, residual torque) vanish at standstill from the ``speed`` it is
  given (the Magic Formula's low-speed mode does). When False (Salaani's paper has no
  speed), the wheel-state path fades them out below the slip-speed floor
  (:mod:`.wheel_state`).
* :meth:`TireModel.describe`: what a person reading the set should know beyond its
  values (a version, a mode), as labelled lines (``tire-model eval --describe``).
* ``laws``: the result fields that hold quantities of the load-law figures
  (:data:`LAW_QUANTITIES`) exactly as those are defined, where the model computes them;
  the plots derive the others from the wrench. A field that is a model's own parameter
  but not the defined quantity is not named (Salaani's C_alpha: the zero-slip slope of Fy
  is 4/pi C_alpha), so that two models plot the same physical quantity.
* optionally :meth:`TireModel.slip_properties`: the small-slip stiffnesses and friction
  limits at a load, which the transient-slip model (:mod:`.transient`) needs. The default
  measures them numerically from ``array`` (:mod:`.slip_properties`), so every model has
  them; a model with an analytic form overrides it (Salaani's does).

Axes and units everywhere in the core are SAE J670 and SI (see
:mod:`tire_model_ros.core.conventions`): ``kappa = (u - R omega)/u`` positive when
braking, ``alpha = atan(v/u)`` positive when the wheel moves to its right, ``gamma``
positive with the wheel top leaning right, ``fz`` the normal load, positive pressing on
the road. A model whose native axes differ converts at its own boundary.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from typing import Any, ClassVar

from .conventions import side_sign
from .schema import Schema
from .slip_properties import numerical_slip_properties, SlipProperties

#: The common wrench result: road's force [N] and moment [N m] on the tire at the contact
#: point, SAE axes; ``fz`` echoes the normal load used.
#: How a warning points at the full list ``--describe`` prints (``tire-model eval
#: --describe`` itself replaces it by :data:`DESCRIBED_ABOVE`: it never tells the reader
#: to run what they ran).
SEE_DESCRIBE = "(all: the 'defaulted' line of tire-model eval --tire FILE --describe)"
DESCRIBED_ABOVE = "(all: the 'defaulted' line above)"

WRENCH_FIELDS = ('fx', 'fy', 'fz', 'mx', 'my', 'mz')
#: ``clamped``: an input was outside the model's domain and was clipped;
#: ``above_load_range``: the load is above the range the parameters were identified over.
FLAG_FIELDS = ('clamped', 'above_load_range')
#: The quantities of the load-law figures, at zero slip and inclination against the load,
#: SAE axes: the peak frictions of the model's friction law [-] (derived: the largest
#: |F|/Fz of a pure-slip sweep), the slip stiffnesses C_alpha = -dFy/dalpha [N/rad] and
#: C_kappa = -dFx/dkappa [N], the pneumatic trail -dMz/dFy [m] and the overturning arm
#: dMx/dFy [m].
LAW_QUANTITIES = ('peak_friction_x', 'peak_friction_y', 'cornering_stiffness',
                  'longitudinal_stiffness', 'pneumatic_trail', 'overturning_arm')


class TireModel:
    """Base class of tire models; a subclass fills in the class attributes and methods."""

    name: ClassVar[str] = ''
    title: ClassVar[str] = ''          #: one line: the model and its source
    schema: ClassVar[Schema]
    result: ClassVar[type]
    #: ``point(coefficients, kappa, alpha, gamma, fz, road, pressure, speed, temperature)``
    point: ClassVar[Callable[..., Any]]
    #: the same on numpy arrays
    array: ClassVar[Callable[..., Any]]
    #: the model fades its own zero-slip forces out at standstill (see the module docstring)
    handles_low_speed: ClassVar[bool] = False
    #: ``point`` and ``array`` take ``turn_slip=`` (see the module docstring)
    has_turn_slip: ClassVar[bool] = False
    #: LAW_QUANTITIES name -> the result field that holds it (see the module docstring)
    laws: ClassVar[Mapping[str, str]] = {}

    def __init__(self) -> None:
        # the functions as instance attributes: the scalar path's caller finds them in one
        # lookup (a staticmethod reached through an instance costs a descriptor call)
        self.point = type(self).point
        self.array = type(self).array

    def check(self, values: Mapping[str, Any]) -> None:
        """
        Raise :class:`.errors.ParameterError` if the checked set breaks a rule.

        ``values`` holds every field, each already valid on its own. The default has no
        rules across parameters.
        """

    def warnings(self, values: Mapping[str, Any]) -> list[str]:
        """Return what is physical but unusual about a checked set (one line each)."""
        return []

    def coefficients(self, values: Mapping[str, Any]) -> Any:
        """Return the coefficients ``point`` and ``array`` evaluate, from checked values."""
        raise NotImplementedError

    def backward_coefficients(self, values: Mapping[str, Any]) -> Any:
        """
        Return the coefficients of the tire seen rolling backwards (an extension).

        The wheel-state path evaluates a wheel that rolls backwards as a forward-rolling
        tire with its slips taken about ``|Vx|`` (:mod:`.kinematics`) and turns ``My``,
        ``Mz`` round (:mod:`.wheel_state`): that is the tire reflected front to back. A
        handed property of the tire does not survive the reflection: ply steer, a pseudo
        slip angle from the belt's ply angles, turns round with the direction of rolling,
        while conicity, a cone, does not. That is how the two are told apart: the
        lateral-force offset of a tire rolled one way and then the other splits into the
        part that reverses (ply steer) and the part that does not (conicity) (Gillespie,
        *Fundamentals of Vehicle Dynamics*, 1992, ch. 10, "Conicity and ply steer"). So
        the reflected tire has the opposite ply steer. The default (a model without
        handed terms) returns :meth:`coefficients`.
        """
        return self.coefficients(values)

    def mounted_changes(self, values: Mapping[str, Any], side: str) -> dict[str, Any]:
        """
        Return the parameter changes of the tire mounted on a wheel of ``side`` (extension).

        ``side`` is ``'left'``, ``'right'`` or ``'center'`` (:mod:`.wheels`). The one rule
        by which a tire's handed terms follow the wheel it is on: the default turns the
        ``conicity`` (the equivalent inclination of a tire on the LEFT) into the wheel's
        own, ``+conicity`` on the left, ``-conicity`` on the right, none in the center
        (:func:`.wheels.model_inclination`); a model with more handed terms (the Magic
        Formula's ``TYRESIDE``) adds its own. An empty mapping: the tire as it is.
        """
        if 'conicity' not in self.schema:
            return {}
        cone = float(values['conicity'])
        mounted = side_sign(side) * cone
        return {} if mounted == cone else {'conicity': mounted}

    def mirrored(self, values: Mapping[str, Any], read: Mapping[str, Any]) -> bool:
        """
        Return True if the set ``values`` is the mirror image of the set as read, ``read``.

        The default: its conicity is the opposite of the one read (a right wheel's).
        """
        return 'conicity' in self.schema and values['conicity'] * read['conicity'] < 0.0

    def carcass_stiffness(self, params: Any, fz: float, pressure: float | None
                          ) -> tuple[float, float] | None:
        """
        Return the tire's own carcass stiffnesses ``(k_x, k_y)`` [N/m] at ``fz`` [N].

        The optional hook of the transient-slip stage (:mod:`.transient`, an extension):
        a model whose parameter files carry a carcass (a ``.tir`` file's
        ``LONGITUDINAL_STIFFNESS``, or its relaxation lengths) returns it, at the load
        and the inflation ``pressure`` [Pa] (None: the tire's own); the stage uses it
        when the tire's ``transient.*`` stiffnesses are 0. ``params`` is the
        :class:`~.parameters.TireParameters`. The default: None (no carcass of its own).
        """
        return None

    def transient_speed_floor(self, values: Mapping[str, Any]) -> float:
        """
        Return the lowest speed [m/s] to give the model when the transient stage runs.

        A model that fades its own forces out at standstill (``handles_low_speed``: the
        Magic Formula's low-speed mode, below VXLOW) would take the force away from the
        carcass spring that holds a parked car; the transient stage models standstill
        itself, so it gives such a model at least this speed. The default: 0.
        """
        return 0.0

    def load_range(self, values: Mapping[str, Any]) -> tuple[float, float]:
        """Return the [min, max] loads [N] the parameters are valid over."""
        raise NotImplementedError

    def describe(self, values: Mapping[str, Any]) -> list[tuple[str, str]]:
        """Return ``(label, text)`` lines about a checked set; the default has none."""
        return []

    def slip_properties(self, coefficients: Any, fz: float, road_friction_scale: float,
                        pressure: float | None, speed: float | None,
                        temperature: float | None) -> SlipProperties:
        """
        Return the small-slip stiffnesses and friction limits at the load ``fz`` [N].

        The optional hook of the transient-slip model (an extension of the paper): a
        :class:`.slip_properties.SlipProperties` of ``C_Fkappa = |dFx/dkappa|`` [N] and
        ``C_Falpha = |dFy/dalpha|`` [N/rad] at zero slip and the largest pure-slip
        ``|Fx|``, ``|Fy|`` [N], at this operating point (the arguments of ``point``).
        ``fz <= 0`` gives zeros, a non-finite input NaN. The default measures them from
        ``array`` (:func:`.slip_properties.numerical_slip_properties`); override it with
        the model's closed form when it has one.
        """
        return numerical_slip_properties(self, coefficients, fz, road_friction_scale,
                                         pressure, speed, temperature)

    def __repr__(self) -> str:
        return f'<tire model {self.name!r}>'


def check_result_type(result: type) -> None:
    """Raise TypeError unless ``result`` has the common wrench and flag fields in place."""
    fields = getattr(result, '_fields', ())
    if tuple(fields[:6]) != WRENCH_FIELDS or tuple(fields[-2:]) != FLAG_FIELDS:
        raise TypeError(f'{result!r}: a tire model result must start with {WRENCH_FIELDS} '
                        f'and end with {FLAG_FIELDS}')
