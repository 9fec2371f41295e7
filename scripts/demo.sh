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
# a maneuver on a road of its own: the tire nodes and the car read the same files
ROAD=$("$BIN/python" -m tire_model_ros.demo.road_files "$MANEUVER" "out/road_${MANEUVER}")
ROAD_TIRES=() ROAD_SIM=()
if [ -n "$ROAD" ]; then
    ROAD_TIRES=(--params-file "$ROAD") ROAD_SIM=(-p road_params:="$ROAD")
fi
if [ "$MANEUVER" = parking ]; then
    # a Magic Formula tire with turn slip (MFeval's MF 6.1 example) on all four wheels, its
    # low-speed model off (evaluation_mode 212) so that the parking torque acts at a
    # standstill; the rear tires' Salaani override of passenger_car.yaml does not apply
    SIM_TIRE=test/data/magic_formula/tir/MagicFormula61_Parameters.tir
    STATE_MODE+=(-p tire_file:="$SIM_TIRE" -p tire.evaluation_mode:=212 -p turn_slip:=true)
    REAR_PARAMS=(-p "wheels:=[rear_left, rear_right]" -p "wheel_sides:=[left, right]")
fi
"$BIN/tire_force_node" --ros-args -r __node:=front_tires "${FRONT_PARAMS[@]}" \
    "${STATE_MODE[@]}" "${ROAD_TIRES[@]}" > out/front_tires.log 2>&1 &
FRONT=$!
"$BIN/tire_force_node" --ros-args -r __node:=rear_tires "${REAR_PARAMS[@]}" \
    "${STATE_MODE[@]}" "${ROAD_TIRES[@]}" > out/rear_tires.log 2>&1 &
REAR=$!
stop_tire_nodes() {
    kill -INT "$FRONT" "$REAR" 2>/dev/null || true
    wait "$FRONT" "$REAR" 2>/dev/null || true
}
trap stop_tire_nodes EXIT
# a .tir tire declares some 240 parameters: poll until both nodes serve (at most 2 min)
for _ in $(seq 1 240); do
    [ "$(grep -l '\] serving ' out/front_tires.log out/rear_tires.log | wc -l)" = 2 ] && break
    sleep 0.5
done
"$BIN/mujoco_sim_node" --ros-args -p maneuver:="$MANEUVER" -p tire:="$SIM_TIRE" \
    -p bag:="out/demo_${MANEUVER}" -p plot:="out/demo_${MANEUVER}.png" "${ROAD_SIM[@]}"
