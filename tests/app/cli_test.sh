#!/usr/bin/env bash
# cli_test.sh CASE SIEVELAB SCENES_DIR WORK_DIR render|norender BUILD_DIR
# One case of the command line's contract (DESIGN.md): exit 0 ok, 2 bad input, 3 stability
# stop; outputs written as the run goes; a non-empty --out never overwritten without --force.
set -u
case_name=$1 bin=$2 scenes=$3 work=$4 render=$5 build=${6:-}
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
failures=0
export SIEVELAB_SCENES_DIR=$scenes  # so the test scenes are presets by name too
export SIEVELAB_BED_CACHE=$work/bed-cache  # each case its own settled-bed cache (app/cache/bed_cache.hpp)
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
  # every floating-point option refuses what is not a finite number (NaN passes range checks)
  for flags in "--frame-every nan --frames f" "--checkpoint-every inf" "--vtk-every nan --vtk v"; do
    expect 2 "$bin" run "$scenes/drop.toml" --out o $flags; mentions err.txt "not a finite number"
  done
  expect 2 "$bin" converge "$scenes/drop.toml" --out c --dt 1e-5,nan; mentions err.txt "--dt: not a finite number: nan"
  expect 2 "$bin" converge "$scenes/drop.toml" --out c --skin -inf; mentions err.txt "not a finite number"
  expect 2 "$bin" export liggghts "$scenes/drop.toml" --out e --chord-error nan; mentions err.txt "not a finite number"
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
  for f in timeseries.csv blocking.csv cycles.csv apertures.csv particles.csv summary.json; do
    [ -s "o/$f" ] || fail "o/$f missing or empty"
  done
  mentions o/cycles.csv "cycle,t_start_s,t_end_s,frequency_hz,blocked_mean,blocked_max,blocked_persistent"
  mentions o/summary.json '"persistent_mean"'; mentions o/summary.json '"small_touched_mesh_final"'
  mentions o/timeseries.csv "t_s,residue,blocked_fraction,rel_velocity_mps,small_bottom_fraction"
  # samples at 0, 0.005, ..., 0.02: a header and 5 lines
  [ "$(lines o/timeseries.csv)" -eq 6 ] || fail "timeseries.csv has $(lines o/timeseries.csv) lines, wanted 6"
  # particles.csv: 3 particles at each of the 5 samples
  [ "$(lines o/particles.csv)" -eq 16 ] || fail "particles.csv has $(lines o/particles.csv) lines, wanted 16"
  mentions o/summary.json '"partial": false'
  mentions o/summary.json '"steps": 2000'
  mentions o/summary.json '"critical_s"'
  # times on the step grid, not the sum of n steps: 0.005, not 0.0050000000000000044
  awk -F, 'NR > 1 && length($1) > 8 { exit 1 }' o/timeseries.csv || fail "unrounded times: $(head -3 o/timeseries.csv)"
  awk -F, 'NR > 1 && length($1) > 8 { exit 1 }' o/particles.csv || fail "unrounded times in particles.csv"
  mentions o/timeseries.csv $'\n0.005,'
  mentions out.txt "wrote into o: timeseries.csv"  # the run lists what it wrote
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
  awk -F, 'NR == 1 { n = NF } NF != n { bad = 1 } END { exit bad }' o/timeseries.csv || fail "a timeseries line is cut"
  ;;
resume)
  # Ctrl-C in the middle, then --resume (on 2 threads): the same files and state hash as the
  # run that never stopped (1 thread); a kill -9 after a checkpoint resumes from it as well.
  # Refused resumes (another scene, no state, a damaged state) leave every file as it was.
  sc="$scenes/resume_bed.toml"
  expect 0 "$bin" run "$sc" --out whole --threads 1 --quiet --vtk whole/vtk
  hash() { grep -o '"state_hash": "[0-9a-f]*"' "$1"; }
  # poll: at most 20 s until a tenth of the run's samples are on disk
  wait_rows() { for _ in $(seq 1 2000); do [ -f "$1" ] && [ "$(lines "$1")" -ge "$2" ] && return; sleep 0.01; done; }
  "$bin" run "$sc" --out part --threads 1 --vtk part/vtk >out.txt 2>err.txt &
  pid=$!
  wait_rows part/timeseries.csv 8
  kill -INT $pid
  wait $pid
  status=$?
  [ $status -eq 130 ] || fail "interrupted run exited $status, wanted 130 (finished before the Ctrl-C?)"
  mentions part/summary.json '"partial": true'
  [ -s part/state.bin ] || fail "no part/state.bin after Ctrl-C"
  cp -r part kept
  expect 2 "$bin" run "$sc" --out part --resume --set vibration.frequency_hz=30
  mentions err.txt "different scene"; mentions err.txt "saved frequency_hz = 28.0, now frequency_hz = 30.0"
  diff -r part kept >/dev/null || fail "a refused resume (other scene) changed the files"
  cp -r part damaged && head -c 5000 part/state.bin >damaged/state.bin && cp -r damaged damaged_kept
  expect 2 "$bin" run "$sc" --out damaged --resume; mentions err.txt "truncated"
  diff -r damaged damaged_kept >/dev/null || fail "a refused resume (truncated state) changed the files"
  mkdir -p nothing && cp part/timeseries.csv nothing/
  expect 2 "$bin" run "$sc" --out nothing --resume; mentions err.txt "state.bin does not exist"
  expect 2 "$bin" run "$sc" --out part --resume --force; mentions err.txt "--force"
  expect 0 "$bin" run "$sc" --out part --resume --threads 2 --quiet --vtk part/vtk
  mentions part/summary.json '"partial": false'
  mentions part/summary.json '"resumed_from_t_s": 0.'
  [ "$(hash part/summary.json)" = "$(hash whole/summary.json)" ] || fail "state hash $(hash part/summary.json), uninterrupted $(hash whole/summary.json)"
  for f in timeseries.csv blocking.csv cycles.csv particles.csv apertures.csv vtk/sievelab.pvd; do
    cmp -s "whole/$f" "part/$f" || fail "resumed $f differs from the uninterrupted run's"
  done
  diff -r whole/vtk part/vtk >/dev/null || fail "resumed VTK dumps differ from the uninterrupted run's"
  # a crash (kill -9) after a checkpoint: the rows after it are cut and computed again
  "$bin" run "$sc" --out crash --threads 1 --checkpoint-every 0.05 --quiet >out.txt 2>err.txt &
  pid=$!
  wait_rows crash/timeseries.csv 25
  kill -KILL $pid
  wait $pid
  [ -s crash/state.bin ] || fail "no checkpoint in crash/state.bin"
  expect 0 "$bin" run "$sc" --out crash --resume --threads 1 --quiet
  [ "$(hash crash/summary.json)" = "$(hash whole/summary.json)" ] || fail "after a crash: state hash differs"
  cmp -s whole/timeseries.csv crash/timeseries.csv || fail "after a crash: timeseries.csv differs"
  cmp -s whole/particles.csv crash/particles.csv || fail "after a crash: particles.csv differs"
  expect 0 "$bin" run "$sc" --out crash --resume; mentions out.txt "complete"
  # a finished run goes on with a longer duration, as if it had been asked for at once
  expect 0 "$bin" run "$sc" --out longer --threads 1 --quiet --set time.duration_s=0.4
  expect 0 "$bin" run "$sc" --out crash --resume --quiet --set time.duration_s=0.4
  [ "$(hash crash/summary.json)" = "$(hash longer/summary.json)" ] || fail "extended run: state hash differs"
  cmp -s longer/timeseries.csv crash/timeseries.csv || fail "extended run: timeseries.csv differs"
  ;;
export_injection)
  # The scene's name is user text: a newline in it must not become a line of the deck (where
  # LIGGGHTS would run `shell ...`) or of the data file; the shell line printed names the
  # folder quoted; a folder name with a newline is refused (no shell line can carry it).
  expect 0 "$bin" export liggghts "$scenes/drop.toml" --set 'name="x\nshell touch PWNED\n#"' --out d
  [ -s d/in.sievelab ] || fail "no deck"
  grep -q '^shell' d/in.sievelab && fail "the deck runs a shell command: $(grep -n shell d/in.sievelab)"
  # every non-comment line starts with a command of the exporter's own list
  awk 'NF && $1 !~ /^#/ && $1 !~ /^(atom_style|atom_modify|boundary|newton|communicate|units|processors|read_data|neighbor|neigh_modify|fix|pair_style|pair_coeff|timestep|group|variable|thermo_style|thermo_modify|thermo|run)$/ { print; bad = 1 } END { exit bad }' d/in.sievelab || fail "a deck line that the exporter did not write"
  [ "$(sed -n 2p d/bed.data)" = "" ] || fail "bed.data's title spans lines: $(head -3 d/bed.data)"
  mentions out.txt "cd d && mpirun"
  expect 0 "$bin" export liggghts "$scenes/drop.toml" --out "my deck"; mentions out.txt "cd 'my deck' && mpirun"
  expect 2 "$bin" export liggghts "$scenes/drop.toml" --out "$(printf 'a\nb')"; mentions err.txt "control character"
  # a folder of other files is not written into without --force; --force keeps them
  mkdir notes && echo mine >notes/mine.txt
  expect 2 "$bin" export liggghts "$scenes/drop.toml" --out notes; mentions err.txt "not empty"
  expect 0 "$bin" export liggghts "$scenes/drop.toml" --out notes --force
  [ "$(cat notes/mine.txt)" = mine ] || fail "--force export changed a file it did not write"
  expect 2 "$bin" sweep drop --set "$(printf 'name="a\nb"')" --out jobs --emit-jobs; mentions err.txt "control character"
  ;;
folder_lock)
  # A folder held by another command (its lock, DIR/.sievelab.lock) is refused with exit 2
  # naming the folder, by every command that writes one; the held folder is not changed.
  sc="$scenes/drop.toml"
  expect 0 "$bin" run "$sc" --out o --quiet --threads 1
  before=$(cd o && md5sum ./* | sort)
  # the test's shell holds the lock itself (fd 9): nothing outlives the test to keep its
  # output open
  exec 9>o/.sievelab.lock
  flock -n 9 || fail "could not take the folder's lock"
  expect 2 "$bin" run "$sc" --out o --force --threads 1; mentions err.txt "--out o: another sievelab command"
  expect 2 "$bin" run "$sc" --out o --resume --set time.duration_s=0.04; mentions err.txt "another sievelab command"
  expect 2 "$bin" sweep drop --out o --force -q; mentions err.txt "another sievelab command"
  expect 2 "$bin" export liggghts "$sc" --out o --force; mentions err.txt "another sievelab command"
  expect 2 "$bin" converge "$sc" --out o --force --dt 1e-5; mentions err.txt "another sievelab command"
  [ "$before" = "$(cd o && md5sum ./* | sort)" ] || fail "a refused command changed the held folder"
  exec 9>&-
  # two runs at once into one folder: one of them is refused, the folder holds one run's files
  "$bin" run "$sc" --out two --threads 1 --quiet --set time.duration_s=2 >a.txt 2>&1 &
  first=$!
  for _ in $(seq 1 200); do [ -f two/timeseries.csv ] && break; sleep 0.05; done
  expect 2 "$bin" run "$sc" --out two --force --threads 1 --set vibration.frequency_hz=30
  mentions err.txt "another sievelab command"
  kill -INT $first; wait $first
  mentions two/summary.json '"overrides": [
    "time.duration_s=2"'
  # a settled-bed cache entry being stored by another run is left to it (never written twice)
  bed="$scenes/resume_bed.toml"
  expect 0 "$bin" run "$bed" --out c1 --quiet --set time.duration_s=0.01
  entry=$(ls bed-cache/*.bed) && rm "$entry"
  exec 9>"$entry.lock"
  flock -n 9 || fail "could not take the entry's lock"
  expect 0 "$bin" run "$bed" --out c2 --quiet --set time.duration_s=0.01
  mentions err.txt "another run is storing the same bed"
  [ ! -e "$entry" ] || fail "the entry was written while another run held its lock"
  exec 9>&-
  ;;
force_keeps_user_files)
  # --force removes only what a run wrote there (the folder's record, .sievelab-outputs): a
  # user's own file of an output's name is refused, named, and left as it was.
  mkdir o && echo '{"mine": true}' >o/summary.json && echo notes >o/notes.txt
  expect 2 "$bin" run "$scenes/drop.toml" --out o --force --quiet
  mentions err.txt "o/summary.json was not written by a sievelab run"
  [ "$(cat o/summary.json)" = '{"mine": true}' ] || fail "--force replaced the user's summary.json"
  rm o/summary.json
  expect 0 "$bin" run "$scenes/drop.toml" --out o --force --quiet
  expect 0 "$bin" run "$scenes/drop.toml" --out o --force --quiet --set output.particles=false
  [ ! -e o/particles.csv ] || fail "--force kept the previous run's particles.csv"
  [ "$(cat o/notes.txt)" = notes ] || fail "--force changed notes.txt"
  ;;
symlink_temporaries)
  # A link (or a file) left at an output's old temporary name is never written through or
  # removed: the writers create their temporaries exclusively under names of their own.
  expect 0 "$bin" run "$scenes/drop.toml" --out o --quiet
  echo outside >outside.txt
  for f in state.bin summary.json timeseries.csv apertures.csv; do ln -s ../outside.txt "o/$f.tmp"; done
  expect 0 "$bin" run "$scenes/drop.toml" --out o --force --quiet
  [ "$(cat outside.txt)" = outside ] || fail "a writer followed a link out of the folder: $(head -c 80 outside.txt)"
  [ -L o/state.bin.tmp ] || fail "the link at state.bin.tmp was removed"
  mentions o/summary.json '"partial": false'
  ;;
full_disk)
  # A write that fails (here: past the file size limit, ulimit -f, EFBIG) ends the run with
  # exit 1 and a message naming the file and the cause; no temporary is left behind.
  (ulimit -f 24; exec "$bin" run "$scenes/drop.toml" --out o --quiet --threads 1 --set time.duration_s=2) >out.txt 2>err.txt
  status=$?
  [ $status -eq 1 ] || fail "exit $status with a full disk, wanted 1: $(head -c 300 err.txt)"
  mentions err.txt "cannot write o/particles.csv: file too large"
  [ -z "$(ls -a o | grep '\.tmp')" ] || fail "temporaries left: $(ls -a o)"
  mentions o/summary.json '"partial": true'
  mentions o/summary.json 'file too large'
  # a whole-file write that fails (state.bin, larger than the limit) removes its temporary
  (ulimit -f 8; exec "$bin" run "$scenes/resume_bed.toml" --out s --quiet --threads 1 --set time.duration_s=0.01 --set output.particles=false --no-bed-cache) >out.txt 2>err.txt
  status=$?
  [ $status -eq 1 ] || fail "exit $status with a full disk (state.bin), wanted 1: $(head -c 300 err.txt)"
  mentions err.txt "cannot write s/state.bin: file too large"
  [ -z "$(ls -a s | grep '\.tmp')" ] || fail "temporaries left: $(ls -a s)"
  ;;
sighup)
  # A closed terminal (SIGHUP) stops a run as SIGTERM and Ctrl-C do: partial outputs,
  # state.bin and summary.json written, exit 130.
  "$bin" run "$scenes/drop.toml" --out o --threads 1 --set time.duration_s=1000 --set output.every_s=0.001 >out.txt 2>err.txt &
  pid=$!
  for _ in $(seq 1 200); do [ -f o/timeseries.csv ] && [ "$(lines o/timeseries.csv)" -ge 4 ] && break; sleep 0.1; done
  kill -HUP $pid
  wait $pid
  status=$?
  [ $status -eq 130 ] || fail "a run sent SIGHUP exited $status, wanted 130"
  [ -s o/state.bin ] || fail "no state.bin after SIGHUP"
  mentions o/summary.json '"stopped": "interrupted"'
  ;;
resume_checks_csv)
  # Before a resumed run appends, each CSV must end at the saved state: a cut timeseries.csv is
  # rebuilt from the state (which holds every sample), a cut particles.csv is refused (exit 2,
  # files unchanged).
  sc="$scenes/drop.toml"
  hash() { grep -o '"state_hash": "[0-9a-f]*"' "$1"; }
  expect 0 "$bin" run "$sc" --out longer --quiet --threads 1 --set time.duration_s=0.04
  expect 0 "$bin" run "$sc" --out cut --quiet --threads 1
  head -n 3 cut/timeseries.csv >t && mv t cut/timeseries.csv
  expect 0 "$bin" run "$sc" --out cut --resume --quiet --set time.duration_s=0.04
  mentions err.txt "timeseries.csv did not end at the saved state; rewritten"
  cmp -s longer/timeseries.csv cut/timeseries.csv || fail "the resumed timeseries.csv differs from the longer run's"
  [ "$(hash cut/summary.json)" = "$(hash longer/summary.json)" ] || fail "state hash differs"
  expect 0 "$bin" run "$sc" --out cutp --quiet --threads 1
  head -n 5 cutp/particles.csv >t && mv t cutp/particles.csv && cp -r cutp kept
  expect 2 "$bin" run "$sc" --out cutp --resume --quiet --set time.duration_s=0.04
  mentions err.txt "cutp/particles.csv holds"
  diff -r cutp kept >/dev/null || fail "a refused resume changed the files"
  # a run killed after its last state but before its summary.json: --resume writes the summary
  expect 0 "$bin" run "$sc" --out nosummary --quiet --threads 1
  good=$(hash nosummary/summary.json) && rm nosummary/summary.json
  expect 0 "$bin" run "$sc" --out nosummary --resume --quiet
  [ "$(hash nosummary/summary.json 2>/dev/null)" = "$good" ] || fail "no final summary.json after resuming a finished state"
  mentions nosummary/summary.json '"partial": false'
  ;;
bed_cache)
  # A settled bed is stored once and found again: a run of the same scene with another vibration
  # loads it and gives the same bits as settling anew (--no-bed-cache). Another bed is another
  # entry; a damaged entry is a miss (and is written anew); a cache that cannot be written is a
  # note, not a failure; SIEVELAB_BED_CACHE=off keeps nothing.
  sc="$scenes/resume_bed.toml"
  short="--set time.duration_s=0.05 --quiet"
  other="--set vibration.frequency_hz=35 --set vibration.amplitude_m=1e-3"
  hash() { grep -o '"state_hash": "[0-9a-f]*"' "$1"; }
  entries() { ls bed-cache/*.bed 2>/dev/null | wc -l; }
  same_run() {  # same_run DIR_A DIR_B WHAT
    [ "$(hash "$1/summary.json")" = "$(hash "$2/summary.json")" ] || fail "$3: state hash $(hash "$1/summary.json") against $(hash "$2/summary.json")"
    for f in timeseries.csv blocking.csv particles.csv apertures.csv; do
      cmp -s "$1/$f" "$2/$f" || fail "$3: $f differs"
    done
  }
  expect 0 "$bin" run "$sc" --out first $short --threads 1
  mentions first/summary.json '"bed_from_cache": false'
  [ "$(entries)" -eq 1 ] || fail "$(entries) cache entries after one run, wanted 1"
  expect 0 "$bin" run "$sc" --out hit $short $other --threads 2
  mentions hit/summary.json '"bed_from_cache": true'
  expect 0 "$bin" run "$sc" --out fresh $short $other --no-bed-cache --threads 1
  mentions fresh/summary.json '"bed_from_cache": false'
  same_run hit fresh "bed from the cache against a bed settled anew"
  [ "$(entries)" -eq 1 ] || fail "another vibration made a new entry ($(entries))"
  expect 0 "$bin" run "$sc" --out seed $short --set particles.seed=4
  mentions seed/summary.json '"bed_from_cache": false'
  [ "$(entries)" -eq 2 ] || fail "another seed: $(entries) entries, wanted 2"
  entry=$(ls -t bed-cache/*.bed | tail -n 1)  # the first run's
  size=$(wc -c <"$entry")
  head -c 3000 "$entry" >cut && mv cut "$entry"
  expect 0 "$bin" run "$sc" --out damaged $short
  mentions damaged/summary.json '"bed_from_cache": false'
  same_run first damaged "after a damaged entry"
  [ "$(wc -c <"$entry")" -eq "$size" ] || fail "the damaged entry was not written anew"
  SIEVELAB_BED_CACHE=off expect 0 "$bin" run "$sc" --out off $short --set particles.seed=5
  [ "$(entries)" -eq 2 ] || fail "SIEVELAB_BED_CACHE=off stored a bed"
  touch not_a_dir
  SIEVELAB_BED_CACHE=$work/not_a_dir/beds expect 0 "$bin" run "$sc" --out unwritable $short
  mentions err.txt "the settled bed was not cached"
  same_run first unwritable "with a cache that cannot be written"
  expect 0 "$bin" run "$sc" --out told --set time.duration_s=0.01  # says where its bed came from
  mentions out.txt "the settled bed from the cache"
  expect 0 "$bin" run "$sc" --out told_anew --set time.duration_s=0.01 --no-bed-cache
  mentions out.txt "settling the bed"; mentions out.txt "bed settled in"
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
  # picture flags without --frames are refused, naming what is missing
  for flag in "--frame-every 0.01" "--view top" "--colour speed" "--color height" "--size 64x48" "--no-stamp" "--no-key"; do
    expect 2 "$bin" run "$scenes/drop.toml" --out o3 $flag; mentions err.txt "needs --frames"
    [ ! -e o3 ] || fail "o3 written although $flag was refused"
  done
  expect 2 "$bin" run "$scenes/drop.toml" --out o3 --frames f --colour rainbow; mentions err.txt "--colour rainbow"
  if [ "$render" = render ]; then
    expect 0 "$bin" run "$scenes/drop.toml" --out o4 --threads 1 --quiet --frames o4/f --size 64x48 --color speed \
      --no-stamp --no-key
    [ "$(ls o4/f | grep -c '^frame_.*\.png$')" -eq 5 ] || fail "--color: $(ls o4/f | wc -l) frames, wanted 5"
  fi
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
sweep_grid)
  # 2 points x 2 seeds of a tiny bed: a folder per point-seed, sweep.json, and an aggregate
  # whose mean is the mean of the children's residue
  expect 0 "$bin" sweep tiny_sieve --vary vibration.frequency_hz=20,36 --seeds 2 -j 2 --out sw -q
  for p in frequency_hz=20 frequency_hz=36; do
    for n in 1 2; do [ -s "sw/$p/seed-$n/timeseries.csv" ] || fail "sw/$p/seed-$n/timeseries.csv missing"; done
  done
  mentions sw/sweep.json '"name": "frequency_hz=36"'
  mentions sw/aggregate.csv "point,t_s,n,residue_mean,residue_std,blocked_fraction_mean,blocked_fraction_std"
  # the last sample (t = 0.06 s) of point frequency_hz=20
  r1=$(tail -1 "sw/frequency_hz=20/seed-1/timeseries.csv" | cut -d, -f2)
  r2=$(tail -1 "sw/frequency_hz=20/seed-2/timeseries.csv" | cut -d, -f2)
  agg=$(grep '^"frequency_hz=20"' sw/aggregate.csv | tail -1)
  [ "$(echo "$agg" | cut -d, -f3)" = 2 ] || fail "n is not 2: $agg"
  awk -v a="$r1" -v b="$r2" -v m="$(echo "$agg" | cut -d, -f4)" \
    'BEGIN { d = (a + b) / 2 - m; exit !(d < 1e-12 && d > -1e-12) }' || fail "aggregate mean $agg is not ($r1 + $r2) / 2"
  [ "$(grep -c '^"frequency_hz=36"' sw/aggregate.csv)" -eq 4 ] || fail "frequency_hz=36 does not have 4 samples"
  # a second sweep into the same folder has nothing left to run
  expect 0 "$bin" sweep tiny_sieve --vary vibration.frequency_hz=20,36 --seeds 2 -j 2 --out sw
  [ "$(grep -c 'done before' out.txt)" -eq 4 ] || fail "the second sweep ran again: $(cat out.txt)"
  # a failed point does not stop the others; the sweep names it and exits with its status (3)
  expect 3 "$bin" sweep tiny_sieve --vary time.dt_s=1e-5,1e-3 --out bad_dt -q
  mentions err.txt "dt_s=1e-3/seed-1: failed (exit 3)"
  [ -s "bad_dt/dt_s=1e-5/seed-1/summary.json" ] || fail "the good point did not run"
  ;;
sweep_emit_jobs)
  expect 0 "$bin" sweep tiny_sieve --vary vibration.frequency_hz=20,36 --seeds 2 -j 2 --out sw -q
  expect 0 "$bin" sweep tiny_sieve --vary vibration.frequency_hz=20,36 --seeds 2 --out ej --emit-jobs
  mentions out.txt "sievelab sweep --aggregate"
  [ "$(lines ej/jobs.txt)" -eq 4 ] || fail "jobs.txt has $(lines ej/jobs.txt) lines, wanted 4"
  mentions ej/slurm.sh "#SBATCH --array=0-3"
  [ ! -e ej/frequency_hz=20/seed-1 ] || fail "--emit-jobs ran something"
  bash ej/jobs.txt >jobs_out.txt 2>&1 || fail "jobs.txt failed: $(tail -3 jobs_out.txt)"
  for p in frequency_hz=20 frequency_hz=36; do
    for n in 1 2; do
      cmp -s "sw/$p/seed-$n/timeseries.csv" "ej/$p/seed-$n/timeseries.csv" || fail "$p seed $n differs from the sweep's"
    done
  done
  expect 0 "$bin" sweep --aggregate ej
  cmp -s sw/aggregate.csv ej/aggregate.csv || fail "the aggregate of the emitted jobs differs from the sweep's"
  # the Slurm script runs line TASK_ID + 1
  rm -rf "ej/frequency_hz=36/seed-2"
  SLURM_ARRAY_TASK_ID=3 bash ej/slurm.sh >slurm_out.txt 2>&1 || fail "slurm.sh failed: $(tail -3 slurm_out.txt)"
  cmp -s "sw/frequency_hz=36/seed-2/timeseries.csv" "ej/frequency_hz=36/seed-2/timeseries.csv" || fail "slurm task 3"
  ;;
sweep_bad_input)
  expect 2 "$bin" sweep tiny_sieve --vary vibration.frequncy_hz=20,36 --out bk
  mentions err.txt "vibration.frequncy_hz: unknown key, did you mean vibration.frequency_hz?"
  expect 2 "$bin" sweep tiny_sieve --vary vibration.frequency_hz=20,-5 --out bk
  mentions err.txt "vibration.frequency_hz"; mentions err.txt "out of range"
  expect 2 "$bin" sweep tiny_sieve --vary mesh.kind=woven,cloth --out bk
  mentions err.txt "mesh.kind"
  expect 2 "$bin" sweep tiny_sieve --vary vibration.frequency_hz --out bk; mentions err.txt "KEY=V1,V2"
  expect 2 "$bin" sweep tiny_sieve --vary particles.seed=1,2 --out bk; mentions err.txt "--seeds"
  [ ! -e bk ] || fail "a refused sweep created its folder"
  mkdir notes && echo mine >notes/a.txt
  expect 2 "$bin" sweep tiny_sieve --out notes; mentions err.txt "not empty"
  expect 2 "$bin" sweep --aggregate notes; mentions err.txt "no sweep.json"
  ;;
report_sweep)
  if [ "$render" != render ]; then
    expect 2 "$bin" report tiny_sieve --out rep; mentions err.txt "renderer"; [ ! -e rep ] || fail "rep created"
  else
    # no output.particles: the frames come from each run's state.bin
    expect 0 "$bin" sweep tiny_sieve --vary vibration.frequency_hz=20,36 --seeds 2 -j 2 --out sw -q
    [ ! -e sw/frequency_hz=36/seed-1/particles.csv ] || fail "the sweep wrote particles.csv"
    expect 0 "$bin" report sw --out rep
    [ -s rep/index.html ] || fail "no rep/index.html"
    mentions rep/index.html "vibration.amplitude_m"
    mentions rep/index.html "F = 36 Hz"  # the point's own values in words
    # one self-contained file: every picture embedded, nothing loaded from elsewhere
    [ "$(grep -o 'src="data:image/png;base64,' rep/index.html | wc -l)" -eq 6 ] || fail "wanted 6 embedded pictures"
    if grep -o 'src="[^"]*"' rep/index.html | grep -qv '^src="data:'; then
      fail "index.html loads a file: $(grep -o 'src="[^"]\{0,40\}' rep/index.html | grep -v data: | head -3)"
    fi
    [ -s rep/frequency_hz=36_top.png ] || fail "no frame of a point drawn from its state.bin"
    if grep -q "No frames" rep/index.html; then fail "a point without frames: $(grep -o 'No frames[^<]*' rep/index.html)"; fi
    # a preset: run as a sweep into rep2/runs first
    expect 0 "$bin" report tiny_sieve --seeds 2 -j 2 --out rep2 -q
    [ -s rep2/runs/tiny_sieve/seed-2/summary.json ] || fail "report did not run the preset's seeds"
    [ -s rep2/tiny_sieve_oblique.png ] || fail "no frame of the preset's bed"
  fi
  ;;
sweep_interrupt)
  # Ctrl-C: each running child gets one SIGINT and writes its partial outputs; nothing new starts
  # (600 s simulated: no child can finish before the signal, however fast the machine)
  "$bin" sweep tiny_sieve --vary vibration.frequency_hz=20,28,36 --seeds 2 -j 2 --out si \
    --set time.duration_s=600 >out.txt 2>err.txt &
  pid=$!
  for _ in $(seq 100); do [ -s "si/frequency_hz=20/seed-2/timeseries.csv" ] && break; sleep 0.1; done
  sleep 0.3
  kill -INT $pid
  wait $pid; got=$?
  [ "$got" -eq 130 ] || fail "exit $got after SIGINT, wanted 130; $(tail -3 err.txt)"
  mentions err.txt "interrupted"
  mentions "si/frequency_hz=20/seed-1/summary.json" '"partial": true'
  [ ! -e "si/frequency_hz=36" ] || fail "a run started after the interrupt"
  mentions si/sweep.json '"status": "not started"'
  [ -e si/aggregate.csv ] || fail "no aggregate.csv after the interrupt"
  ;;
reproduce_bad_input)
  # an unknown finding, seeds < 1, -j < 1 or a bad --set: exit 2 naming it, nothing created
  expect 2 "$bin" reproduce fig99 --out rp; mentions err.txt "unknown finding 'fig99'"; mentions err.txt "fig7a"
  expect 2 "$bin" reproduce fig7a --seeds 0 --out rp; mentions err.txt "--seeds must be at least 1 (got 0)"
  expect 2 "$bin" reproduce fig7a -j 0 --out rp; mentions err.txt "-j must be at least 1"
  expect 2 "$bin" reproduce fig7a --set contact.restitution_particle=2 --out rp
  mentions err.txt "contact.restitution_particle"
  expect 2 "$bin" reproduce fig7a; mentions err.txt "--out"
  [ ! -e rp ] || fail "a refused reproduce created its folder"
  expect 0 "$bin" reproduce --list fig7a; mentions out.txt "fig7_plate_20hz"; mentions out.txt "fig7_bead_20hz"
  ;;
reproduce_resume)
  # a tiny bed dropped onto the mesh (no settling): one seed, then two; the second run starts
  # only the two seed-2 runs and leaves the seed-1 runs as they were
  tiny="--set time.duration_s=0.03 --set particles.small_count=4 --set particles.large_count=8 --set particles.settle=false"
  expect 0 "$bin" reproduce fig7a --seeds 1 -j 2 --out rp $tiny
  [ -s rp/findings.md ] && [ -s rp/findings.html ] && [ -s rp/findings.json ] || fail "no findings tables"
  mentions rp/findings.md "Fig. 7a"; mentions rp/findings.md "inconclusive"  # one seed: no spread
  before=$(md5sum rp/fig7_plate_20hz/seed-1/summary.json rp/fig7_bead_20hz/seed-1/summary.json)
  expect 0 "$bin" reproduce fig7a --seeds 2 -j 2 --out rp $tiny
  [ "$(grep -c 'done before' out.txt)" -eq 2 ] || fail "the seed-1 runs were not kept: $(cat out.txt)"
  [ "$(grep -c 'seed-2 of' out.txt)" -eq 2 ] || fail "the seed-2 runs did not run: $(cat out.txt)"
  [ "$before" = "$(md5sum rp/fig7_plate_20hz/seed-1/summary.json rp/fig7_bead_20hz/seed-1/summary.json)" ] ||
    fail "a seed-1 run was run again"
  mentions rp/findings.md "fig7_bead_20hz 2"
  # --judge-only: nothing runs, the tables count what finished, jobs.txt lists the missing runs
  expect 0 "$bin" reproduce fig7a --seeds 3 --judge-only --out rp $tiny
  [ ! -e rp/fig7_plate_20hz/seed-3 ] || fail "--judge-only ran seed 3"
  mentions rp/findings.md "fig7_bead_20hz 2"; mentions rp/jobs.txt "particles.seed=3"
  ;;
reproduce_interrupt)
  # Ctrl-C after the first run (fig7_bead_20hz, seed 1) finished: exit 130, that run kept and
  # counted in the tables, the other preset not started
  tiny="--set time.duration_s=3 --set particles.small_count=4 --set particles.large_count=8 --set particles.settle=false"
  "$bin" reproduce fig7a --seeds 2 -j 1 --out ri $tiny >out.txt 2>err.txt &
  pid=$!
  for _ in $(seq 1200); do grep -qs '"partial": false' ri/fig7_bead_20hz/seed-1/summary.json && break; sleep 0.05; done
  kill -INT $pid
  wait $pid; got=$?
  [ "$got" -eq 130 ] || fail "exit $got after SIGINT, wanted 130; $(tail -3 err.txt)"
  mentions ri/fig7_bead_20hz/seed-1/summary.json '"partial": false'
  mentions ri/findings.md "fig7_plate_20hz"
  grep -qE "fig7_bead_20hz [12];" ri/findings.md || fail "the finished run is not in the tables: $(head -5 ri/findings.md)"
  mentions ri/sweep.json '"status": "not started"'
  ;;
*) echo "unknown case $case_name"; exit 1 ;;
esac
[ $failures -eq 0 ] && echo "ok: $case_name" && exit 0
exit 1
