#!/bin/sh
# A coupled flight killed with SIGKILL, once in the middle of a checkpoint write and once in the
# middle of a flow step, then restarted from its latest complete checkpoint each time, ends with
# the history of the uninterrupted run.
#   kill_restart_test.sh EVTOL WORK GRID REFERENCE_HISTORY [fly arguments...]
set -eu
evtol=$1 work=$2 grid=$3 reference=$4
shift 4
rm -rf "$work"
mkdir -p "$work"
ck="$work/checkpoints"
fly() { "$evtol" fly --aero disk --grid "$grid" "$@" --checkpoints "$ck" --out "$work/out"; }
fail() { echo "kill_restart_test: $*" >&2; exit 1; }

# 1. Killed while writing its third checkpoint: the two before it are complete, the third is a
#    stray temporary file, and nothing was written to the output folder.
code=0
EVTOL_KILL_DURING_CHECKPOINT=3 fly "$@" > "$work/run1.log" 2>&1 || code=$?
[ "$code" -eq 137 ] || fail "the first run ended with $code, not by SIGKILL (137)"
[ -f "$ck/step_00000002.ckpt" ] || fail "no complete second checkpoint"
[ -f "$ck/step_00000003.ckpt.tmp" ] || fail "no partial third checkpoint"
[ ! -e "$ck/step_00000003.ckpt" ] || fail "the partial checkpoint has its final name"
[ ! -e "$work/out" ] || fail "a killed run left an output folder"

# 2. Restarted, and killed again as soon as its sixth checkpoint is complete, somewhere in the
#    step after it: the restart goes on from there.
"$evtol" fly --aero disk --grid "$grid" "$@" --restart "$ck" --checkpoints "$ck" --out "$work/out" \
  > "$work/run2.log" 2>&1 &
pid=$!
waited=0
while [ ! -f "$ck/step_00000006.ckpt" ] && kill -0 "$pid" 2> /dev/null && [ "$waited" -lt 1200 ]; do
  sleep 0.05
  waited=$((waited + 1))
done
kill -KILL "$pid" 2> /dev/null || fail "the second run ended before it could be killed"
code=0
wait "$pid" || code=$?
[ "$code" -eq 137 ] || fail "the second run ended with $code, not by SIGKILL (137)"
grep -q "restarted from .*step_00000002.ckpt" "$work/run2.log" || fail "the second run did not restart from step 2"
[ ! -e "$work/out" ] || fail "a killed run left an output folder"

# 3. Restarted from whatever is latest now, to the end.
fly "$@" --restart "$ck" > "$work/run3.log" 2>&1 || fail "the last run failed: $(cat "$work/run3.log")"
grep -q "restarted from" "$work/run3.log" || fail "the last run did not restart"
cmp "$work/out/history.csv" "$reference" || fail "the history differs from the uninterrupted run's"
echo "kill_restart_test: $(grep -o 'restarted from [^ ]*' "$work/run3.log")"
