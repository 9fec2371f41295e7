"""
The wheel: from a wheel's state to the tire model's inputs, and its wrench back.

What Chrono's ``ChTire`` and ``ChForceElementTire`` do for every model: the contact
kinematics (:mod:`.kinematics`), the road under the wheel (:mod:`.road`), the load from
the deflection (:mod:`.vertical_load`), rolling resistance (:mod:`.rolling_resistance`),
the low-speed fade (:mod:`.low_speed`), turn slip (:mod:`.turn_slip`), state in and
wrench out (:mod:`.wheel_state`). Model-agnostic: it imports only
:mod:`tire_model_ros.core`, where the wheel names and sides
(:mod:`tire_model_ros.core.wheels`) and the example car's load transfer
(:mod:`tire_model_ros.core.load_transfer`) live, since io's scenarios (rank 1, beside
this layer) need them too.
"""
