# Shared helpers for the shell end-to-end tests (sourced via $TS_LIB_SH).
# Environment from CMake: TS_BIN (build/bin), TS_DATA (tests/data),
# TS_SOURCE (source tree). Each test gets a private $WORK folder.
set -u
WORK=$(mktemp -d "${TMPDIR:-/tmp}/tensorscan_e2e.XXXXXX")
trap 'chmod -R u+w "$WORK" 2>/dev/null; rm -rf "$WORK"' EXIT
failures=0
fail() { echo "FAIL: $*" >&2; failures=$((failures + 1)); }
pass() { echo "ok: $*"; }
# A command prefix expect_error runs the tool under (empty: none), e.g.
# WRAP=("${FULL_DISK[@]}") or WRAP=("${NO_DAC[@]}") below.
WRAP=()
# Runs a command with a file size limit of 16 KiB: a write beyond it fails
# with EFBIG as on a full disk (the tools ignore SIGXFSZ).
FULL_DISK=(bash -c 'ulimit -f 16 && exec "$@"' full-disk)
# Runs a command without the capabilities that let root write into a
# read-only folder (nothing when not root): a chmod a-w folder then refuses
# writes as it does for any user.
NO_DAC=()
if [ "$(id -u)" -eq 0 ]; then
  NO_DAC=(setpriv --bounding-set=-dac_override,-dac_read_search
          --inh-caps=-dac_override,-dac_read_search)
fi
# expect_error <tool> <expected-exit> <output-file-that-must-not-exist> -- args...
# Runs the tool (under "${WRAP[@]}"), checks the exit status, that stderr is
# exactly one line of the form "<tool>: error: ..." and that the output file
# was not created.
expect_error() {
  local tool=$1 code=$2 out=$3; shift 4
  local err="$WORK/stderr.txt" status
  "${WRAP[@]}" "$TS_BIN/$tool" "$@" >/dev/null 2>"$err"; status=$?
  [ "$status" -eq "$code" ] || fail "$tool $*: exit $status, expected $code"
  [ "$(wc -l <"$err")" -eq 1 ] || fail "$tool $*: stderr has $(wc -l <"$err") lines: $(cat "$err")"
  grep -q "^$tool: error: " "$err" || fail "$tool $*: stderr is '$(cat "$err")'"
  [ -z "$out" ] || [ ! -e "$out" ] || fail "$tool $*: left output $out"
  ls -a "$(dirname "${out:-$WORK/x}")" | grep -q '\.tmp\.' && fail "$tool $*: left a temporary file"
  pass "$tool $* -> $code: $(cat "$err")"
}
# write_room_obj FILE: a 4 x 3 m room as a Wavefront OBJ, floor frame: the
# floor [0, 4] x [0, 3] at z = 0 and four walls 2.5 m high, no ceiling.
write_room_obj() {
  cat >"$1" <<'OBJ'
v 0 0 0
v 4 0 0
v 4 3 0
v 0 3 0
v 0 0 2.5
v 4 0 2.5
v 4 3 2.5
v 0 3 2.5
f 1 2 3 4
f 1 2 6 5
f 2 3 7 6
f 3 4 8 7
f 4 1 5 8
OBJ
}
finish() {
  if [ "$failures" -ne 0 ]; then echo "$failures failure(s)"; exit 1; fi
  echo "all checks passed"; exit 0
}
