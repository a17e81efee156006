#!/usr/bin/env python3
"""The findings matrix: finding (and claim) x choice -> verdict, from the findings.json that
`sievelab reproduce` writes into each choice's folder.

Usage: scripts/findings_matrix.py NAME=DIR [NAME=DIR ...] > matrix.md
"""
import json
import os
import sys

SHORT = {"reproduced": "**yes**", "not reproduced": "no", "inconclusive": "?"}


def load(spec):
    name, _, path = spec.partition("=")
    with open(os.path.join(path, "findings.json")) as f:
        return name, json.load(f)


def seeds_text(report):
    done = report["finished"].values()
    return f"{min(done)}–{max(done)}" if done and min(done) != max(done) else str(min(done, default=0))


def main(specs):
    choices = [load(s) for s in specs]
    names = [n for n, _ in choices]
    print("| finding | claim | " + " | ".join(names) + " |")
    print("|---|---|" + "---|" * len(names))
    print("| | seeds per preset | " + " | ".join(seeds_text(r) for _, r in choices) + " |")
    first = choices[0][1]
    for fi, finding in enumerate(first["findings"]):
        cells = []
        for _, r in choices:
            f = next((g for g in r["findings"] if g["id"] == finding["id"]), None)
            cells.append(SHORT.get(f["verdict"], "–") if f else "–")
        print(f"| **{finding['figure']}** | *finding* | " + " | ".join(cells) + " |")
        for ci, claim in enumerate(finding["claims"]):
            cells = []
            for _, r in choices:
                f = next((g for g in r["findings"] if g["id"] == finding["id"]), None)
                if not f:
                    cells.append("–")
                    continue
                c = f["claims"][ci]
                v = "–" if c["value"] is None else f"{c['value']:.3g}"
                se = "" if c["se"] is None else f" ± {c['se']:.2g}"
                cells.append(f"{SHORT[c['verdict']]} ({v}{se})")
            print(f"| {finding['id']} | {claim['statement']} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    main(sys.argv[1:])
