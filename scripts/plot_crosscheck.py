#!/usr/bin/python3
"""Both codes' residue curves side by side, one panel per scene, from the CSVs that
scripts/crosscheck_liggghts.sh writes (t_s, sievelab_residue_mean/std, liggghts_residue_mean/std).

Usage: scripts/plot_crosscheck.py OUT.png NAME=CSV [NAME=CSV ...]
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read(path):
    cols = {}
    with open(path) as f:
        for row in csv.DictReader(f):
            for k, v in row.items():
                cols.setdefault(k, []).append(float(v))
    return cols


def main(out, specs):
    fig, axes = plt.subplots(1, len(specs), figsize=(4 * len(specs), 3.4), sharey=True, squeeze=False)
    for ax, spec in zip(axes[0], specs):
        name, _, path = spec.partition("=")
        c = read(path)
        t = c["t_s"]
        for code, colour in (("sievelab", "tab:blue"), ("liggghts", "tab:orange")):
            m, s = c[f"{code}_residue_mean"], c[f"{code}_residue_std"]
            ax.plot(t, m, color=colour, label="LIGGGHTS 3.8" if code == "liggghts" else "sievelab")
            ax.fill_between(t, [a - b for a, b in zip(m, s)], [a + b for a, b in zip(m, s)], color=colour, alpha=0.2)
        ax.set_title(name, fontsize=10)
        ax.set_xlabel("t (s)")
        ax.grid(alpha=0.3)
    axes[0][0].set_ylabel("residue R(t)")
    axes[0][0].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out, dpi=110)


if __name__ == "__main__":
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2:])
