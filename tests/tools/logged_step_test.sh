# examples/logged_step/Makefile: one planning step from the repo's
# ICL-NUIM frames (map-build --level .. traj-opt). Every file is made, info
# reads each of them, and the numbers say the step planned something real:
# an 11-frame sequence, a route with a branch, a path of the planned length
# starting at POSE, a camera trajectory over the same time span.
source "$TS_LIB_SH"
command -v make >/dev/null || { echo "make not installed: skipped"; exit 0; }
command -v jq >/dev/null || { echo "jq not installed: skipped"; exit 0; }
make -s -C "$TS_SOURCE/examples/logged_step" BIN="$TS_BIN" OUT="$WORK/out" \
  >"$WORK/make.log" 2>&1 || { cat "$WORK/make.log"; fail "make failed"; }
for f in map.ot floor.yaml prev.tfield key.tfield topo_raw.json \
         topo_raw_gain.json key_simplified.tfield simplify.json seq.tfield \
         topo.json topo_gain.json route.json path.tum events.json camera.tum \
         traj_opt.json step_info.json field.png; do
  [ -s "$WORK/out/$f" ] || fail "no $f"
done
python3 - "$WORK/out" <<'PY' || fail "step numbers"
import json, sys
out = sys.argv[1]
info = {d["path"].rsplit("/", 1)[1]: d
        for d in json.load(open(out + "/step_info.json"))}
assert info["seq.tfield"]["frames"] == 11, info["seq.tfield"]["frames"]
assert info["seq.tfield"]["times"][0] == 0 and info["seq.tfield"]["times"][-1] == 4
assert info["key.tfield"]["non_finite_cells"] == 0
route = json.load(open(out + "/route.json"))
assert not route["terminate"] and route["branch"] >= 0, route
path = [list(map(float, l.split())) for l in open(out + "/path.tum")
        if l.strip() and not l.startswith("#")]
assert abs(path[0][1] - 1.0) < 1e-6 and abs(path[0][2] - 0.5) < 1e-6, path[0]
assert abs(path[0][0] - 2.0) < 1e-9, path[0][0]       # frame 5 of 0.4 s
assert abs(info["path.tum"]["path_length_m"] - 0.36) < 1e-3  # 3 sub-steps
events = json.load(open(out + "/events.json"))["events"]
assert events[0]["type"] == "route_branch", events[0]
cam = info["camera.tum"]
assert cam["poses"] >= 10 and abs(cam["first_time"] - 2.0) < 1e-9, cam
assert abs(cam["last_time"] - info["path.tum"]["last_time"]) < 0.5, cam
report = json.load(open(out + "/traj_opt.json"))
assert report, report
PY
pass "one planning step from the ICL-NUIM frames through every stage tool"
finish
