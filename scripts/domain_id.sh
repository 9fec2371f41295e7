# Sourced by the demo and run scripts: pick a ROS_DOMAIN_ID of this run's own when none is
# set, so that two runs on one machine (a `make run` left up, another user's demo) do not
# answer each other's messages. Prints first, on stderr, the line to paste into another
# terminal to reach this run (`make run DOMAIN=0` or ROS_DOMAIN_ID=0 chooses the domain).
if [ -z "${ROS_DOMAIN_ID:-}" ]; then
    export ROS_DOMAIN_ID=$(( ($$ % 100) + 1 ))
    how="picked for this run; set ROS_DOMAIN_ID or DOMAIN=N to choose one"
else
    how="as set"
fi
export ROS_AUTOMATIC_DISCOVERY_RANGE=${ROS_AUTOMATIC_DISCOVERY_RANGE:-LOCALHOST}
echo "ROS_DOMAIN_ID=$ROS_DOMAIN_ID ($how). To reach this run from another terminal, paste:" >&2
echo "    export ROS_DOMAIN_ID=$ROS_DOMAIN_ID ROS_AUTOMATIC_DISCOVERY_RANGE=$ROS_AUTOMATIC_DISCOVERY_RANGE" >&2
