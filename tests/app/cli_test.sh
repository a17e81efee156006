#!/usr/bin/env bash
# cli_test.sh CASE SIEVELAB SCENES_DIR WORK_DIR render|norender BUILD_DIR
# One case of the command line's contract (DESIGN.md): exit 0 ok, 2 bad input, 3 stability
# stop; outputs written as the run goes; a non-empty --out never overwritten without --force.
set -u
case_name=$1 bin=$2 scenes=$3 work=$4 render=$5 build=${6:-}
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
failures=0
export SIEVELAB_SCENES_DIR=$scenes  # so the test scenes are presets by name too
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# expect STATUS CMD...: runs CMD, keeps its stdout/stderr in out.txt/err.txt
expect() {
  local want=$1; shift
  "$@" >out.txt 2>err.txt
  local got=$?
  [ "$got" -eq "$want" ] || fail "exit $got (wanted $want): $*; stderr: $(head -c 400 err.txt)"
}
mentions() {  # mentions FILE TEXT
  grep -qF -- "$2" "$1" || fail "$1 does not mention '$2': $(head -c 400 "$1")"
}
lines() { wc -l <"$1" | tr -d ' '; }

case $case_name in
usage)
  expect 0 "$bin" --version; mentions out.txt "sievelab "
  expect 0 "$bin" --help; mentions out.txt "run"
  for sub in run check presets keys; do expect 0 "$bin" $sub --help; done
  expect 2 "$bin"                                      # a subcommand is required
  expect 2 "$bin" fly
  expect 2 "$bin" run "$scenes/drop.toml"              # no --out
  expect 2 "$bin" run "$scenes/drop.toml" --out o --threads -1
  expect 2 "$bin" run "$scenes/drop.toml" --out o --no-such-flag
  expect 2 "$bin" run no_such_preset --out o; mentions err.txt "no preset of that name"
  [ ! -e o ] || fail "a refused run created its --out folder"
  ;;
check)
  expect 0 "$bin" check default
  expect 0 "$bin" check default --set vibration.frequency_hz=36 --print
  mentions out.txt "frequency_hz = 36.0"
  expect 0 "$bin" check --set vibration.frequency_hz=20 --set mesh.kind=plate default --print  # flags first
  mentions out.txt "frequency_hz = 20.0"; mentions out.txt 'kind = "plate"'
  expect 2 "$bin" check default --set
  expect 2 "$bin" check default --set mesh.kindd=plate
  mentions err.txt "mesh.kindd: unknown key, did you mean mesh.kind?"
  printf '[contact]\nrestitution_wall = 1.5\n' >bad.toml
  expect 2 "$bin" check bad.toml
  mentions err.txt "bad.toml:2: contact.restitution_wall: 1.5 is out of range (allowed: a number in (0, 1])"
  expect 2 "$bin" run bad.toml --out o
  [ ! -e o ] || fail "a refused run created its --out folder"
  ;;
presets)
  expect 0 "$bin" presets; mentions out.txt "default"
  expect 0 "$bin" keys; mentions out.txt "time.dt_s"
  ;;
run_outputs)
  expect 0 "$bin" run "$scenes/drop.toml" --out o --threads 1
  for f in timeseries.csv blocking.csv apertures.csv particles.csv summary.json; do
    [ -s "o/$f" ] || fail "o/$f missing or empty"
  done
  mentions o/timeseries.csv "t_s,residue,blocked_fraction,rel_velocity_mps,small_bottom_fraction"
  # samples at 0, 0.005, ..., 0.02: a header and 5 lines
  [ "$(lines o/timeseries.csv)" -eq 6 ] || fail "timeseries.csv has $(lines o/timeseries.csv) lines, wanted 6"
  # particles.csv: 3 particles at each of the 5 samples
  [ "$(lines o/particles.csv)" -eq 16 ] || fail "particles.csv has $(lines o/particles.csv) lines, wanted 16"
  mentions o/summary.json '"partial": false'
  mentions o/summary.json '"steps": 2000'
  mentions o/summary.json '"critical_s"'
  expect 0 "$bin" run drop --out o2 --quiet --threads 1  # a preset by name
  ;;
no_overwrite)
  expect 0 "$bin" run "$scenes/drop.toml" --out o --quiet --threads 1
  echo "my notes" >o/notes.txt
  before=$(cd o && md5sum ./* | sort)
  expect 2 "$bin" run "$scenes/drop.toml" --out o --set vibration.frequency_hz=36
  mentions err.txt "not empty"; mentions err.txt "--force"
  after=$(cd o && md5sum ./* | sort)
  [ "$before" = "$after" ] || fail "a refused run changed the folder"
  expect 0 "$bin" run "$scenes/drop.toml" --out o --force --quiet --threads 1 --set output.particles=false
  [ -e o/notes.txt ] || fail "--force removed a file that is not an output"
  [ ! -e o/particles.csv ] || fail "--force kept a stale particles.csv of the previous run"
  printf 'x' >file_not_dir
  expect 2 "$bin" run "$scenes/drop.toml" --out file_not_dir
  ;;
stability_stop)
  # 1 ms is ~ 10 times the critical step of 7 mm glass spheres: refused before the first step
  expect 3 "$bin" run "$scenes/drop.toml" --out o --threads 1 --set time.dt_s=1e-3
  mentions err.txt "stopped at step"
  mentions o/summary.json '"stopped": "'
  mentions o/summary.json '"partial": true'
  ;;
core_scene_error)
  # valid for the loader, refused by the core (SceneError): still exit 2, placed in the file
  { echo '[mesh]'; echo 'kind = "floor"'
    for i in $(seq 1 17); do printf '\n[[plane]]\npoint_m = [0, 0, 0]\nnormal = [0, 0, 1]\n'; done; } >planes.toml
  expect 2 "$bin" run planes.toml --out o --threads 1
  mentions err.txt "planes.toml:4: plane: "
  ;;
interrupt)
  "$bin" run "$scenes/drop.toml" --out o --threads 1 --set time.duration_s=1000 --set output.every_s=0.001 >out.txt 2>err.txt &
  pid=$!
  for _ in $(seq 1 200); do  # until a few samples are on disk (at most 20 s)
    [ -f o/timeseries.csv ] && [ "$(lines o/timeseries.csv)" -ge 4 ] && break
    sleep 0.1
  done
  kill -INT $pid
  wait $pid
  status=$?
  [ $status -eq 130 ] || fail "interrupted run exited $status, wanted 130; $(cat err.txt)"
  mentions o/summary.json '"partial": true'
  mentions o/summary.json '"stopped": "interrupted"'
  # every line whole: 7 fields
  awk -F, 'NF != 7 { bad = 1 } END { exit bad }' o/timeseries.csv || fail "a timeseries line is cut"
  ;;
frames_flags)
  if [ "$render" = norender ]; then
    expect 2 "$bin" run "$scenes/drop.toml" --out o --frames f; mentions err.txt "renderer"
  else
    # frames on the samples' grid: t = 0, 0.005, ..., 0.02
    expect 0 "$bin" run "$scenes/drop.toml" --out o --threads 1 --quiet --frames o/frames --size 64x48 --view top
    [ "$(ls o/frames | grep -c '^frame_.*\.png$')" -eq 5 ] || fail "$(ls o/frames | wc -l) frames, wanted 5"
    mentions o/summary.json '"frames_written": 5'
  fi
  expect 2 "$bin" run "$scenes/drop.toml" --out o2 --frames f --view sideways; mentions err.txt "--view"
  expect 2 "$bin" run "$scenes/drop.toml" --out o --frames f --size 12x; mentions err.txt "--size"
  ;;
installed_layout)
  # an installed sievelab finds presets in <prefix>/share/sievelab/scenes
  cmake --install "$build" --prefix "$work/prefix" --component cli >install.txt 2>&1 || fail "cmake --install: $(tail -3 install.txt)"
  [ -f prefix/share/sievelab/scenes/default.toml ] || fail "default.toml not installed"
  cp "$scenes/drop.toml" prefix/share/sievelab/scenes/only_installed.toml
  unset SIEVELAB_SCENES_DIR
  expect 0 prefix/bin/sievelab check only_installed
  expect 0 prefix/bin/sievelab presets; mentions out.txt "only_installed"
  ;;
*) echo "unknown case $case_name"; exit 1 ;;
esac
[ $failures -eq 0 ] && echo "ok: $case_name" && exit 0
exit 1
