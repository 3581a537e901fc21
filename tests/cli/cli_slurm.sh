#!/usr/bin/env bash
# cli.slurm: a sharded bake through a real Slurm. Brings up a single-node cluster on localhost
# (tools/slurm/local-cluster: munged, slurmctld, slurmd, state in SCRATCH), bakes a font as a
# 4-task job array plus a dependent merge (tools/slurm/noc-slurm-bake --wait), and checks the
# merged pack is the one-process bake byte for byte, that noc-slurm-status reports every task
# COMPLETED, that a bad invocation submits nothing, and that a failing slice fails the bake
# (merge cancelled, non-zero exit). The cluster is always stopped, whatever fails.
#
#   tests/cli/cli_slurm.sh NOC FONT SCRATCH
#
# Needs Debian's slurm-wlm and munge (tools/setup.sh installs them).
set -euo pipefail
export PATH="$PATH:/usr/sbin:/sbin" # munged, slurmctld and slurmd, for users whose PATH has no sbin

fail() { echo "cli.slurm: FAIL: $*" >&2; exit 1; }
[ $# -eq 3 ] || { echo "usage: $0 NOC FONT SCRATCH" >&2; exit 2; }
[ -x "$1" ] || fail "$1 is not an executable"
[ -f "$2" ] || fail "font $2 not found"
NOC=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
FONT_IN=$(cd "$(dirname "$2")" && pwd)/$(basename "$2")
SCRATCH=$3
SLURM_TOOLS=$(cd "$(dirname "${BASH_SOURCE[0]}")/../../tools/slurm" && pwd)
for c in munged slurmctld slurmd sbatch squeue flock timeout; do
  command -v "$c" > /dev/null \
    || fail "$c not found: install Debian's slurm-wlm and munge (tools/setup.sh does)"
done

# Two builds' suites may run this at once: one cluster at a time on this machine.
exec 9> /tmp/noc-slurm.lock
flock -w 300 9 || fail "another cli.slurm held /tmp/noc-slurm.lock for 300 s"

rm -rf "$SCRATCH"
mkdir -p "$SCRATCH"
SCRATCH=$(cd "$SCRATCH" && pwd)
CLUSTER=$SCRATCH/cluster
# Stopping is retried a bounded number of times (a loaded machine is slow to reap); only a
# cluster that still runs after that fails the test, so no daemon is ever left quietly.
cleanup() {
  local rc=$? try
  for try in 1 2 3; do
    "$SLURM_TOOLS/local-cluster" stop "$CLUSTER" > /dev/null && break
    [ $try = 3 ] && { echo "cli.slurm: FAIL: the local cluster could not be stopped" >&2; rc=1; }
    sleep 2
  done
  exit $rc
}
trap cleanup EXIT
trap 'exit 130' INT TERM

started=$SECONDS
# Bounded, generously: the daemons come up in seconds on a quiet machine, far slower on a busy one.
timeout 420 "$SLURM_TOOLS/local-cluster" start "$CLUSTER" || fail "the local cluster did not start"
export SLURM_CONF=$CLUSTER/slurm.conf

# A font path with spaces, to catch unquoted paths in the job scripts.
mkdir -p "$SCRATCH/font dir"
FONT="$SCRATCH/font dir/My Font.ttf"
cp "$FONT_IN" "$FONT"
bake_args=(--chars A-Ja --iterations 30 --batch 256 --hidden 32 --no-error-report)
"$NOC" bake "$FONT" "${bake_args[@]}" -o "$SCRATCH/one.nocpack" > "$SCRATCH/one.log" 2>&1 \
  || { cat "$SCRATCH/one.log" >&2; fail "the one-process bake failed"; }

jobs_known() { squeue -h -r --states=all -o %i | wc -l; }

# Refused before anything is submitted: one line on stderr, exit 2, no job.
before=$(jobs_known)
for bad in "font" "shards"; do
  if [ $bad = font ]; then
    args=(--shards 4 --out "$SCRATCH/bad" --noc "$NOC" "$SCRATCH/no such font.ttf")
  else
    args=(--shards 0 --out "$SCRATCH/bad" --noc "$NOC" "$FONT")
  fi
  rc=0
  "$SLURM_TOOLS/noc-slurm-bake" "${args[@]}" -- "${bake_args[@]}" > "$SCRATCH/bad.out" \
    2> "$SCRATCH/bad.err" || rc=$?
  [ $rc = 2 ] || fail "noc-slurm-bake with a bad $bad exited $rc, not 2"
  [ "$(wc -l < "$SCRATCH/bad.err")" = 1 ] || fail "a bad $bad printed: $(cat "$SCRATCH/bad.err")"
  [ ! -s "$SCRATCH/bad.out" ] || fail "a bad $bad printed on stdout: $(cat "$SCRATCH/bad.out")"
  [ $bad != font ] || grep -q "no such readable file" "$SCRATCH/bad.err" \
    || fail "a missing font printed: $(cat "$SCRATCH/bad.err")"
done
[ ! -e "$SCRATCH/bad" ] || fail "a refused noc-slurm-bake created its --out directory"
[ "$(jobs_known)" = "$before" ] || fail "a refused noc-slurm-bake submitted jobs"

# The sharded bake: 4 array tasks, then the merge.
OUT="$SCRATCH/out dir"
timeout 300 "$SLURM_TOOLS/noc-slurm-bake" --shards 4 --out "$OUT" --wait --interval 2 --noc "$NOC" "$FONT" \
  -- "${bake_args[@]}" > "$SCRATCH/bake.log" 2>&1 || {
  cat "$SCRATCH/bake.log" >&2
  tail -n 5 "$OUT"/logs/*.log >&2 || true
  fail "the Slurm bake failed"
}
cat "$SCRATCH/bake.log"
[ -f "$OUT/My Font.nocpack" ] || fail "no merged pack $OUT/My Font.nocpack"
cmp "$SCRATCH/one.nocpack" "$OUT/My Font.nocpack" \
  || fail "the merged pack differs from the one-process bake"
if compgen -G "$OUT/My Font.part*.nocpack" > /dev/null; then fail "the merge left its parts"; fi
status=$("$SLURM_TOOLS/noc-slurm-status" "$OUT" 2> /dev/null) \
  || fail "noc-slurm-status exited non-zero after a good bake: $status"
echo "$status"
[[ $status =~ ^"My Font: 4 shards: 4 COMPLETED, 0 RUNNING, 0 PENDING, 0 FAILED; merge job "[0-9]+" COMPLETED"$ ]] \
  || fail "noc-slurm-status printed: $status"

# A slice that cannot bake (4 shards of a 3-glyph set): the merge is cancelled, --wait fails.
rc=0
timeout 300 "$SLURM_TOOLS/noc-slurm-bake" --shards 4 --out "$SCRATCH/failing" --wait --interval 2 \
  --noc "$NOC" \
  "$FONT" -- --chars A-C --iterations 30 --batch 256 --hidden 32 --no-error-report \
  > "$SCRATCH/failing.log" 2>&1 || rc=$?
[ $rc = 1 ] || { cat "$SCRATCH/failing.log" >&2; fail "a bake with a failing slice exited $rc, not 1"; }
status=$("$SLURM_TOOLS/noc-slurm-status" "$SCRATCH/failing" 2> /dev/null) && fail "status exited 0"
[[ $status =~ "3 COMPLETED, 0 RUNNING, 0 PENDING, 1 FAILED; merge job "[0-9]+" CANCELLED" ]] \
  || fail "noc-slurm-status after a failing slice printed: $status"
[ ! -e "$SCRATCH/failing/My Font.nocpack" ] || fail "a failed bake wrote a pack"

echo "cli.slurm: passed in $((SECONDS - started)) s"
