#!/usr/bin/env bash
# scripts/cluster/experiment.sbatch run by a real Slurm (docs/cluster.md,
# "The single-node check"): a one-node Slurm started by
# scripts/cluster/start-slurm, the study exp2 2 7 submitted as a job array of
# two shards, the merge as a job that depends on it; the merged trials.csv
# and manifest.json must be the unsharded study's, byte for byte.
#
# usage: slurm_test.sh SOURCE_DIR HAPTICBOARD
# Exit status: 0 passed, 77 skipped (Slurm did not come up within a minute),
# anything else failed. Slurm is stopped on every way out.
set -euo pipefail

# bounds on the waits, well inside the ctest TIMEOUT so that the cleanup runs
readonly kStudyWait_s=120
readonly kJobsWait_s=180
readonly kSkip=77

src=$(cd "${1:?source dir}" && pwd)
bin=${2:?hapticboard binary}
work=$(mktemp -d "${TMPDIR:-/tmp}/hb-slurm-test.XXXXXX")
chmod 0755 "$work" # munged's socket below it must be reachable by all
state="$work/slurm"
export SLURM_CONF="$state/slurm.conf"
export HAPTICBOARD="$bin"

cleanup() {
  local status=$?
  "$src/scripts/cluster/stop-slurm" "$state" || true
  if [ "$status" -eq 0 ] || [ "$status" -eq "$kSkip" ]; then
    rm -rf "$work"
  else
    echo "slurm test: left $work for a look (logs in $state)" >&2
  fi
}
trap cleanup EXIT
trap 'exit 143' TERM INT

# what a failed job left: its output and Slurm's view of it
show_jobs() {
  for f in "$work"/*.out; do
    [ -f "$f" ] && { echo "--- $f"; cat "$f"; }
  done
  for job in "$@"; do scontrol -o show job "$job" 2>&1 || true; done
  tail -n 20 "$state/slurmctld.log" "$state/slurmd.log" 2>/dev/null || true
}

die() {
  echo "slurm test: FAILED: $*" >&2
  show_jobs "${jobs_shown[@]}" >&2
  exit 1
}

start() {
  local t0=$SECONDS status=0
  "$src/scripts/cluster/start-slurm" "$state" >/dev/null || status=$?
  if [ "$status" -eq 3 ]; then
    echo "slurm test: SKIPPED: Slurm did not come up within a minute (start-slurm said why above)"
    exit "$kSkip"
  fi
  [ "$status" -eq 0 ] || die "start-slurm exited $status"
  echo "slurm test: Slurm up in $((SECONDS - t0)) s"
}

# JOB's lines in squeue while it is pending or running, within the bound
wait_gone() {
  local job=$1 t0=$SECONDS
  while [ -n "$(squeue -h -j "$job" -o %i 2>/dev/null || true)" ]; do
    [ $((SECONDS - t0)) -lt "$kJobsWait_s" ] || die "job $job still queued after ${kJobsWait_s} s"
    sleep 1
  done
}

# every JobState of JOB (each array task's) is COMPLETED
completed() {
  local states
  states=$(scontrol -o show job "$1" | grep -o 'JobState=[A-Z_]*' | sort -u)
  [ "$states" = "JobState=COMPLETED" ] || die "job $1 ended as: $(echo "$states" | tr '\n' ' ')"
}

submit_and_wait() {
  local t0=$SECONDS array merge
  # the sbatch script asks 2 CPUs a task; a node with fewer gets what it has
  local cpus=()
  [ "$(nproc)" -ge 2 ] || cpus=(--cpus-per-task=1)
  array=$(cd "$work" && sbatch --parsable "${cpus[@]}" --array=1-2 \
    "$src/scripts/cluster/experiment.sbatch" exp2 2 7 "$work/study")
  merge=$(cd "$work" && sbatch --parsable --dependency="afterok:$array" \
    --output="$work/merge-%j.out" --wrap \
    "'$bin' merge --out '$work/study/merged' '$work/study/shard-1' '$work/study/shard-2'")
  jobs_shown=("$array" "$merge")
  wait_gone "$array"
  completed "$array"
  wait_gone "$merge"
  completed "$merge"
  echo "slurm test: array job $array and merge job $merge done in $((SECONDS - t0)) s"
}

same_bytes() {
  cmp "$work/whole/$1" "$work/study/merged/$1" || die "merged $1 differs from the unsharded study's"
}

main() {
  jobs_shown=()
  start
  timeout "$kStudyWait_s" "$bin" experiment --design exp2 --subjects 2 --seed 7 \
    --out "$work/whole" >"$work/whole.out" 2>&1 || die "the unsharded study failed"
  submit_and_wait
  same_bytes trials.csv
  same_bytes manifest.json
  echo "slurm test: passed in $SECONDS s"
}

main
