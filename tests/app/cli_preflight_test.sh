#!/usr/bin/env bash
# cli_preflight_test.sh CASE SIEVELAB SCENES_DIR WORK_DIR
# What a run checks before its first step, and settling: `check` says what `run` would (same
# message, same exit status: 2 bad input, 3 a dt above the critical step), a bed that cannot
# settle is refused at once, settling shows progress and stops at once on SIGTERM or Ctrl-C, a
# scene that needs more memory than there is is refused before it allocates.
set -u
case_name=$1 bin=$2 scenes=$3 work=$4
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
failures=0
export SIEVELAB_SCENES_DIR=$scenes
export SIEVELAB_BED_CACHE=off
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
expect() {  # expect STATUS CMD...: stdout/stderr in out.txt/err.txt
  local want=$1; shift
  timeout 120 "$@" >out.txt 2>err.txt
  local got=$?
  [ "$got" -eq "$want" ] || fail "exit $got (wanted $want): $*; stderr: $(head -c 600 err.txt)"
}
mentions() { grep -qF -- "$2" "$1" || fail "$1 does not mention '$2': $(head -c 600 "$1")"; }
# the refusal text after the command's name, the same for check and run
refusal() { sed -n "s/^sievelab $1: //p" err.txt | grep -v '^`sievelab run` would\|^warning' | head -1; }
same_as_run() {  # same_as_run STATUS SCENE ARGS...: check and run refuse alike
  local want=$1; shift
  expect "$want" "$bin" check "$@"; local c; c=$(refusal check)
  expect "$want" "$bin" run "$@" --out run_out --force; local r; r=$(refusal run)
  [ -n "$c" ] && [ "$c" = "$r" ] || fail "check said '$c', run said '$r'"
  rm -rf run_out
}

case $case_name in
check_like_run)
  same_as_run 3 default --set time.dt_s=1e-4
  mentions err.txt "critical time step"
  cat >overlap.toml <<'TOML'
name = "overlap"
[mesh]
kind = "floor"
[[particle]]
position_m = [0.0, 0.0, 0.02]
diameter_m = 0.01
[[particle]]
position_m = [0.0, 0.0, 0.021]
diameter_m = 0.01
TOML
  same_as_run 2 overlap.toml; mentions err.txt "particle[0].position_m"
  same_as_run 2 default --set gravity.g_mps2=0
  mentions err.txt "particles.settle = false"
  ;;
plane_line)
  # a zero normal is named at the line that wrote it; a tiny one (its square underflows) is a direction
  printf 'name = "plane"\n[mesh]\nkind = "floor"\n[[particle]]\nposition_m = [0.0, 0.0, 0.02]\ndiameter_m = 0.01\n\n[[plane]]\npoint_m = [0.0, 0.0, 0.0]\nnormal = [0.0, 0.0, 0.0]\n' >plane.toml
  same_as_run 2 plane.toml; mentions err.txt "plane.toml:10: plane[0].normal"
  for n in 1e-300 1e-310; do
    sed "s/normal = .*/normal = [0.0, 0.0, $n]/" plane.toml >p.toml
    expect 0 "$bin" check p.toml
  done
  ;;
zero_particles)
  same_as_run 2 default --set particles.small_count=0 --set particles.large_count=0
  mentions err.txt "no particles"
  expect 0 "$bin" check default --set particles.small_count=0; mentions err.txt "warning: no small particles"
  ;;
no_gravity)
  # refused at once (it once settled silently for more than 13 minutes), naming both keys
  expect 2 "$bin" run default --set gravity.g_mps2=0 --set time.duration_s=0.1 --out d
  mentions err.txt "gravity.g_mps2"; mentions err.txt "particles.settle = false"
  [ ! -e d ] || fail "a refused run created its --out folder"
  # the working alternative runs: the bed as placed, unsettled
  expect 0 "$bin" run default --set gravity.g_mps2=0 --set particles.settle=false --set time.duration_s=0.002 --out d
  ;;
settle_interrupt)
  # settling shows its progress, and a SIGTERM (then a SIGINT) stops it at once
  for sig in TERM INT; do
    rm -rf s; "$bin" run default --set time.duration_s=0.1 --out s --threads 1 >out.txt 2>err.txt &
    pid=$!
    for _ in $(seq 1 100); do grep -q "^settling: " err.txt && break; sleep 0.1; done
    mentions err.txt "settling: "; mentions err.txt "at rest below 0.01"
    kill -$sig $pid; t0=$(date +%s)
    wait $pid; got=$?; t1=$(date +%s)
    [ "$got" -eq 130 ] || fail "SIG$sig while settling: exit $got (wanted 130)"
    [ $((t1 - t0)) -le 3 ] || fail "SIG$sig while settling took $((t1 - t0)) s to stop"
    mentions out.txt "interrupted while settling"
    grep -q '"partial": true' s/summary.json || fail "summary.json not partial: $(cat s/summary.json)"
  done
  ;;
memory)
  # 10 million spheres in a 10 m column under a 4 GB address-space limit: refused before any
  # allocation, naming the counts and the bytes (a build whose start needs more, as under
  # AddressSanitizer, cannot test this)
  if (ulimit -v 4000000; "$bin" --version >/dev/null 2>&1); then
    big=(default --set particles.small_count=5000000 --set particles.large_count=5000000 --set column.height_m=10 --set column.diameter_m=10)
    (ulimit -v 4000000; expect 2 "$bin" check "${big[@]}"; mentions err.txt "10000000 particles"; mentions err.txt "bytes"
     expect 2 "$bin" run "${big[@]}" --out m; mentions err.txt "more memory than this machine has"
     [ ! -e m ] || fail "a refused run created its --out folder"; exit $failures) || failures=$((failures + $?))
  else
    echo "skipped: this build cannot start under ulimit -v"
  fi
  ;;
*) echo "unknown case $case_name"; exit 2 ;;
esac
[ "$failures" -eq 0 ] && echo "PASS: $case_name"
exit $((failures > 0))
