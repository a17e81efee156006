#!/usr/bin/env python3
"""Run folders from the per-run records of scripts/residue_table.sh (docs/results/residue_runs*.csv:
R at 0.5, 1 and 2 s, B at 2 s and the run mean of small_bottom_fraction per preset and seed), so
that `sievelab reproduce --judge-only` judges the claims those numbers carry (residue and
small-at-bottom claims; the blocking-over-time and velocity claims need whole runs and stay
inconclusive).

Each record becomes DIR/<preset>/seed-<n>/timeseries.csv with samples at t = 0, 0.5, 1, 2 s
(R(0) = 1; small_bottom_fraction the run mean at every sample, so its window mean is the run
mean; blocked_fraction given at 2 s only) and a summary.json that marks it finished with the
overrides `particles.seed=<n>`.

Usage: scripts/findings_from_records.py DIR docs/results/residue_runs.csv [more.csv ...]
then:  sievelab reproduce --seeds 3 --judge-only --out DIR
"""
import csv
import json
import os
import sys


def main(out_dir, records):
    for path in records:
        with open(path) as f:
            for r in csv.DictReader(f):
                if r["exit_status"] != "0":
                    continue
                run = os.path.join(out_dir, r["preset"], f"seed-{r['seed']}")
                os.makedirs(run, exist_ok=True)
                sb = r["small_bottom_mean"]
                with open(os.path.join(run, "timeseries.csv"), "w") as t:
                    t.write("t_s,residue,blocked_fraction,small_bottom_fraction\n")
                    t.write(f"0,1,nan,{sb}\n0.5,{r['residue_0.5s']},nan,{sb}\n")
                    t.write(f"1,{r['residue_1s']},nan,{sb}\n2,{r['residue_2s']},{r['blocked_fraction_2s']},{sb}\n")
                with open(os.path.join(run, "summary.json"), "w") as s:
                    json.dump({"partial": False, "overrides": [f"particles.seed={r['seed']}"],
                               "from_record": path}, s)


if __name__ == "__main__":
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2:])
