#!/usr/bin/env bash
# One fuzz target under ctest (tests/fuzz/CMakeLists.txt):
#   run-target.sh replay BIN NAME SRC WORK          every regression input once
#   run-target.sh run    BIN NAME SRC WORK SECONDS  fuzz from the seeds for SECONDS
# Exits non-zero when the target crashes, leaks, times out or trips a sanitizer;
# the input that did it is left in WORK/NAME/.
set -euo pipefail
mode=$1 bin=$2 name=$3 src=$4 work=$5
out="$work/$name"
mkdir -p "$out"

case $name in
  datagram) dict=$src/dict/datagram.dict ;;
  stylus_script | frame_states) dict=$src/dict/csv.dict ;;
  *) dict=$src/dict/json.dict ;;
esac
common=(-rss_limit_mb=2048 -timeout=10 "-artifact_prefix=$out/" "-dict=$dict")

regression=$src/regression/$name
if [ "$mode" = replay ]; then
  shopt -s nullglob
  inputs=("$regression"/*)
  if [ ${#inputs[@]} -eq 0 ]; then
    echo "fuzz_$name: no regression inputs"
    exit 0
  fi
  exec "$bin" "${common[@]}" "${inputs[@]}"
fi

seconds=$6
rm -rf "$out/corpus"
mkdir -p "$out/corpus"
dirs=("$out/corpus" "$src/corpus/$name")
[ -d "$regression" ] && dirs+=("$regression")
exec "$bin" "${common[@]}" -max_total_time="$seconds" -print_final_stats=1 "${dirs[@]}"
