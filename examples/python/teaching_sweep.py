#!/usr/bin/env python3
"""A frequency sweep for teaching: residue and blocking curves at a few vibration frequencies, and
a frame of the bed, from the sievelab Python module (docs/python.md).

    PYTHONPATH=build/python python3 examples/python/teaching_sweep.py --out sweep
    # quick: a small bed and a short run
    PYTHONPATH=build/python python3 examples/python/teaching_sweep.py --duration-s 0.1 --counts 30 60

Writes OUT/teaching_sweep.png (the curves and a frame) and OUT/teaching_sweep.csv (the final
residue and blocked fraction at each frequency). At Gamma = A (2 pi F)^2 / g above 1 the bed
leaves the mesh each period; the paper (Fig. 6) finds the woven mesh's residue falls fastest
near 28 Hz at A = 1.5 mm.
"""
import argparse
import csv
import math
import os

import matplotlib

matplotlib.use(os.environ.get("MPLBACKEND", "Agg"))
import matplotlib.pyplot as plt  # noqa: E402

import sievelab  # noqa: E402


def arguments():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--scene", default="default", help="a preset or a scene file (default: default)")
    parser.add_argument("--frequencies", type=float, nargs="+", default=[20.0, 28.0, 36.0], help="Hz")
    parser.add_argument("--amplitude-m", type=float, default=1.5e-3)
    parser.add_argument("--duration-s", type=float, default=1.0, help="simulated seconds of vibration")
    parser.add_argument("--counts", type=int, nargs=2, metavar=("SMALL", "LARGE"),
                        help="sphere counts (default: the scene's); a small bed settles in seconds")
    parser.add_argument("--out", default=".", help="folder for the figure and the table")
    return parser.parse_args()


def run_at(args, frequency_hz):
    overrides = {"vibration.frequency_hz": frequency_hz, "vibration.amplitude_m": args.amplitude_m,
                 "time.duration_s": args.duration_s}
    if args.counts:
        overrides["particles.small_count"], overrides["particles.large_count"] = args.counts
        overrides["column.diameter_m"] = 0.08
    sim = sievelab.Simulation(args.scene, overrides)
    sim.run()  # settles the bed, then vibrates; Ctrl-C stops it between two steps
    return sim


def main():
    args = arguments()
    os.makedirs(args.out, exist_ok=True)
    figure, (residue_axes, blocked_axes, frame_axes) = plt.subplots(1, 3, figsize=(14, 4))
    rows = []
    sim = None
    for frequency_hz in args.frequencies:
        sim = run_at(args, frequency_hz)
        curve = sim.timeseries()
        gamma = args.amplitude_m * (2 * math.pi * frequency_hz) ** 2 / 9.81
        label = f"{frequency_hz:g} Hz (Γ = {gamma:.1f})"
        residue_axes.plot(curve["t_s"], curve["residue"], label=label)
        blocked_axes.plot(curve["t_s"], curve["blocked_fraction"], label=label)
        rows.append((frequency_hz, sim.sample.residue, sim.sample.blocked_fraction))
        print(f"{label}: residue {sim.sample.residue:.3f}, blocked {sim.sample.blocked_fraction:.3f}, "
              f"state_hash {sim.state_hash_hex()}")
    residue_axes.set(xlabel="t (s)", ylabel="residue", title="small spheres left above the mesh")
    blocked_axes.set(xlabel="t (s)", ylabel="blocked fraction", title="apertures blocked")
    residue_axes.legend()
    if sievelab.HAVE_RENDER:
        frame_axes.imshow(sim.frame(480, 360))
        frame_axes.set_title(f"the bed at {args.frequencies[-1]:g} Hz, t = {sim.time_s:.2f} s")
    frame_axes.axis("off")
    figure.tight_layout()
    figure.savefig(os.path.join(args.out, "teaching_sweep.png"), dpi=100)
    with open(os.path.join(args.out, "teaching_sweep.csv"), "w", newline="") as f:
        table = csv.writer(f)
        table.writerow(["frequency_hz", "final_residue", "final_blocked_fraction"])
        table.writerows(rows)


if __name__ == "__main__":
    main()
