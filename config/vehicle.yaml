# The demonstration car of vehicle_sim_node (SI units): a mid-size passenger car.
vehicle:
  mass: 1500.0            # [kg]
  yaw_inertia: 2500.0     # [kg m^2]
  wheelbase: 2.7          # [m]
  cg_to_front: 1.2        # [m]
  track: 1.55             # [m]
  cg_height: 0.55         # [m]
  wheel_radius: 0.31      # [m]
  wheel_inertia: 1.2      # [kg m^2] per wheel
  front_roll_share: 0.55  # share of lateral load transfer taken by the front axle
  slip_speed_floor: 2.0   # [m/s] low-speed rule of the slip denominators
  tire_slip_stiffness: 200000.0  # [N] dFx/dkappa used by the implicit wheel-spin step
