#!/usr/bin/env bash
# Every speed and memory target of the bench (bench/README.md "Targets") in one command, with
# the machine, the load and the commit. Five blocks, each in --rounds interleaved rounds (the
# runs of one round sit side by side in time, so they see the same, drifting, host):
#   1 rtf     `sievelab run default --set time.duration_s=0.5` on 2 threads (and 1), bed from the
#             settled-bed cache: summary.json real_time_factor             target >= 1.0 (2 thr)
#             and the window's own readout, `xvfb-run sievelab-gui --run-for 0.5 --quit` (its
#             defaults), against the 2-thread stepping of the same round      target >= 0.9
#   2 floor   one thread, vibrated floor, particle-steps/s against LIGGGHTS 3.8, on LIGGGHTS'
#             settled bed (its write_dump) and on sievelab's (make_scene.py from-sievelab)
#                                                                          target >= 2.0x both
#   3 plate   one thread, plate sieve (LIGGGHTS: the plate STL, fix mesh/surface + move/mesh
#             wiggle), same bed (LIGGGHTS' settled dump), same dt              target >= 50x
#   4 scale   cost per particle-step at 84,400 against 844, one vibration cycle, 1 and 2
#             threads (sievelab_step_probe --scale 100)                      target <= 1.3x
#   5 memory  peak RSS (/usr/bin/time -v) of `sievelab run default` with and without frames,
#             `sievelab check default`, and runs of the same settled bed at 844 and 84,400
#             spheres; the increment per particle     targets < 150 MB at 84,400, < 1 KiB/particle
#   bench/run_bench.sh                      # all blocks, 3 rounds (about 10 min)
#   bench/run_bench.sh --quick              # tiny timed windows, 1 round (about 2 min)
#   bench/run_bench.sh --only "2 3" --rounds 5
# Needs the build with -DSIEVELAB_BUILD_BENCH=ON (--build DIR, default build/) and its targets
# sievelab and sievelab_step_probe; LIGGGHTS (`liggghts`) for blocks 2 and 3. Settled beds of
# the probe are cached in --cache-dir (default BUILD/bench, as sievelab_bench_step's): the
# first run settles the 84,400 bed once (minutes). Result lines stay in --work.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
build="${here}/../build" rounds=3 quick=0 only="1 2 3 4 5" work="" cache_dir=""
while [ $# -gt 0 ]; do
  case "$1" in
    --build) build="$2"; shift 2 ;;
    --rounds|--reps) rounds="$2"; shift 2 ;;  # (--reps: the same)
    --quick) quick=1; shift ;;
    --only) only="$2"; shift 2 ;;
    --work) work="$2"; shift 2 ;;
    --cache-dir) cache_dir="$2"; shift 2 ;;
    -h|--help) sed -n 2,26p "$0"; exit 0 ;;
    *) echo "run_bench.sh: unknown option '$1'" >&2; exit 2 ;;
  esac
done
build="$(realpath "$build")"
probe="${build}/bench/sievelab_step_probe" app="${build}/app/sievelab" gui="${build}/app/gui/sievelab-gui"
for x in "$probe" "$app"; do
  [ -x "$x" ] || { echo "run_bench.sh: no $x (configure with -DSIEVELAB_BUILD_BENCH=ON, build sievelab and sievelab_step_probe)" >&2; exit 2; }
done
[ -n "$cache_dir" ] || cache_dir="${build}/bench"
[ -n "$work" ] || work="$(mktemp -d /tmp/sievelab-bench.XXXXXX)"
mkdir -p "$work" "$cache_dir"
work="$(realpath "$work")"
make_scene="python3 ${here}/peers/make_scene.py"

# the timed windows (simulated seconds): full, or --quick
cycle_s=0.0357142857  # one vibration period at 28 Hz: 3,571 steps of 1e-5 s
if [ "$quick" = 1 ]; then
  rounds=1 rtf_s=0.05 floor_s=0.02 plate_s=0.01 scan_s=0.00714 run_s=0.1 big_run_s=0.002
else
  rtf_s=0.5 floor_s=0.2 plate_s=0.2 scan_s=$cycle_s run_s="" big_run_s=0.02
fi
has_peer=0
command -v liggghts >/dev/null && has_peer=1
wants() { case " $only " in *" $1 "*) return 0 ;; *) return 1 ;; esac; }
load1() { cut -d' ' -f1 /proc/loadavg; }
# get KEY < result line: the value of KEY=value
get() { tr ' ' '\n' | sed -n "s/^$1=//p" | head -1; }
# stats: numbers on stdin, one per round -> "median (rounds: a b c)", the rounds in their order
stats() { awk '{ v[NR] = $1; s[NR] = $1 } END { if (NR == 0) { print "-"; exit }
  for (i = 1; i <= NR; i++) for (j = i + 1; j <= NR; j++) if (s[j] < s[i]) { t = s[i]; s[i] = s[j]; s[j] = t }
  printf "%.3g (rounds:", s[int((NR + 1) / 2)]; for (i = 1; i <= NR; i++) printf " %.3g", v[i]; print ")" }'; }
median() { sort -g | awk '{ v[NR] = $1 } END { if (NR) print v[int((NR + 1) / 2)] }'; }
verdict() {  # verdict VALUE OP TARGET: met / MISSED (--quick: no verdict, only the comparison)
  awk -v v="$1" -v op="$2" -v t="$3" -v q="$quick" 'BEGIN { if (v == "") { print "no value"; exit }
    ok = (op == ">=" ? v >= t : op == "<=" ? v <= t : v < t)
    print (q == 1 ? "no verdict in --quick (it would read " (ok ? "met" : "MISSED") ")" : ok ? "met" : "MISSED") }'
}
block_begin() { echo; echo "== $1 (load1 before: $(load1))"; }
block_end() { echo "   (load1 after: $(load1))"; }
summary_line() {  # summary_line BLOCK VALUE OP TARGET TEXT
  echo "$1  $5  target $3 $4: $(verdict "$2" "$3" "$4")" >> "$work/summary.txt"
  echo "   => $5  target $3 $4: $(verdict "$2" "$3" "$4")"
}
# probe_run LABEL ARGS...: one timed probe run, its result line appended to LABEL.txt
probe_run() {
  local label="$1"; shift
  "$probe" --cache-dir "$cache_dir" "$@" | tee -a "$work/$label.txt" | sed 's/^/   /'
}
# liggghts_run LABEL ARGS...: one LIGGGHTS run (run_liggghts.sh), its result line in LABEL.txt
liggghts_run() {
  local label="$1"; shift
  "${here}/peers/run_liggghts.sh" --reps 1 "$@" 2> >(grep -v ' triangles -> ' >&2) | tee -a "$work/$label.txt" | sed 's/^/   /'
}
# ratio_per_round A B [KEY]: A's KEY (particle-steps per wall second) over B's, line by line
# (the same round); KEY particle_steps_per_cpu_s: per CPU second, which load disturbs less
ratio_per_round() {
  paste -d'\n' "$work/$1.txt" "$work/$2.txt" | awk -v key="${3:-particle_steps_per_s}" '
    { p = 0; for (i = 1; i <= NF; i++) { split($i, kv, "="); if (kv[1] == key) p = kv[2] } }
    NR % 2 == 1 { a = p } NR % 2 == 0 && p > 0 { print a / p }'
}
# cpu_ratio A B: the per-CPU-second ratio's median and rounds, for the => lines
cpu_ratio() { echo "per CPU second $(ratio_per_round "$1" "$2" particle_steps_per_cpu_s | stats)"; }
: > "$work/summary.txt"

# ---- the machine
echo "sievelab bench, $(date -u '+%Y-%m-%d %H:%M UTC'), commit $(git -C "$here" rev-parse --short HEAD)$(git -C "$here" diff --quiet HEAD -- :/ 2>/dev/null || echo ' (with local changes)')"
cpu_field() { grep -m1 "^$1" /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//'; }
echo "machine: $(cpu_field 'model name') (family $(cpu_field 'cpu family'), model $(cpu_field 'model\s')), $(nproc) cores, $(awk '/MemTotal/ { printf "%.0f GiB", $2 / 1048576 }' /proc/meminfo)"
echo "mode: $([ "$quick" = 1 ] && echo "--quick (tiny windows: the tool runs; the figures are not the targets' measure)" || echo full), ${rounds} round(s); LIGGGHTS: $([ "$has_peer" = 1 ] && echo "$(command -v liggghts)" || echo 'not installed: blocks 2 and 3 skipped')"
# the probe settles (once, cached) the beds the blocks use, and reports the hot loops' clone
"$probe" --cache-dir "$cache_dir" --mesh floor --reps 0 >/dev/null
cpu_path=$("$probe" --cache-dir "$cache_dir" --mesh floor --timed-s 0.0001 | get cpu_path)
echo "sievelab hot loops (cpu_path): ${cpu_path}; settled beds: ${cache_dir}; result lines: ${work}"
# What a second thread can give the step on this host: how long a cache line takes between two
# threads (every barrier and every pair across the blocks pays it), and each core's own speed
# on the woven step (the step's two blocks wait for the slower core). A host whose cores
# differ, or lie far apart, caps block 1's two-thread figure whatever the code does.
split="${build}/bench/sievelab_split_probe"
[ -x "$split" ] && echo "cores: $("$split" --line-only)"
if command -v taskset >/dev/null; then
  for c in $(seq 0 $(( $(nproc) - 1 ))); do
    line=$(taskset -c "$c" "$probe" --cache-dir "$cache_dir" --mesh woven --threads 1 --timed-s "$([ "$quick" = 1 ] && echo 0.01 || echo 0.1)")
    echo "core $c alone, woven step, 1 thread: realtime_factor=$(get realtime_factor <<<"$line")"
  done
fi

# ---- 1: real-time factor of `sievelab run default` (the stepping; the bed from the cache)
if wants 1; then
  block_begin "1 rtf: sievelab run default --set time.duration_s=${rtf_s}, threads 2 and 1"
  "$app" run default --threads 2 --set time.duration_s=0.001 --out "$work/rtf.warm" --force -q  # fills the bed cache
  : > "$work/rtf.1.txt"; : > "$work/rtf.2.txt"; : > "$work/rtf.window.txt"; : > "$work/rtf.window_ratio.txt"
  has_window=0
  [ -x "$gui" ] && command -v xvfb-run >/dev/null && has_window=1
  for r in $(seq 1 "$rounds"); do
    for t in 2 1; do
      out="$work/rtf.$t.$r"
      "$app" run default --threads "$t" --set time.duration_s="$rtf_s" --out "$out" --force -q
      read -r rtf cached < <(python3 -c 'import json, sys; s = json.load(open(sys.argv[1]))
print("%.4f" % s["real_time_factor"], s.get("bed_from_cache"))' "$out/summary.json")
      echo "   round $r threads $t: real_time_factor=$rtf bed_from_cache=$cached load1=$(load1)"
      echo "$rtf" >> "$work/rtf.$t.txt"
    done
    if [ "$has_window" = 1 ]; then
      # the window as a user opens it (its defaults), under Xvfb and llvmpipe; its summary line
      line=$(xvfb-run -a "$gui" --scene default --run-for "$rtf_s" --quit 2>&1 | grep 'real-time factor' | tail -1)
      wrtf=$(sed -n 's/.*real-time factor \([0-9.]*\)).*/\1/p' <<<"$line")
      fps=$(sed -n 's/.*window \([0-9.]*\) frames\/s.*/\1/p' <<<"$line")
      solo=$(sed -n 's/.*; \([0-9]*\) % of the steps on the simulation thread alone.*/\1/p' <<<"$line")
      steps_us=$(sed -n 's/.*alone (\([0-9.]*\) us each there, \([0-9.]*\) us on all threads).*/solo_step_us=\1 pooled_step_us=\2/p' <<<"$line")
      frame_ms=$(sed -n 's/.*, \([0-9.]*\) ms each (events to swap; the bed \([0-9.]*\) ms of it).*/frame_ms=\1 bed_ms=\2/p' <<<"$line")
      echo "   round $r window: real_time_factor=${wrtf:-none} frames_per_s=${fps:-none} ${frame_ms:-}${frame_ms:+ }steps_on_one_thread=${solo:-?}% ${steps_us:-}${steps_us:+ }load1=$(load1)"
      echo "$wrtf" >> "$work/rtf.window.txt"
      awk -v w="$wrtf" -v c="$(tail -1 "$work/rtf.2.txt")" 'BEGIN { if (w != "" && c > 0) print w / c }' >> "$work/rtf.window_ratio.txt"
    fi
  done
  echo "   1 thread: $(stats < "$work/rtf.1.txt")"
  summary_line 1 "$(median < "$work/rtf.2.txt")" ">=" 1.0 \
    "default woven scene, 2 threads, dt 1e-5 s, real-time factor $(stats < "$work/rtf.2.txt")"
  if [ "$has_window" = 1 ]; then
    echo "   window: real-time factor $(stats < "$work/rtf.window.txt")"
    summary_line 1 "$(median < "$work/rtf.window_ratio.txt")" ">=" 0.9 \
      "sievelab-gui (its defaults, llvmpipe under Xvfb) against the 2-thread stepping of its round $(stats < "$work/rtf.window_ratio.txt")"
  else
    echo "   window: skipped (no ${gui} or no xvfb-run)"
  fi
  block_end
fi

# ---- 2: vibrated floor, one thread, against LIGGGHTS on both beds
if wants 2 && [ "$has_peer" = 1 ]; then
  block_begin "2 floor: 844 spheres, 1 thread, ${floor_s} s at dt 1e-5 s, against LIGGGHTS 3.8 (1 rank)"
  # sievelab's settled bed (the probe's cached one) as a LIGGGHTS read_data file
  "$probe" --cache-dir "$cache_dir" --mesh floor --write-bed "$work/sievelab-bed.txt" --reps 0
  $make_scene from-sievelab --bed "$work/sievelab-bed.txt" --out "$work/sievelab-bed.data" >/dev/null
  for f in lig.lbed sl.lbed lig.sbed sl.sbed; do : > "$work/floor.$f.txt"; done
  for r in $(seq 1 "$rounds"); do
    echo "   round $r, LIGGGHTS' bed (settled by LIGGGHTS, seed $r), then sievelab on it:"
    liggghts_run floor.lig.lbed --seed "$r" --timed-s "$floor_s" --work "$work/floor.lig.$r"
    probe_run floor.sl.lbed --mesh floor --threads 1 --timed-s "$floor_s" --dump "$work/floor.lig.$r/settled.1.dump"
    echo "   round $r, sievelab's bed (settled by sievelab), LIGGGHTS then sievelab:"
    liggghts_run floor.lig.sbed --bed "$work/sievelab-bed.data" --timed-s "$floor_s" --work "$work/floor.sbed.$r"
    probe_run floor.sl.sbed --mesh floor --threads 1 --timed-s "$floor_s"
  done
  for bed in lbed sbed; do
    name=$([ $bed = lbed ] && echo "LIGGGHTS' settled bed" || echo "sievelab's settled bed")
    ratio_per_round floor.sl.$bed floor.lig.$bed > "$work/floor.ratio.$bed.txt"
    summary_line 2 "$(median < "$work/floor.ratio.$bed.txt")" ">=" 2.0 \
      "floor, 1 thread, ${name}: sievelab / LIGGGHTS particle-steps/s $(stats < "$work/floor.ratio.$bed.txt"); $(cpu_ratio floor.sl.$bed floor.lig.$bed)"
  done
  block_end
elif wants 2; then
  echo "2  floor: skipped (no liggghts)" >> "$work/summary.txt"
fi

# ---- 3: plate sieve, one thread, against LIGGGHTS with the plate as an STL mesh
if wants 3 && [ "$has_peer" = 1 ]; then
  block_begin "3 plate: 844 spheres, 1 thread, ${plate_s} s at dt 1e-5 s, LIGGGHTS with the plate STL"
  : > "$work/plate.lig.txt"; : > "$work/plate.sl.txt"
  for r in $(seq 1 "$rounds"); do
    echo "   round $r (the bed settled by LIGGGHTS on the closed shutter, seed $r):"
    liggghts_run plate.lig --scene plate --seed "$r" --timed-s "$plate_s" --work "$work/plate.lig.$r"
    probe_run plate.sl --mesh plate --threads 1 --timed-s "$plate_s" --dump "$work/plate.lig.$r/settled.1.dump"
  done
  ratio_per_round plate.sl plate.lig > "$work/plate.ratio.txt"
  summary_line 3 "$(median < "$work/plate.ratio.txt")" ">=" 50 \
    "plate sieve, 1 thread: sievelab / LIGGGHTS particle-steps/s $(stats < "$work/plate.ratio.txt"); $(cpu_ratio plate.sl plate.lig)"
  block_end
elif wants 3; then
  echo "3  plate: skipped (no liggghts)" >> "$work/summary.txt"
fi

# ---- 4: 84,400 against 844 per particle-step, one cycle after 300 warm-up steps
if wants 4; then
  block_begin "4 scale: floor, ${scan_s} s (one cycle: ${cycle_s} s) after 0.003 s, 844 and 84,400 spheres"
  [ -f "$cache_dir/settled-bed-x100.txt" ] || echo "   (settling the 84,400 bed once into $cache_dir: minutes)"
  "$probe" --cache-dir "$cache_dir" --mesh floor --scale 100 --threads 2 --reps 0
  for t in 1 2; do : > "$work/scale.1.$t.txt"; : > "$work/scale.100.$t.txt"; done
  for r in $(seq 1 "$rounds"); do
    for t in 1 2; do
      for k in 1 100; do
        probe_run "scale.$k.$t" --mesh floor --scale "$k" --threads "$t" --warmup-s 0.003 --timed-s "$scan_s"
      done
    done
  done
  for t in 1 2; do
    # cost per particle-step = 1 / particle-steps per second; the ratio is 844's rate over 84,400's
    ratio_per_round "scale.1.$t" "scale.100.$t" > "$work/scale.ratio.$t.txt"
    summary_line 4 "$(median < "$work/scale.ratio.$t.txt")" "<=" 1.3 \
      "84,400 spheres, ${t} thread(s): cost per particle-step against 844's $(stats < "$work/scale.ratio.$t.txt"); $(cpu_ratio "scale.1.$t" "scale.100.$t")"
  done
  block_end
fi

# ---- 5: peak RSS
rss_of() { awk -F': ' '/Maximum resident set size/ { print $2 }' "$1"; }
timed_rss() {  # timed_rss KEY LABEL CMD...: peak RSS (KiB) of CMD into mem.KEY.rss
  local key="mem.$1" label="$2"; shift 2
  /usr/bin/time -v -o "$work/$key.time" "$@" > "$work/$key.log" 2>&1 ||
    { echo "   $label failed: $work/$key.log" >&2; tail -5 "$work/$key.log" >&2; return 1; }
  rss_of "$work/$key.time" > "$work/$key.rss"
  printf "   %-44s peak RSS %8s KiB (%.1f MB)\n" "$label" "$(cat "$work/$key.rss")" "$(awk '{ print $1 * 1024 / 1e6 }' "$work/$key.rss")"
}
if wants 5; then
  block_begin "5 memory: peak RSS (/usr/bin/time -v), the runs on 2 threads"
  dur=(); [ -n "$run_s" ] && dur=(--set time.duration_s="$run_s")
  echo "   sievelab run default${run_s:+ --set time.duration_s=$run_s} (the bed from the cache):"
  timed_rss run "run default" "$app" run default --threads 2 "${dur[@]}" --out "$work/mem.run.out" --force -q
  timed_rss frames "run default --frames" "$app" run default --threads 2 "${dur[@]}" --out "$work/mem.frames.out" --force -q \
    --frames "$work/mem.frames.out/frames"
  timed_rss check "check default" "$app" check default
  # the same woven scene from a settled bed given as [[particle]] tables, at 844 and 84,400
  # (the 84,400 bed is settled once by the probe: Simulation::settle at that size takes hours)
  for k in 1 100; do
    n=$((844 * k))
    "$probe" --cache-dir "$cache_dir" --mesh woven --scale "$k" --write-bed "$work/woven-bed-x$k.txt" --reps 0
    $make_scene bed-to-toml --bed "$work/woven-bed-x$k.txt" --out "$work/woven-x$k.toml" >/dev/null
    # the column 0.2 sqrt(K) m wide, widened by the settled bed's overlap with its wall (~0.01 mm)
    d=$(awk -v k="$k" 'BEGIN { m = 0.1 * sqrt(k) } { r = sqrt($1 * $1 + $2 * $2) + $10 / 2; if (r > m) m = r }
                       END { printf "%.9g", 2 * m + 1e-9 }' "$work/woven-bed-x$k.txt")
    timed_rss "x$k" "run of the woven bed, $n spheres" "$app" run "$work/woven-x$k.toml" --threads 2 \
      --set column.diameter_m="$d" --set time.duration_s="$big_run_s" --out "$work/mem.x$k.out" --force -q
  done
  # the parse of the scene file alone, and the simulator alone (the probe: the same beds, no
  # scene file, no outputs), to split the run's peak into its parts
  timed_rss check.x100 "check of the 84,400 [[particle]] file" "$app" check "$work/woven-x100.toml" \
    --set column.diameter_m="$d"
  for k in 1 100; do
    timed_rss "probe.x$k" "sievelab_step_probe --mesh woven, $((844 * k))" "$probe" --cache-dir "$cache_dir" \
      --mesh woven --scale "$k" --threads 2 --timed-s "$big_run_s"
  done
  big=$(cat "$work/mem.x100.rss") small=$(cat "$work/mem.x1.rss")
  per=$(awk -v a="$big" -v b="$small" 'BEGIN { printf "%.3f", (a - b) / (84400 - 844) }')
  per_probe=$(awk -v a="$(cat "$work/mem.probe.x100.rss")" -v b="$(cat "$work/mem.probe.x1.rss")" \
    'BEGIN { printf "%.3f", (a - b) / (84400 - 844) }')
  # MB = 10^6 bytes (/usr/bin/time reports KiB)
  summary_line 5 "$(awk -v a="$big" 'BEGIN { print a * 1024 / 1e6 }')" "<" 150 \
    "run at 84,400 spheres: peak RSS $(awk -v a="$big" 'BEGIN { printf "%.1f MB (%.1f MiB)", a * 1024 / 1e6, a / 1024 }')"
  # the verdict on the simulator's own increment: both runs now peak in the plots' GL stack, a
  # fixed ~105 MB that hides what the bed adds
  summary_line 5 "$per_probe" "<" 1 \
    "increment from 844 to 84,400: ${per_probe} KiB per particle (the simulator, the probe; the runs' peaks: ${per})"
  echo "5  peak RSS: run default $(cat "$work/mem.run.rss") KiB, with frames $(cat "$work/mem.frames.rss") KiB, check $(cat "$work/mem.check.rss") KiB, the woven bed's run at 844 ${small} KiB, at 84,400 ${big} KiB (check of that file alone $(cat "$work/mem.check.x100.rss") KiB; the probe at 84,400 $(cat "$work/mem.probe.x100.rss") KiB)" >> "$work/summary.txt"
  block_end
fi

echo
echo "== summary ($(date -u '+%H:%M UTC'), load1 $(load1)$([ "$quick" = 1 ] && echo ', --quick: not a measure of the targets'))"
sed 's/^/   /' "$work/summary.txt"
