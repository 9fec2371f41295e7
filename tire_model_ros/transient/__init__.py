"""
Transient slip for every tire model, through the model's ``slip_properties``.

The relaxation model and its rules (:mod:`.relaxation`), the stateful evaluator
``TransientTire`` (:mod:`.tire`) and the per-wheel stage of the serving layer
(:mod:`.wheel_stage`). It imports :mod:`tire_model_ros.core` and
:mod:`tire_model_ros.wheel`.
"""
