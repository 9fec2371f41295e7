#!/usr/bin/env bash
# make demo: the MuJoCo car in closed loop with two tire nodes over DDS. The tire nodes
# (front_tires, rear_tires of config/passenger_car.yaml) run with input: state: each wheel
# link's state (nav_msgs/Odometry) in, the wrench at its centre out; mujoco_sim_node steps
# the car in lockstep with them. A summary, the state bag and a plot go to out/.
# Usage: scripts/demo.sh [MANEUVER]  (default braking_in_turn; mujoco_sim_node --help
#        lists the maneuvers)
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=${VENV:-.venv}/bin
MANEUVER=${1:-braking_in_turn}
# TIRE=path.tir (or a tire YAML, or a preset name): the tire of all four wheels, in the
# tire nodes (tire_file) and the car (tire); default the Goodyear preset (docs/demo.md)
TIRE=${TIRE:-}
# (the same tire front and rear: passenger_car.yaml's rear grip change is a Salaani one)
if [ -n "$TIRE" ]; then
    if [ -f "$TIRE" ]; then SIM_TIRE=$(realpath "$TIRE"); TIRE_ARG=tire_file:=$SIM_TIRE
    else SIM_TIRE=$TIRE; TIRE_ARG=tire_preset:=$TIRE; fi
    FRONT_PARAMS=(-p "$TIRE_ARG" -p "wheels:=[front_left,front_right]" -p "wheel_sides:=[left,right]")
    REAR_PARAMS=(-p "$TIRE_ARG" -p "wheels:=[rear_left,rear_right]" -p "wheel_sides:=[left,right]")
else
    SIM_TIRE=goodyear_p225_60r16
    FRONT_PARAMS=(--params-file config/passenger_car.yaml)
    REAR_PARAMS=(--params-file config/passenger_car.yaml)
fi
. scripts/domain_id.sh
mkdir -p out
rm -rf "out/demo_${MANEUVER}"
STATE_MODE=(-p input:=state -p load_source:=deflection -p wrench_frame:=world)
"$BIN/tire_force_node" --ros-args -r __node:=front_tires "${FRONT_PARAMS[@]}" \
    "${STATE_MODE[@]}" > out/front_tires.log 2>&1 &
FRONT=$!
"$BIN/tire_force_node" --ros-args -r __node:=rear_tires "${REAR_PARAMS[@]}" \
    "${STATE_MODE[@]}" > out/rear_tires.log 2>&1 &
REAR=$!
stop_tire_nodes() {
    kill -INT "$FRONT" "$REAR" 2>/dev/null || true
    wait "$FRONT" "$REAR" 2>/dev/null || true
}
trap stop_tire_nodes EXIT
"$BIN/mujoco_sim_node" --ros-args -p maneuver:="$MANEUVER" -p tire:="$SIM_TIRE" \
    -p bag:="out/demo_${MANEUVER}" -p plot:="out/demo_${MANEUVER}.png"
