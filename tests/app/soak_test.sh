#!/usr/bin/env bash
# soak_test.sh SIEVELAB SCENES_DIR WORK_DIR [SECONDS]
# Random SIGKILLs and SIGTERMs during a checkpointing run (--checkpoint-every), each followed by
# --resume (or, when the run was killed before its first checkpoint, a new run with --force),
# for about SECONDS; then the run is let finish. It must end bit-identical to the run that never
# stopped: the same state_hash and the same timeseries.csv, blocking.csv, particles.csv and
# apertures.csv. SOAK_SEED=N repeats a sequence of signals and moments.
set -u
bin=$1 scenes=$2 work=$3 budget=${4:-45}
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
export SIEVELAB_BED_CACHE=$work/bed-cache  # the bed settles once (the uninterrupted run stores it)
seed=${SOAK_SEED:-$(( $(date +%s) % 100000 ))}
RANDOM=$seed
echo "soak: seed $seed (SOAK_SEED=$seed repeats it)"
sc=$scenes/resume_bed.toml
# long enough (several seconds of wall time on an idle machine) that every signal lands mid-run
args=(--threads 1 --quiet --set time.duration_s=12)
hash() { grep -o '"state_hash": "[0-9a-f]*"' "$1"; }

"$bin" run "$sc" --out whole "${args[@]}" >whole.log 2>&1 || { echo "FAIL: the uninterrupted run: $(cat whole.log)"; exit 1; }
start=$SECONDS kills=0 terms=0 resumes=0 finished=0
mode=new
while [ $((SECONDS - start)) -lt "$budget" ]; do
  if [ $mode = new ]; then
    "$bin" run "$sc" --out part --force --checkpoint-every 0.02 "${args[@]}" >run.log 2>&1 &
  else
    "$bin" run "$sc" --out part --resume --checkpoint-every 0.02 "${args[@]}" >run.log 2>&1 &
    resumes=$((resumes + 1))
  fi
  pid=$!
  sleep "0.$(( RANDOM % 9 + 1 ))$(( RANDOM % 10 ))"
  if (( RANDOM % 2 )); then signal=KILL; else signal=TERM; fi
  kill -$signal $pid 2>/dev/null
  wait $pid 2>/dev/null
  status=$?
  case $status in
    0) finished=1; break ;;                                   # done before the signal
    130) terms=$((terms + 1)) ;;                              # SIGTERM: state and outputs written
    137) kills=$((kills + 1)) ;;                              # SIGKILL: the last checkpoint stands
    143) kills=$((kills + 1)) ;;                              # SIGTERM before main() set its handlers
    *) echo "FAIL: a run exited $status ($signal): $(tail -c 600 run.log)"; exit 1 ;;
  esac
  if [ -s part/state.bin ] && [ -f part/timeseries.csv ]; then mode=resume; else mode=new; fi
done
if [ $finished = 0 ]; then
  if [ $mode = resume ]; then
    "$bin" run "$sc" --out part --resume --checkpoint-every 0.02 "${args[@]}" >run.log 2>&1
  else
    "$bin" run "$sc" --out part --force --checkpoint-every 0.02 "${args[@]}" >run.log 2>&1
  fi
  status=$?
  [ $status -eq 0 ] || { echo "FAIL: the last run exited $status: $(tail -c 600 run.log)"; exit 1; }
fi
echo "soak: $kills SIGKILL(s), $terms SIGTERM(s), $resumes resume(s) in $((SECONDS - start)) s"
failures=0
[ "$(hash part/summary.json)" = "$(hash whole/summary.json)" ] ||
  { echo "FAIL: state hash $(hash part/summary.json), uninterrupted $(hash whole/summary.json)"; failures=1; }
grep -q '"partial": false' part/summary.json || { echo "FAIL: the resumed run's summary says partial"; failures=1; }
for f in timeseries.csv blocking.csv particles.csv apertures.csv; do
  cmp -s "whole/$f" "part/$f" || { echo "FAIL: $f differs from the uninterrupted run's"; failures=1; }
done
[ $((kills + terms)) -gt 0 ] || { echo "FAIL: no run was stopped (the runs finished too fast to be signalled)"; failures=1; }
[ $failures -eq 0 ] && echo "ok: soak"
exit $failures
