#!/usr/bin/python3
"""Both codes' seed-mean residue curves from a cross-check's work folder (WORK/sievelab_S and
WORK/liggghts_S for each seed S, as scripts/crosscheck_liggghts.sh leaves them): writes
t_s, the mean and standard deviation of each code's residue over the seeds, and their difference.

Usage: scripts/crosscheck_summary.py WORK OUT.csv SEED [SEED ...]
"""
import csv, statistics, sys
work, out = sys.argv[1], sys.argv[2]
seeds = sys.argv[3:]
def curve(path):
    with open(path) as f:
        return {round(float(r["t_s"]), 6): float(r["residue"]) for r in csv.DictReader(f) if r["residue"]}
sl = [curve(f"{work}/sievelab_{s}/timeseries.csv") for s in seeds]
lg = [curve(f"{work}/liggghts_{s}/timeseries.csv") for s in seeds]
ts = sorted(set.intersection(*(set(c) for c in sl + lg)))
def ms(cs, t):
    v = [c[t] for c in cs]
    return statistics.mean(v), (statistics.stdev(v) if len(v) > 1 else 0.0)
rows, worst, inside = [], 0.0, 0
for t in ts:
    a, sa = ms(sl, t); b, sb = ms(lg, t)
    spread = max(sa, sb)
    worst = max(worst, abs(a - b))
    inside += abs(a - b) <= 2 * (sa * sa + sb * sb) ** 0.5 + 1e-12
    rows.append((t, a, sa, b, sb, a - b))
with open(out, "w") as f:
    f.write("t_s,sievelab_residue_mean,sievelab_residue_std,liggghts_residue_mean,liggghts_residue_std,difference\n")
    for r in rows: f.write(",".join(f"{x:.6g}" for x in r) + "\n")
print(f"seeds={len(seeds)} samples={len(ts)} max_abs_difference={worst:.4f} "
      f"within_2_sigma_of_difference={inside}/{len(ts)} final: sievelab={rows[-1][1]:.4f}+-{rows[-1][2]:.4f} "
      f"liggghts={rows[-1][3]:.4f}+-{rows[-1][4]:.4f}  -> {out}")
