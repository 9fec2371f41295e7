# Default parameters of tire_force_node (`make run`): four wheels, one tire.
# Every tire.* key of config/tires/*.yaml can be overridden here, e.g.
#   tire:
#     friction: {y: {peak: 1.1}}
/**/tire_force_node:
  ros__parameters:
    wheels: [front_left, front_right, rear_left, rear_right]
    wheel_sides: [left, right, left, right]
    tire_preset: default
    axis_convention: iso
    frame_id_template: "{wheel}_tire"
    max_load_age: 0.1
    road_friction_scale: 1.0
    diagnostics_period: 1.0
