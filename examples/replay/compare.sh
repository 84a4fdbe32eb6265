#!/usr/bin/env bash
# Compares a replay (OUT of the Makefile) with the explore step log it
# replayed: every replayed file against the logged one, byte for byte
# except for the provenance, which names the tool that wrote the file:
#   .ot, .tfield, .yaml, .tum: the lines that do not hold the provenance
#     ("# provenance:" / "PROVENANCE " / "# " comments of TUM files);
#   .pgm: all bytes; .json: the JSON values without "provenance" (jq -S),
#     since jq merged events.json and writers' layouts may differ.
# Prints one line per differing file and exits 1 when any differs.
#   compare.sh LOG OUT
set -u
log=$1 out=$2
bad=0 same=0
strip() {  # file -> its content without provenance lines
  case $1 in
    *.json) jq -S 'del(.provenance)' "$1" ;;
    *.tum) grep -av '^#' "$1" ;;
    *.pgm) cat "$1" ;;
    *) grep -av '^# provenance:\|^PROVENANCE ' "$1" ;;
  esac
}
for f in $(cd "$out" && find . -type f ! -name '*.tmp' ! -name 'prev*.tfield' | sort); do
  if [ ! -e "$log/$f" ]; then echo "only in the replay: $f"; bad=$((bad + 1)); continue; fi
  if cmp -s <(strip "$log/$f") <(strip "$out/$f"); then
    same=$((same + 1))
  else
    echo "differs: $f"; bad=$((bad + 1))
  fi
done
echo "$same files equal, $bad differ"
[ "$bad" -eq 0 ]
