#!/usr/bin/env bash
# make demo: the tire nodes (front and rear, config/passenger_car.yaml) and the vehicle
# node as separate processes over DDS; one maneuver; a summary, a bag and a plot in out/.
# Usage: scripts/demo.sh [MANEUVER]  (step_steer, constant_radius, braking, braking_lockup,
#        braking_in_turn; default braking_in_turn)
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=${VENV:-.venv}/bin
MANEUVER=${1:-braking_in_turn}
export ROS_AUTOMATIC_DISCOVERY_RANGE=${ROS_AUTOMATIC_DISCOVERY_RANGE:-LOCALHOST}
mkdir -p out
rm -rf "out/demo_${MANEUVER}"
"$BIN/tire_force_node" --ros-args -r __node:=front_tires --params-file config/passenger_car.yaml \
    > out/front_tires.log 2>&1 &
FRONT=$!
"$BIN/tire_force_node" --ros-args -r __node:=rear_tires --params-file config/passenger_car.yaml \
    > out/rear_tires.log 2>&1 &
REAR=$!
stop_tire_nodes() {
    kill -INT "$FRONT" "$REAR" 2>/dev/null || true
    wait "$FRONT" "$REAR" 2>/dev/null || true
}
trap stop_tire_nodes EXIT
"$BIN/vehicle_sim_node" --ros-args -p maneuver:="$MANEUVER" -p vehicle_file:=config/vehicle.yaml \
    -p bag:="out/demo_${MANEUVER}" -p plot:="out/demo_${MANEUVER}.png"
