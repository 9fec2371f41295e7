"""
A MuJoCo car whose road forces all come from a tire model, for closed-loop tests in 3-D.

World frame: z up, the road is the plane z = 0, and MuJoCo computes no contacts at all:
every road force is a tire wrench applied at a wheel centre with ``xfrc_applied``. The
car starts heading +x. SI units. ``mujoco`` is optional (``pip install mujoco`` or
``tire_model_ros[sim]``): this module imports without it and :class:`MujocoCar` says
what to install.

The car (:func:`car_mjcf` builds its MJCF):

* ``chassis`` on a free joint; its frame origin is the car's centre of gravity at rest.
* per wheel ``W`` of :data:`~tire_model_ros.core.wheels.FOUR_WHEELS`: ``W_suspension`` on
  a vertical slide ``W_slide`` (spring, damper, pre-load so that the static position is
  q = 0, travel limits); at the front ``W_knuckle`` on a hinge ``W_steer`` about the
  chassis z axis through the wheel centre, position-servoed by the actuator ``W_steer``;
  ``W_wheel`` on the hinge ``W_spin`` about its link +y (the REP 103 wheel axis). Every
  unsprung body has its centre of mass at the wheel centre, so ``xfrc_applied`` (world
  axes, at the CoM) is a wrench at the wheel centre. Wheel geoms have
  ``contype = conaffinity = 0``, and contacts are disabled globally too.

One step (:meth:`MujocoCar.step`): ``mj_step1``; each wheel's state as a wheel link's
``nav_msgs/Odometry`` carries it (:class:`WheelState`: ``xpos``, ``xquat`` reordered to
(x, y, z, w), ``mj_objectVelocity`` in the body's own axes); a wrench source (see
:mod:`.wrench_sources`) maps the states to ``(force, torque)`` at the wheel centres in
world axes; the driver's steer, drive and brake; then ``mj_step2``.

Wheel spin is stiff: tire slip makes it a first-order system with the time constant
``I D(Vx) / (Re R_l s)`` (D the slip denominator, s = -dFx/dkappa), 3 ms at 25 m/s but
0.06 ms near standstill. Spin torques are therefore integrated linearly-implicitly: a
torque ``T(omega)`` of slope ``-c`` is applied as the explicit ``T(omega_n)`` plus a joint
damping ``c`` (``dof_damping``, which MuJoCo's ``implicitfast`` integrator treats
implicitly) whose explicit part ``-c omega_n`` (``qfrc_damper``, computed by ``mj_step1``
with the previous step's c) is cancelled in ``qfrc_applied``; the update is then
``(I + h c) (omega_{n+1} - omega_n) = h T(omega_n)``, consistent for any c >= 0 and stable
when c is near the true slope or above it. The brake and the tire's longitudinal slip
(a source's ``spin_damping()``) both go this way. The brake torque is
``T = -B tanh(omega / omega_s)``: Coulomb-like, saturating at the commanded capacity B,
with a smooth viscous deadband of width ``omega_s`` (default 1e-3 rad/s) through zero
spin, so a held wheel creeps at ``omega_s atanh(T_load / B)`` (0.15 mrad/s, 0.05 mm/s
of a 0.33 m wheel, for a load of 15 % of the capacity). Its implicit slope is the
secant ``B tanh(|omega|/omega_s) / |omega|``, not the tangent: the brake is then a
damper integrated fully implicitly, ``(I + h c) omega_{n+1} = I omega_n + h T_other``,
which can slow a wheel to rest but never drive it through zero, so a narrow deadband
does not chatter at any step.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
import math
from typing import Any, NamedTuple

import numpy as np

from ..core.wheels import FOUR_WHEELS

try:  # optional: the module imports without it
    import mujoco
except ImportError:  # pragma: no cover - depends on the environment
    mujoco = None

#: Front wheels (steered), in FOUR_WHEELS order.
FRONT = tuple(w.startswith('front') for w in FOUR_WHEELS)
G = 9.81
INSTALL_HINT = ('the MuJoCo car needs the mujoco package: pip install mujoco '
                '(or pip install tire_model_ros[sim])')


class MujocoUnavailable(ImportError):
    """mujoco is not installed; the message says how to install it."""


def require_mujoco() -> Any:
    """Return the mujoco module, or raise :class:`MujocoUnavailable` (one line)."""
    if mujoco is None:
        raise MujocoUnavailable(INSTALL_HINT)
    return mujoco


@dataclass(frozen=True)
class CarParameters:
    """
    Mass, geometry, suspension and servo data of the car (SI).

    ``mass``, ``yaw_inertia``, ``roll_inertia`` and ``pitch_inertia`` are the whole car's,
    about its centre of gravity; the chassis body gets what the unsprung bodies leave.
    ``upright_mass`` per corner rides on the slide (at the front 2 kg of it on the steer
    knuckle), ``wheel_mass`` on the spin joint; all unsprung CoMs are at the wheel centre.
    ``wheel_radius`` (R0) and ``tire_vertical_stiffness`` (Cz) only place the car at rest
    initially (static deflection Fz/Cz); the tire's own laws belong to the wrench source,
    so give the tire's values (:meth:`for_tire`).
    """

    mass: float = 1500.0                    #: [kg]
    yaw_inertia: float = 2500.0             #: [kg m^2]
    roll_inertia: float = 550.0             #: [kg m^2]
    pitch_inertia: float = 2100.0           #: [kg m^2]
    wheelbase: float = 2.7                  #: [m]
    cg_to_front: float = 1.2                #: CG behind the front axle [m]
    track: float = 1.55                     #: [m]
    cg_height: float = 0.55                 #: at rest [m]
    wheel_radius: float = 0.3382            #: unloaded R0 [m] (P225/60R16)
    wheel_inertia: float = 1.2              #: about the spin axis [kg m^2]
    wheel_mass: float = 20.0                #: [kg]
    upright_mass: float = 20.0              #: [kg]
    suspension_stiffness: tuple[float, float] = (3.0e4, 3.0e4)   #: front, rear [N/m]
    suspension_damping: tuple[float, float] = (3.0e3, 3.0e3)     #: front, rear [N s/m]
    suspension_travel: float = 0.12         #: +- from the static position [m]
    steer_stiffness: float = 2.0e4          #: steer servo kp [N m/rad]
    steer_damping: float = 400.0            #: steer joint damping [N m s/rad]
    steer_limit: float = 0.6                #: road-wheel steer range +- [rad]
    brake_smoothing: float = 1e-4           #: omega_s of the brake law [rad/s]
    tire_vertical_stiffness: float = 2.3e5  #: Cz for the initial placement [N/m]
    rolling_radius_factor: float = 1.0 / 3.0  #: f of Re = R0 - f delta, initial spin

    @classmethod
    def for_tire(cls, tire: Any, **changes: Any) -> CarParameters:
        """Return the car with a tire's R0, Cz and f (a TireParameters), and ``changes``."""
        return cls(wheel_radius=float(tire['geometry.unloaded_radius']),
                   tire_vertical_stiffness=float(tire['geometry.vertical_stiffness']),
                   rolling_radius_factor=float(tire['geometry.rolling_radius_factor']),
                   **changes)

    @property
    def corner_positions(self) -> np.ndarray:
        """Return the wheel centres (4, 2), x forward and y left of the CG [m]."""
        a, b, h = self.cg_to_front, self.wheelbase - self.cg_to_front, self.track / 2
        return np.array([[a, h], [a, -h], [-b, h], [-b, -h]])

    @property
    def unsprung_mass(self) -> float:
        """Return the mass per corner on the slide joint, wheel included [kg]."""
        return self.upright_mass + self.wheel_mass

    def static_loads(self, g: float = G) -> np.ndarray:
        """Return the normal load per wheel at rest on a level road [N]."""
        a, b, w = self.cg_to_front, self.wheelbase - self.cg_to_front, self.mass * g / 2
        return np.array([w * b, w * b, w * a, w * a]) / self.wheelbase


# -- the MJCF builder ---------------------------------------------------------------------
def car_mjcf(p: CarParameters = CarParameters(), dt: float = 1e-3,
             gravity: Sequence[float] = (0.0, 0.0, -G), road: Any = None) -> str:
    """
    Return the car's MJCF (XML string), built for static equilibrium at rest.

    The chassis frame is level at ``cg_height`` with the car's CG at its origin; each
    wheel centre is at ``R0 - Fz/Cz`` (static deflection), each slide at q = 0 with its
    spring pre-loaded by the corner's sprung weight (``springref = -W_s / k``). Angles
    are radians (``<compiler angle="radian"/>``: MJCF's default is degrees). ``road``
    (a :class:`~tire_model_ros.wheel.road.Road`) adds its height field as the ``hfield``
    geom ``road_field`` (:func:`.roads.hfield_xml`; fill it with :func:`.roads.set_hfield`).
    """
    g = float(np.linalg.norm(gravity))
    loads = p.static_loads(g)
    mu = p.unsprung_mass
    xy = p.corner_positions
    z_w = p.wheel_radius - loads / p.tire_vertical_stiffness      # wheel centre heights
    h = p.cg_height
    m_s = p.mass - 4 * mu
    # sprung CoM (chassis frame) so that the total CG is at the chassis origin
    s = -mu * np.array([xy[:, 0].sum(), xy[:, 1].sum(), (z_w - h).sum()]) / m_s
    rel = np.column_stack([xy, z_w - h])
    unsprung = np.zeros(3)
    for i, r in enumerate(rel):
        # upright 0.2 each axis, wheel (0.7, I_w, 0.7), front knuckle 0.01
        own = np.array([0.9, 0.2 + p.wheel_inertia, 0.9]) + (0.01 if FRONT[i] else 0.0)
        unsprung += mu * np.array([r[1] ** 2 + r[2] ** 2, r[0] ** 2 + r[2] ** 2,
                                   r[0] ** 2 + r[1] ** 2]) + own
    total = np.array([p.roll_inertia, p.pitch_inertia, p.yaw_inertia])
    chassis_i = total - unsprung - m_s * np.array([s[1] ** 2 + s[2] ** 2,
                                                   s[0] ** 2 + s[2] ** 2,
                                                   s[0] ** 2 + s[1] ** 2])
    if not np.all(chassis_i > 0):
        raise ValueError(f'car inertias {total.tolist()} are smaller than the unsprung '
                         f'masses alone give: chassis would be {chassis_i.tolist()}')
    r0, lim = p.wheel_radius, p.steer_limit
    corners = []
    for i, name in enumerate(FOUR_WHEELS):
        axle = 0 if FRONT[i] else 1
        k, c = p.suspension_stiffness[axle], p.suspension_damping[axle]
        springref = -(loads[i] - mu * g) / k
        wheel = (f'<body name="{name}_wheel">'
                 f'<joint name="{name}_spin" type="hinge" axis="0 1 0"/>'
                 f'<inertial pos="0 0 0" mass="{p.wheel_mass}" '
                 f'diaginertia="0.7 {p.wheel_inertia} 0.7"/>'
                 f'<geom type="cylinder" size="{r0} 0.11" euler="{math.pi / 2} 0 0" '
                 f'contype="0" conaffinity="0" rgba="0.1 0.1 0.1 1" mass="0"/></body>')
        if FRONT[i]:
            wheel = (f'<body name="{name}_knuckle">'
                     f'<joint name="{name}_steer" type="hinge" axis="0 0 1" '
                     f'damping="{p.steer_damping}" range="{-lim} {lim}" limited="true"/>'
                     f'<inertial pos="0 0 0" mass="2" diaginertia="0.01 0.01 0.01"/>'
                     f'{wheel}</body>')
            upright = p.upright_mass - 2.0
        else:
            upright = p.upright_mass
        corners.append(
            f'<body name="{name}_suspension" pos="{xy[i, 0]} {xy[i, 1]} {z_w[i] - h}">'
            f'<joint name="{name}_slide" type="slide" axis="0 0 1" stiffness="{k}" '
            f'springref="{springref}" damping="{c}" limited="true" '
            f'range="{-p.suspension_travel} {p.suspension_travel}"/>'
            f'<inertial pos="0 0 0" mass="{upright}" diaginertia="0.2 0.2 0.2"/>'
            f'{wheel}</body>')
    actuators = ''.join(f'<position name="{n}_steer" joint="{n}_steer" '
                        f'kp="{p.steer_stiffness}" ctrlrange="{-lim} {lim}" '
                        'ctrllimited="true"/>'
                        for n, front in zip(FOUR_WHEELS, FRONT) if front)
    gx, gy, gz = gravity
    from .roads import hfield_xml
    field_asset, field_geom = hfield_xml(road)
    return (
        '<mujoco model="tire_model_ros_car"><compiler angle="radian"/>' + field_asset +
        f'<option timestep="{dt}" gravity="{gx} {gy} {gz}" integrator="implicitfast">'
        '<flag contact="disable"/></option>'
        '<worldbody>'
        '<geom name="road" type="plane" size="500 500 0.1" contype="0" conaffinity="0"/>'
        + field_geom +
        f'<body name="chassis" pos="0 0 {h}"><freejoint name="chassis"/>'
        f'<inertial pos="{s[0]} {s[1]} {s[2]}" mass="{m_s}" '
        f'diaginertia="{chassis_i[0]} {chassis_i[1]} {chassis_i[2]}"/>'
        '<geom type="box" size="2.0 0.8 0.25" pos="0 0 0.1" contype="0" conaffinity="0" '
        'rgba="0.6 0.1 0.1 0.5" mass="0"/>'
        '<site name="cg"/>'
        + ''.join(corners) +
        '</body></worldbody>'
        f'<actuator>{actuators}</actuator>'
        '<sensor><accelerometer name="accel" site="cg"/></sensor>'
        '</mujoco>')


# -- what the car exchanges ---------------------------------------------------------------
class WheelState(NamedTuple):
    """One wheel as a wheel link's ``nav_msgs/Odometry`` carries it (REP 103/105)."""

    name: str
    position: tuple[float, float, float]           #: wheel centre, world [m]
    orientation: tuple[float, float, float, float]  #: (x, y, z, w), world <- link
    linear_velocity: tuple[float, float, float]    #: centre velocity, link axes [m/s]
    angular_velocity: tuple[float, float, float]   #: link axes [rad/s]


class CarState(NamedTuple):
    """What a driver sees (heading axes in the road plane: x forward, y left)."""

    t: float                #: [s]
    position: np.ndarray    #: chassis frame origin (the CG at rest), world [m]
    yaw: float              #: heading of the chassis x axis [rad]
    u: float                #: forward speed [m/s]
    v: float                #: lateral (left) speed [m/s]
    yaw_rate: float         #: [rad/s]
    wheel_spin: np.ndarray  #: spin joint rates [rad/s], FOUR_WHEELS order
    steer: float            #: mean front steer angle [rad]


@dataclass(frozen=True)
class Controls:
    """Driver commands: road-wheel steer (positive left), torques per wheel (FOUR_WHEELS)."""

    steer: float = 0.0
    drive: Sequence[float] = (0.0, 0.0, 0.0, 0.0)  #: [N m], positive drives forward
    brake: Sequence[float] = (0.0, 0.0, 0.0, 0.0)  #: brake capacity B >= 0 [N m]


Wrench = tuple[Sequence[float], Sequence[float]]
#: ``source(t, states)`` -> one (force, torque) a wheel, world axes, at the wheel centres
WrenchCall = Callable[[float, Sequence[WheelState]], Sequence[Wrench]]


def grade_gravity(grade: float, g: float = G) -> tuple[float, float, float]:
    """Return gravity in the world frame for a road rising along +x by ``grade`` = tan."""
    th = math.atan(grade)
    return (-g * math.sin(th), 0.0, -g * math.cos(th))


# -- the stepping car ---------------------------------------------------------------------
class MujocoCar:
    """The MuJoCo model and data of the car, and one closed-loop step."""

    def __init__(self, params: CarParameters = CarParameters(), dt: float = 1e-3,
                 gravity: Sequence[float] = (0.0, 0.0, -G), road: Any = None) -> None:
        mj = require_mujoco()
        self.params = params
        self.dt = dt
        self.road = road
        self.xml = car_mjcf(params, dt, gravity, road)
        self.model = mj.MjModel.from_xml_string(self.xml)
        from .roads import set_hfield
        set_hfield(self.model, road)
        self.data = mj.MjData(self.model)
        m = self.model

        def body(n: str) -> int:
            return mj.mj_name2id(m, mj.mjtObj.mjOBJ_BODY, n)

        def joint(n: str) -> int:
            return mj.mj_name2id(m, mj.mjtObj.mjOBJ_JOINT, n)

        self.chassis = body('chassis')
        self.wheel_bodies = [body(f'{n}_wheel') for n in FOUR_WHEELS]
        self.spin_dofs = [int(m.jnt_dofadr[joint(f'{n}_spin')]) for n in FOUR_WHEELS]
        self.slide_dofs = [int(m.jnt_dofadr[joint(f'{n}_slide')]) for n in FOUR_WHEELS]
        self.slide_qpos = [int(m.jnt_qposadr[joint(f'{n}_slide')]) for n in FOUR_WHEELS]
        steered = [n for n, front in zip(FOUR_WHEELS, FRONT) if front]
        self.steer_qpos = [int(m.jnt_qposadr[joint(f'{n}_steer')]) for n in steered]
        self.steer_act = [mj.mj_name2id(m, mj.mjtObj.mjOBJ_ACTUATOR, f'{n}_steer')
                          for n in steered]
        self._vel = np.zeros(6)
        self.total_mass = float(m.body_subtreemass[self.chassis])

    def reset(self, speed: float = 0.0, drop_height: float = 0.0,
              gravity: Sequence[float] | None = None, yaw_rate: float = 0.0,
              lateral_speed: float = 0.0, steer: float = 0.0) -> None:
        """
        Put the car at its rest position (raised by ``drop_height``), rolling at ``speed``.

        ``yaw_rate`` [rad/s], ``lateral_speed`` (of the CG, left) [m/s] and the front
        ``steer`` [rad] start it turning; every wheel then spins at its centre's speed
        along its heading over its rolling radius (no longitudinal slip).
        """
        mj = mujoco
        if gravity is not None:
            self.model.opt.gravity[:] = gravity
        mj.mj_resetData(self.model, self.data)
        d, p = self.data, self.params
        d.qpos[2] += drop_height
        d.qvel[0], d.qvel[1], d.qvel[5] = speed, lateral_speed, yaw_rate
        d.qpos[self.steer_qpos] = steer
        g = float(np.linalg.norm(self.model.opt.gravity))
        deflection = p.static_loads(g) / p.tire_vertical_stiffness
        for i, dof in enumerate(self.spin_dofs):
            x, y = p.corner_positions[i]
            vx, vy = speed - yaw_rate * y, lateral_speed + yaw_rate * x
            delta = steer if FRONT[i] else 0.0
            forward = vx * math.cos(delta) + vy * math.sin(delta)
            d.qvel[dof] = forward / (p.wheel_radius - p.rolling_radius_factor * deflection[i])
        self.model.dof_damping[self.spin_dofs] = 0.0
        mj.mj_forward(self.model, d)

    def wheel_states(self) -> list[WheelState]:
        """Return each wheel's state (valid after ``mj_step1`` or ``mj_forward``)."""
        mj, m, d, out, vel = mujoco, self.model, self.data, [], self._vel
        xbody = mj.mjtObj.mjOBJ_XBODY
        for name, b in zip(FOUR_WHEELS, self.wheel_bodies):
            mj.mj_objectVelocity(m, d, xbody, b, vel, 1)   # [angular, linear], body axes
            w, x, y, z = d.xquat[b].tolist()
            a0, a1, a2, v0, v1, v2 = vel.tolist()
            out.append(WheelState(name, tuple(d.xpos[b].tolist()), (x, y, z, w),
                                  (v0, v1, v2), (a0, a1, a2)))
        return out

    def car_state(self) -> CarState:
        """Return the driver's view of the car (valid after ``mj_step1``)."""
        mj, m, d = mujoco, self.model, self.data
        mj.mj_objectVelocity(m, d, mj.mjtObj.mjOBJ_XBODY, self.chassis, self._vel, 0)
        rot = d.xmat[self.chassis].reshape(3, 3)
        yaw = math.atan2(rot[1, 0], rot[0, 0])
        c, s = math.cos(yaw), math.sin(yaw)
        vel = self._vel[3:]                 # at the chassis frame origin, world axes
        return CarState(float(d.time), d.xpos[self.chassis].copy(), yaw,
                        float(c * vel[0] + s * vel[1]), float(-s * vel[0] + c * vel[1]),
                        float(self._vel[2]), d.qvel[self.spin_dofs].copy(),
                        float(np.mean(d.qpos[self.steer_qpos])))

    def acceleration(self) -> np.ndarray:
        """Return the chassis CG acceleration in world axes [m/s^2] (after ``mj_step2``)."""
        rot = self.data.xmat[self.chassis].reshape(3, 3)
        return rot @ self.data.sensordata[:3] + self.model.opt.gravity

    def apply(self, controls: Controls, wrenches: Sequence[Wrench],
              spin_damping: Sequence[float]) -> None:
        """Set tire wrenches, steer target, drive and brake torques for the next mj_step2."""
        m, d = self.model, self.data
        for b, (force, torque) in zip(self.wheel_bodies, wrenches):
            d.xfrc_applied[b, :3] = force
            d.xfrc_applied[b, 3:] = torque
        d.ctrl[self.steer_act] = controls.steer
        w_s = self.params.brake_smoothing
        for i, dof in enumerate(self.spin_dofs):
            omega = d.qvel[dof]
            cap = max(controls.brake[i], 0.0)
            x = abs(omega) / w_s
            # the brake's secant slope B tanh(x)/(x omega_s), its series at small x
            secant = math.tanh(x) / x if x > 1e-4 else 1.0 - x * x / 3.0
            # mj_step1 already added the damper force -D_old omega with last step's D;
            # cancel it exactly, so that only the implicit part with the new D remains.
            d.qfrc_applied[dof] = (controls.drive[i] - cap * math.tanh(omega / w_s)
                                   - d.qfrc_damper[dof])
            m.dof_damping[dof] = cap / w_s * secant + max(spin_damping[i], 0.0)

    def step(self, controls: Callable[[float, CarState], Controls], source: Any
             ) -> tuple[CarState, Controls]:
        """
        Advance one time step in closed loop; return the state and the controls used.

        ``controls(t, state)`` is the driver; ``source(t, wheel_states)`` returns the four
        wheel-centre wrenches in world axes and may have ``spin_damping()`` (per wheel,
        -dT_spin/d(omega) [N m s/rad]) for the implicit spin.
        """
        mj = mujoco
        mj.mj_step1(self.model, self.data)
        state = self.car_state()
        used = controls(state.t, state)
        wrenches = source(state.t, self.wheel_states())
        damping = source.spin_damping() if hasattr(source, 'spin_damping') else (0.0,) * 4
        self.apply(used, wrenches, damping)
        mj.mj_step2(self.model, self.data)
        return state, used


__all__ = ['CarParameters', 'CarState', 'Controls', 'INSTALL_HINT', 'MujocoCar',
           'MujocoUnavailable', 'WheelState', 'Wrench', 'WrenchCall', 'car_mjcf',
           'grade_gravity', 'require_mujoco']
