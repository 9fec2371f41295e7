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
"$BIN/tire_force_node" --ros-args -r __node:=front_tires --params-file config/passenger_car.yaml \
    "${STATE_MODE[@]}" "${ROAD_TIRES[@]}" > out/front_tires.log 2>&1 &
FRONT=$!
"$BIN/tire_force_node" --ros-args -r __node:=rear_tires --params-file config/passenger_car.yaml \
    "${STATE_MODE[@]}" "${ROAD_TIRES[@]}" > out/rear_tires.log 2>&1 &
REAR=$!
stop_tire_nodes() {
    kill -INT "$FRONT" "$REAR" 2>/dev/null || true
    wait "$FRONT" "$REAR" 2>/dev/null || true
}
trap stop_tire_nodes EXIT
"$BIN/mujoco_sim_node" --ros-args -p maneuver:="$MANEUVER" -p tire:=goodyear_p225_60r16 \
    -p bag:="out/demo_${MANEUVER}" -p plot:="out/demo_${MANEUVER}.png" "${ROAD_SIM[@]}"
