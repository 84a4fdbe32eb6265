# examples/map_pipeline/Makefile on the repo's ICL-NUIM frames (camera
# profile by name, --floor auto): every file is made, map-project found the
# floor below the cameras, and info reads the outputs.
source "$TS_LIB_SH"
command -v make >/dev/null || { echo "make not installed: skipped"; exit 0; }
make -s -C "$TS_SOURCE/examples/map_pipeline" BIN="$TS_BIN" OUT="$WORK/out" \
  >"$WORK/make.log" 2>&1 || { cat "$WORK/make.log"; fail "make failed"; }
for f in map.ot floor.yaml floor.pgm floor.png info.json map_build.json \
         map_project.json; do
  [ -s "$WORK/out/$f" ] || fail "no $f"
done
python3 - "$WORK/out" <<'PY' || fail "summaries"
import json, sys
out = sys.argv[1]
b = json.load(open(out + "/map_build.json"))
assert b["frames_used"] == 5, b["frames_used"]
f = json.load(open(out + "/map_project.json"))["floor"]
assert f["mode"] == "auto", f
# "+y up" keeps the ICL cameras near z = 0 (y in [-0.43, 0.23]); the
# living-room floor lies 1 to 2 m below them, nearly level.
assert -2.2 < f["floor_z"] < -1.0, f["floor_z"]
assert f["tilt_deg"] < 2.0, f["tilt_deg"]
assert 0.05 <= f["epsilon"] <= 0.3, f["epsilon"]
json.load(open(out + "/info.json"))
PY
pass "map pipeline on ICL-NUIM with --camera icl-nuim and --floor auto"
finish
