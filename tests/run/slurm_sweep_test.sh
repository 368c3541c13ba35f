#!/usr/bin/env bash
# Integration test: a sweep run as a Slurm job array on a one-node cluster on localhost
# (scripts/slurm_local.sh) gives the same results.csv as the same sweep run locally.
#
#   tests/run/slurm_sweep_test.sh MJRESCUE_BINARY SWEEP_YAML
#
# 1. starts the cluster in a temporary folder T (always stopped on exit),
# 2. MJRESCUE sweep SWEEP --out T/slurm --emit slurm   (writes T/slurm/sweep.sbatch)
# 3. sbatch --wait T/slurm/sweep.sbatch                 (one array task per job)
# 4. MJRESCUE sweep collect T/slurm                     (writes T/slurm/results.csv)
# 5. MJRESCUE sweep SWEEP --out T/local --workers 2 --quiet
# 6. cmp T/slurm/results.csv T/local/results.csv
#
# Exits 77 (CTest's SKIP_RETURN_CODE) when slurmctld, slurmd, munged or sbatch is missing
# (scripts/setup.sh --with-slurm installs them) or when not run as root.
# Environment: SLURM_SWEEP_TEST_TIMEOUT (seconds sbatch --wait may take, default 600),
# SLURM_SWEEP_TEST_KEEP=1 keeps T (it is always kept when the test fails).
set -euo pipefail
PATH="$PATH:/usr/sbin:/sbin"

if [ $# -ne 2 ]; then
  echo "usage: tests/run/slurm_sweep_test.sh MJRESCUE_BINARY SWEEP_YAML" >&2
  exit 2
fi
fail() {
  echo "slurm_sweep_test: FAIL: $*" >&2
  exit 1
}
[ -x "$1" ] || fail "no executable $1"
[ -f "$2" ] || fail "no sweep config $2"
MJRESCUE=$(realpath "$1")
SWEEP=$(realpath "$2")
SLURM_LOCAL=$(cd "$(dirname "$0")/../.." && pwd)/scripts/slurm_local.sh
WAIT_S=${SLURM_SWEEP_TEST_TIMEOUT:-600}

missing=()
for b in slurmctld slurmd munged sbatch; do
  command -v "$b" >/dev/null || missing+=("$b")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "slurm_sweep_test: SKIP: ${missing[*]} not installed (scripts/setup.sh --with-slurm)"
  exit 77
fi
if [ "$(id -u)" -ne 0 ]; then
  echo "slurm_sweep_test: SKIP: the local Slurm cluster needs root"
  exit 77
fi

sbatch_pid=
T=$(mktemp -d "${TMPDIR:-/tmp}/mjrescue-slurm.XXXXXX")
CLUSTER=$T/cluster
cleanup() {
  local rc=$?
  trap - EXIT
  if [ -n "${sbatch_pid:-}" ]; then kill "$sbatch_pid" 2>/dev/null || true; fi
  if [ $rc -ne 0 ]; then
    for f in "$CLUSTER/log/slurmctld.log" "$CLUSTER/log/slurmd.log"; do
      [ -s "$f" ] && { echo "--- tail of $f"; tail -n 20 "$f"; }
    done
  fi
  "$SLURM_LOCAL" stop "$CLUSTER" || true
  if [ $rc -eq 0 ] && [ -z "${SLURM_SWEEP_TEST_KEEP:-}" ]; then
    rm -rf "$T"
  else
    echo "slurm_sweep_test: kept $T"
  fi
  exit $rc
}
trap cleanup EXIT
trap 'exit 130' INT
trap 'exit 143' TERM
step() { echo "== $*"; }

step "scripts/slurm_local.sh start $CLUSTER"
"$SLURM_LOCAL" start "$CLUSTER"
export SLURM_CONF=$CLUSTER/slurm.conf

step "mjrescue sweep $SWEEP --out $T/slurm --emit slurm"
"$MJRESCUE" sweep "$SWEEP" --out "$T/slurm" --emit slurm
SCRIPT=$T/slurm/sweep.sbatch
[ -f "$SCRIPT" ] || fail "$SCRIPT was not written"
last=$(sed -n 's/^#SBATCH --array=0-\([0-9][0-9]*\).*/\1/p' "$SCRIPT" | head -n 1)
[ -n "$last" ] || fail "$SCRIPT has no '#SBATCH --array=0-N' line"
N=$((last + 1))
out_pattern=$(sed -n 's/^#SBATCH \(--output=\|-o \)//p' "$SCRIPT" | head -n 1)
out_pattern=${out_pattern:-$T/slurm-%A_%a.out}
echo "array of $N tasks; task output $out_pattern"

step "sbatch --wait $SCRIPT"
# In the background, so that INT or TERM reach the traps (and stop the cluster) at once.
(cd "$T" && exec timeout "$WAIT_S" sbatch --wait "$SCRIPT") >"$T/sbatch.out" 2>&1 &
sbatch_pid=$!
set +e
wait "$sbatch_pid"
sbatch_rc=$?
set -e
sbatch_pid=
cat "$T/sbatch.out"
job=$(sed -n 's/^Submitted batch job \([0-9][0-9]*\).*/\1/p' "$T/sbatch.out")
[ -n "$job" ] || fail "sbatch did not submit the job (exit $sbatch_rc)"
echo "job id $job; sbatch --wait exit $sbatch_rc"
if [ "$sbatch_rc" -eq 124 ]; then
  squeue -a -o '%.12i %.10T %.10M %R' || true
  fail "sbatch --wait did not return in ${WAIT_S}s (SLURM_SWEEP_TEST_TIMEOUT)"
fi

missing_out=0
for ((i = 0; i < N; i++)); do
  f=${out_pattern//%A/$job}
  f=${f//%a/$i}
  if [ -f "$f" ]; then
    echo "--- task $i: tail of $f"
    tail -n 5 "$f"
  else
    echo "--- task $i: no output file $f"
    missing_out=$((missing_out + 1))
  fi
done
[ "$sbatch_rc" -eq 0 ] || fail "sbatch --wait exited $sbatch_rc (a task failed)"
[ "$missing_out" -eq 0 ] || fail "$missing_out of $N tasks left no output file"

step "mjrescue sweep collect $T/slurm"
"$MJRESCUE" sweep collect "$T/slurm"
[ -f "$T/slurm/results.csv" ] || fail "collect wrote no $T/slurm/results.csv"

step "mjrescue sweep $SWEEP --out $T/local --workers 2 --quiet"
"$MJRESCUE" sweep "$SWEEP" --out "$T/local" --workers 2 --quiet
[ -f "$T/local/results.csv" ] || fail "the local sweep wrote no $T/local/results.csv"

step "cmp $T/slurm/results.csv $T/local/results.csv"
if ! cmp "$T/slurm/results.csv" "$T/local/results.csv"; then
  diff "$T/slurm/results.csv" "$T/local/results.csv" | head -n 40 || true
  fail "the Slurm and the local results.csv differ"
fi
if command -v column >/dev/null; then
  column -s, -t <"$T/slurm/results.csv"
else
  cat "$T/slurm/results.csv"
fi
echo "slurm_sweep_test: PASS ($N array tasks, job $job; results.csv identical)"
