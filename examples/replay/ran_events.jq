# The events of the parts of the sub-step pathlines the robot ran (explore's
# rule): the files' events up to each sub-step's end time ($ends, one per
# file), and every enters_unknown event whatever its time (traj-opt looks
# there first), in one events.json sorted by time (stable: ties keep the
# files' order, as explore's std::stable_sort). Read with jq -s.
.[0] + {events: ([range(0; length) as $k | .[$k].events[]
                  | select(.time <= $ends[$k] + 1e-9
                           or .type == "enters_unknown")] | sort_by(.time))}
