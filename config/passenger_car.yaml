# A passenger car with different front and rear tire setups: two nodes, one file.
# The /**/ prefix matches the nodes in any namespace (one per vehicle, say).
# ros2 launch tire_model_ros passenger_car.launch.py
# or: ros2 run tire_model_ros tire_force_node --ros-args -r __node:=front_tires \
#       --params-file config/passenger_car.yaml
/**/front_tires:
  ros__parameters:
    wheels: [front_left, front_right]
    wheel_sides: [left, right]
    tire_preset: goodyear_p225_60r16
    axis_convention: iso
    max_load_age: 0.1
/**/rear_tires:
  ros__parameters:
    wheels: [rear_left, rear_right]
    wheel_sides: [left, right]
    tire_preset: goodyear_p225_60r16
    axis_convention: iso
    max_load_age: 0.1
    # the rear tires run 10 % less lateral grip (a worn set)
    tire:
      friction:
        y:
          peak: 1.0735582
