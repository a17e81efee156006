#!/usr/bin/env bash
# The peer benchmark of issue 7 in one command: the same scene in sievelab and, when
# `liggghts` is installed, in LIGGGHTS 3.8 (bench/peers/run_liggghts.sh), in the same run.
# LIGGGHTS settles the bed; sievelab starts from LIGGGHTS' settled state (its write_dump), so
# both vibrate the same bed; without LIGGGHTS sievelab uses its own settled bed (cached).
# --reps rounds, each LIGGGHTS then sievelab on the same fresh bed (seed = round). Prints, per
# code and thread count, the median of the rounds' runs: wall time of the timed run,
# particle-steps per second, real-time factor, the ratio sievelab / LIGGGHTS, the bed's mean
# height and contacts per particle, and sievelab's peak RSS (/usr/bin/time -v); then the median
# over rounds of each round's own ratio (the runs of one round see the same, drifting, host).
#   bench/run_bench.sh                                 # floor, 844 particles, 0.2 s, 3 reps, 1 and 2 threads
#   bench/run_bench.sh --scene woven --no-peer         # a sieve (sievelab only: LIGGGHTS has the floor here)
#   bench/run_bench.sh --scale 10 --reps 1 --timed-s 0.05
# Needs the build with -DSIEVELAB_BUILD_BENCH=ON (--build DIR, default build/).
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
build="${here}/../build" reps=3 threads="1 2" scene=floor scale=1 timed_s=0.2 peer=1 work=""
while [ $# -gt 0 ]; do
  case "$1" in
    --build) build="$2"; shift 2 ;;
    --reps) reps="$2"; shift 2 ;;
    --threads) threads="$2"; shift 2 ;;
    --scene) scene="$2"; shift 2 ;;
    --scale) scale="$2"; shift 2 ;;
    --timed-s) timed_s="$2"; shift 2 ;;
    --no-peer) peer=0; shift ;;
    --work) work="$2"; shift 2 ;;
    -h|--help) sed -n 2,15p "$0"; exit 0 ;;
    *) echo "run_bench.sh: unknown option '$1'" >&2; exit 2 ;;
  esac
done
probe="${build}/bench/sievelab_step_probe"
[ -x "$probe" ] || { echo "no $probe: configure with -DSIEVELAB_BUILD_BENCH=ON and build sievelab_step_probe" >&2; exit 2; }
[ -n "$work" ] || work="$(mktemp -d /tmp/sievelab-bench.XXXXXX)"
mkdir -p "$work"
results="$work/results.txt"
: > "$results"

# get(line, key): the value of key=value in a result line (for the awk programs below)
awk_get='function get(line, key,   i, n, kv, f) { n = split(line, f, " ")
  for (i = 1; i <= n; i++) { split(f[i], kv, "="); if (kv[1] == key) return kv[2] } return "" }'

# median (by wall_s) of the result lines on stdin
median_line() {
  awk '{ for (i = 1; i <= NF; i++) if ($i ~ /^wall_s=/) { split($i, kv, "="); w[NR] = kv[2] } line[NR] = $0 }
       END { n = NR; for (i = 1; i <= n; i++) idx[i] = i
             for (i = 1; i <= n; i++) for (j = i + 1; j <= n; j++) if (w[idx[j]] < w[idx[i]]) { t = idx[i]; idx[i] = idx[j]; idx[j] = t }
             if (n > 0) print line[idx[int((n + 1) / 2)]] " stat=median_of_" n }'
}

# Rounds, interleaved: in each, LIGGGHTS settles its bed (seed = round) and times its run, then
# sievelab vibrates that same bed on each thread count. The host is shared and its speed drifts
# by tens of per cent over minutes; runs side by side in time see the same machine, so each
# round gives its own ratio, and the table quotes the median of those beside the medians of
# each code's runs.
with_peer=0
if [ "$peer" = 1 ] && [ "$scene" = floor ] && command -v liggghts >/dev/null; then
  with_peer=1
elif [ "$peer" = 1 ] && [ "$scene" = floor ]; then
  echo "# liggghts not installed (apt-get install liggghts): sievelab only" >&2
fi
: > "$work/liggghts.txt"
for t in $threads; do : > "$work/sievelab.$t.txt"; done
for rep in $(seq 1 "$reps"); do
  dump_arg=()
  if [ "$with_peer" = 1 ]; then
    echo "# round ${rep}/${reps}: LIGGGHTS, scene floor, scale ${scale}" >&2
    "${here}/peers/run_liggghts.sh" --reps 1 --seed "$rep" --scale "$scale" --timed-s "$timed_s" \
      --work "$work/liggghts.$rep" | sed "s/ run=1\( \|\$\)/ run=${rep}\1/" >> "$work/liggghts.txt"
    dump_arg=(--dump "$work/liggghts.$rep/settled.1.dump")
  fi
  for t in $threads; do
    /usr/bin/time -v -o "$work/time.$t.$rep" "$probe" --mesh "$scene" --scale "$scale" --threads "$t" \
      --timed-s "$timed_s" --cache-dir "$work" "${dump_arg[@]}" | sed "s/ run=1\( \|\$\)/ run=${rep}\1/" > "$work/probe.$t.$rep"
    rss=$(awk -F': ' '/Maximum resident set size/ { print $2 }' "$work/time.$t.$rep")
    sed "s/\$/ time_v_max_rss_kib=${rss}/" "$work/probe.$t.$rep" >> "$work/sievelab.$t.txt"
  done
done
if [ "$with_peer" = 1 ]; then median_line < "$work/liggghts.txt" >> "$results"; fi
for t in $threads; do median_line < "$work/sievelab.$t.txt" >> "$results"; done

# the median over rounds of sievelab / LIGGGHTS (one rank) in particle-steps per wall second
round_ratios=""
if [ "$with_peer" = 1 ]; then
  for t in $threads; do
    r=$(awk "$awk_get"'
      FNR == 1 { file++ }
      { run = get($0, "run"); ps = get($0, "particle_steps_per_s") }
      file == 1 { ref[run] = ps }
      file == 2 && ref[run] > 0 { k++; q[k] = ps / ref[run] }
      END { for (i = 1; i <= k; i++) for (j = i + 1; j <= k; j++) if (q[j] < q[i]) { x = q[i]; q[i] = q[j]; q[j] = x }
            if (k > 0) printf "%.2f (rounds:", q[int((k + 1) / 2)]; for (i = 1; i <= k; i++) printf " %.2f", q[i]; if (k > 0) printf ")" }
    ' "$work/liggghts.txt" "$work/sievelab.$t.txt")
    # and the fastest run of each against the other's fastest: the runs least disturbed by the
    # host (whose slow spells are per process: a run is either ~25 % slow throughout or not)
    b=$(awk "$awk_get"'
             FNR == 1 { file++ }
             { w = get($0, "wall_s") + 0; if (!(file in best) || w < best[file]) best[file] = w }
             END { if (best[2] > 0) printf "%.2f (%.4f s against %.4f s)", best[1] / best[2], best[2], best[1] }' \
        "$work/liggghts.txt" "$work/sievelab.$t.txt")
    round_ratios="${round_ratios}sievelab ${t} thread(s) / LIGGGHTS 1 rank, median over rounds: ${r}; fastest run against fastest run: ${b}\n"
  done
fi

# the table
awk -v machine="$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//'), $(nproc) cores" "$awk_get"'
  { peer[NR] = get($0, "peer"); line[NR] = $0
    if (peer[NR] == "liggghts" && get($0, "ranks") == 1) { ref = get($0, "particle_steps_per_s"); refc = get($0, "particle_steps_per_cpu_s") } }
  END {
    printf "machine: %s; load1 at the end %s; sievelab hot loops: %s\n", machine, get(line[NR], "load1"), get(line[NR], "cpu_path")
    # ratio: particle-steps per wall second against LIGGGHTS on one rank; ratio_cpu: per CPU
    # second of the timed run (all threads), which a loaded machine disturbs less
    printf "%-9s %-6s %4s %7s %8s %10s %8s %6s %10s %9s %9s %7s %8s\n", "code", "scene", "thr", "n", "wall_s",
           "p-steps/s", "RTF", "ratio", "p-st/cpu-s", "ratio_cpu", "height_m", "contact", "RSS_KiB"
    for (r = 1; r <= NR; r++) {
      l = line[r]; th = get(l, "threads"); if (th == "") th = get(l, "ranks")
      ps = get(l, "particle_steps_per_s"); ratio = (ref > 0 ? sprintf("%.2f", ps / ref) : "-")
      pc = get(l, "particle_steps_per_cpu_s"); ratioc = (refc > 0 && pc > 0 ? sprintf("%.2f", pc / refc) : "-")
      rss = get(l, "time_v_max_rss_kib"); if (rss == "") rss = "-"
      printf "%-9s %-6s %4s %7s %8s %10s %8s %6s %10s %9s %9s %7s %8s\n", peer[r], get(l, "scene"), th, get(l, "n"),
             get(l, "wall_s"), ps, get(l, "realtime_factor"), ratio, pc, ratioc, get(l, "mean_height_m"),
             get(l, "contacts_per_particle"), rss
    }
    printf "(medians of the runs by wall time: %s)\n", get(line[NR], "stat")
  }' "$results"
printf "%b" "$round_ratios"
echo "# result lines: $results" >&2
