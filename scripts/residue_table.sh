#!/usr/bin/env bash
# The residue table of the paper's Fig. 6, Fig. 7 and Fig. 10 presets (issue 3, "Must show"):
# every preset run over several seeds, one run at a time, then R(t) at t = 0.5, 1 and 2 s as
# mean +- sample standard deviation over the seeds, with the dt and the wall time of each run.
# DEM is chaotic: only the statistics over seeds are compared, never one trajectory.
#
# Usage: scripts/residue_table.sh [--sievelab PATH] [--runs DIR] [--seeds "1 2 3"]
#                                 [--presets "fig6_woven_20hz ..."] [--name NAME] [--threads N]
#                                 [--aggregate-only]
# Runs go to --runs (default /tmp/sievelab-residue-runs), one folder per preset and seed; a run
# whose summary.json exists is not run again, so the script resumes where it stopped. The
# machine is shared: runs are niced, one at a time, on --threads (default 1) threads.
# Writes, in docs/results/ (with --name NAME: residue_runs_NAME.csv, residue_curves_NAME.csv and
# the markers <!-- table:NAME:begin/end -->, for a second set of presets beside the first):
#   residue_runs.csv    one row per run: preset, seed, exit status, dt, wall time, R(0.5/1/2), B(2)
#   residue_curves.csv  per preset and sample time: mean and std over the seeds of residue,
#                       blocked_fraction, rel_velocity_mps, small_bottom_fraction (for plotting)
#   residue_table.md    the table, written between its <!-- table:begin --> / <!-- table:end -->
#                       markers (the prose around them is kept); created when missing.
set -euo pipefail

here=$(cd "$(dirname "$0")/.." && pwd)
sievelab=${SIEVELAB:-}
runs=/tmp/sievelab-residue-runs
seeds="1 2 3"
threads=1
aggregate_only=0
name=""
presets="fig6_woven_20hz fig6_woven_28hz fig6_woven_36hz
fig7_plate_20hz fig7_bead_20hz fig7_woven_20hz fig7_plate_36hz fig7_bead_36hz fig7_woven_36hz
fig10_0.7w_1.1w fig10_0.9w_1.1w fig10_0.7w_1.3w fig10_0.9w_1.3w"

while [ $# -gt 0 ]; do
  case $1 in
    --sievelab) sievelab=$2; shift 2 ;;
    --runs) runs=$2; shift 2 ;;
    --seeds) seeds=$2; shift 2 ;;
    --presets) presets=$2; shift 2 ;;
    --threads) threads=$2; shift 2 ;;
    --name) name=$2; shift 2 ;;
    --aggregate-only) aggregate_only=1; shift ;;
    -h|--help) sed -n '2,21p' "$0"; exit 0 ;;
    *) echo "residue_table.sh: unknown argument $1 (see --help)" >&2; exit 2 ;;
  esac
done
if [ -z "$sievelab" ]; then
  for candidate in "$here/build/app/sievelab" /tmp/build-sieve/app/sievelab "$(command -v sievelab || true)"; do
    if [ -x "$candidate" ]; then sievelab=$candidate; break; fi
  done
fi

results="$here/docs/results"
mkdir -p "$runs" "$results"

if [ "$aggregate_only" = 0 ]; then
  [ -x "$sievelab" ] || { echo "residue_table.sh: no sievelab executable (pass --sievelab PATH)" >&2; exit 2; }
  for preset in $presets; do
    for seed in $seeds; do
      dir="$runs/$preset/seed$seed"
      if [ -f "$dir/summary.json" ]; then continue; fi
      rm -rf "$dir"
      mkdir -p "$(dirname "$dir")"
      echo "$(date +%T) $preset seed $seed" >&2
      status=0
      nice -n 10 "$sievelab" run "$preset" --set "particles.seed=$seed" --threads "$threads" -q \
        --out "$dir" 2> "$runs/$preset/seed$seed.stderr" || status=$?
      echo "$status" > "$runs/$preset/seed$seed.status"
      if [ "$status" != 0 ]; then echo "  exit status $status: $(head -c 400 "$runs/$preset/seed$seed.stderr")" >&2; fi
    done
  done
fi

RUNS="$runs" SEEDS="$seeds" PRESETS="$presets" RESULTS="$results" NAME="$name" python3 - <<'PY'
import csv, json, math, os, statistics, datetime

runs, results = os.environ["RUNS"], os.environ["RESULTS"]
seeds = os.environ["SEEDS"].split()
presets = os.environ["PRESETS"].split()
name = os.environ["NAME"]
suffix = "_" + name if name else ""
begin_mark = "<!-- table:%sbegin -->" % (name + ":" if name else "")
end_mark = "<!-- table:%send -->" % (name + ":" if name else "")
times = [0.5, 1.0, 2.0]
columns = ["residue", "blocked_fraction", "rel_velocity_mps", "small_bottom_fraction"]


def read_series(path):
    with open(path) as f:
        return [{k: float(v) for k, v in row.items()} for row in csv.DictReader(f)]


def at(series, t):
    """The sample nearest to t (samples are every output.every_s), None if the run ended before."""
    if not series or series[-1]["t_s"] < t - 1e-6:
        return None
    return min(series, key=lambda r: abs(r["t_s"] - t))


def mean_std(values):
    values = [v for v in values if v is not None]
    if not values:
        return None, None, 0
    return statistics.fmean(values), (statistics.stdev(values) if len(values) > 1 else 0.0), len(values)


run_rows, curve_rows, table = [], [], []
for preset in presets:
    per_seed = {}
    for seed in seeds:
        d = os.path.join(runs, preset, "seed" + seed)
        status_file = os.path.join(runs, preset, "seed%s.status" % seed)
        status = open(status_file).read().strip() if os.path.exists(status_file) else "?"
        if not os.path.exists(os.path.join(d, "summary.json")):
            run_rows.append({"preset": preset, "seed": seed, "exit_status": status})
            continue
        summary = json.load(open(os.path.join(d, "summary.json")))
        series = read_series(os.path.join(d, "timeseries.csv"))
        per_seed[seed] = series
        row = {"preset": preset, "seed": seed, "exit_status": status, "dt_s": summary["dt_s"],
               "critical_dt_s": summary["critical_time_step"]["critical_s"],
               "wall_time_s": round(summary["wall_time_s"], 1), "sim_time_s": round(summary["sim_time_s"], 4)}
        for t in times:
            s = at(series, t)
            row["residue_%gs" % t] = "" if s is None else s["residue"]
        s = at(series, 2.0)
        row["blocked_fraction_2s"] = "" if s is None else s["blocked_fraction"]
        row["small_bottom_mean"] = statistics.fmean(r["small_bottom_fraction"] for r in series)
        run_rows.append(row)
    if not per_seed:
        continue
    # curves: the sample times of the first seed (all runs share output.every_s)
    first = next(iter(per_seed.values()))
    for ref in first:
        out = {"preset": preset, "t_s": round(ref["t_s"], 6)}
        n = 0
        for c in columns:
            m, sd, n = mean_std([at(s, ref["t_s"])[c] if at(s, ref["t_s"]) else None for s in per_seed.values()])
            out[c + "_mean"], out[c + "_std"] = m, sd
        out["seeds"] = n
        curve_rows.append(out)
    entry = {"preset": preset, "runs": [r for r in run_rows if r["preset"] == preset]}
    for t in times:
        entry[t] = mean_std([at(s, t)["residue"] if at(s, t) else None for s in per_seed.values()])
    entry["B2"] = mean_std([at(s, 2.0)["blocked_fraction"] if at(s, 2.0) else None for s in per_seed.values()])
    entry["bottom"] = mean_std([statistics.fmean(r["small_bottom_fraction"] for r in s) for s in per_seed.values()])
    table.append(entry)

run_fields = ["preset", "seed", "exit_status", "dt_s", "critical_dt_s", "wall_time_s", "sim_time_s",
              "residue_0.5s", "residue_1s", "residue_2s", "blocked_fraction_2s", "small_bottom_mean"]
with open(os.path.join(results, "residue_runs%s.csv" % suffix), "w", newline="") as f:
    w = csv.DictWriter(f, fieldnames=run_fields, restval="")
    w.writeheader()
    w.writerows(run_rows)
curve_fields = ["preset", "t_s", "seeds"] + [c + s for c in columns for s in ("_mean", "_std")]
with open(os.path.join(results, "residue_curves%s.csv" % suffix), "w", newline="") as f:
    w = csv.DictWriter(f, fieldnames=curve_fields)
    w.writeheader()
    for r in curve_rows:
        w.writerow({k: (("%.6g" % v) if isinstance(v, float) else v) for k, v in r.items()})


def pm(ms):
    m, sd, n = ms
    if m is None:
        return "—"
    return "%.3f ± %.3f%s" % (m, sd, "" if n == len(seeds) else " (n=%d)" % n)


lines = ["| preset | R(0.5 s) | R(1 s) | R(2 s) | B(2 s) | small at bottom (run mean) | dt (s) | wall time per run (s) |",
         "|---|---|---|---|---|---|---|---|"]
for e in table:
    dts = sorted({r.get("dt_s") for r in e["runs"] if r.get("dt_s")})
    walls = " / ".join(str(r["wall_time_s"]) if "wall_time_s" in r else
                       ("not run" if r["exit_status"] == "?" else "stopped: exit " + r["exit_status"])
                       for r in e["runs"])
    lines.append("| %s | %s | %s | %s | %s | %s | %s | %s |" % (
        e["preset"], pm(e[0.5]), pm(e[1.0]), pm(e[2.0]), pm(e["B2"]), pm(e["bottom"]),
        ", ".join("%g" % d for d in dts), walls))
stamp = "Seeds %s; generated by scripts/residue_table.sh on %s." % (
    ", ".join(seeds), datetime.date.today().isoformat())
block = begin_mark + "\n" + stamp + "\n\n" + "\n".join(lines) + "\n" + end_mark

doc = os.path.join(results, "residue_table.md")
text = open(doc).read() if os.path.exists(doc) else "# Residue table\n"
begin, end = text.find(begin_mark), text.find(end_mark)
if begin < 0 or end < 0:
    text = text.rstrip("\n") + "\n\n" + block + "\n"
else:
    text = text[:begin] + block + text[end + len(end_mark):]
open(doc, "w").write(text)
print("\n".join(lines))
PY
