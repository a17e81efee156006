#!/usr/bin/python3
"""The --vtk dumps read by an independent reader: meshio (Debian's python3-meshio), which parses
VTK XML the way VTK does. Checks, for a short run of a small woven bed:
  - every dump listed in sievelab.pvd exists and reads;
  - particle count per dump = particles_left in timeseries.csv at that time, radii are the
    scene's two sizes, ids are unique;
  - the sieve moves rigidly by z(t) = A sin(2 pi F t) (DESIGN.md vibration) to 1e-9 m.
Usage: vtk_meshio_check.py SIEVELAB SCENE WORKDIR. Exit 0 pass, 1 fail, 77 skip (no meshio)."""
import csv, math, os, shutil, subprocess, sys
import xml.etree.ElementTree as ET

try:
    import meshio
    import numpy as np
except ImportError:
    print("SKIP: python3-meshio is not installed")
    sys.exit(77)

exe, scene, work = sys.argv[1:4]
shutil.rmtree(work, ignore_errors=True)
out = os.path.join(work, "run")
subprocess.run([exe, "run", scene, "--out", out, "--quiet", "--threads", "1",
                "--vtk", os.path.join(out, "vtk"), "--vtk-every", "0.02"], check=True)

def fail(msg):
    print("FAIL:", msg)
    sys.exit(1)

left = {round(float(r["t_s"]), 6): int(r["particles_left"])
        for r in csv.DictReader(open(os.path.join(out, "timeseries.csv")))}
datasets = ET.parse(os.path.join(out, "vtk", "sievelab.pvd")).getroot().iter("DataSet")
dumps = {}
for d in datasets:
    dumps.setdefault(float(d.get("timestep")), {})[d.get("name")] = d.get("file")
if len(dumps) < 3:
    fail(f"{len(dumps)} dumps in sievelab.pvd, wanted at least 3")

A, F = 1.5e-3, 28.0  # tiny_sieve.toml
sieve0 = None
for t, parts in sorted(dumps.items()):
    p = meshio.read(os.path.join(out, "vtk", parts["particles"]))
    n = len(p.points)
    key = round(t, 6)
    if key in left and n != left[key]:
        fail(f"t = {t}: {n} particles in the dump, {left[key]} in timeseries.csv")
    radii = set(np.round(p.point_data["radius_m"], 9))
    if not radii <= {0.0035, 0.00525}:
        fail(f"t = {t}: radii {sorted(radii)}")
    if len(set(p.point_data["id"].tolist())) != n:
        fail(f"t = {t}: ids not unique")
    s = meshio.read(os.path.join(out, "vtk", parts["sieve"])).points
    if sieve0 is None:
        sieve0, t0 = s, t
        continue
    dz = s[:, 2] - sieve0[:, 2]
    want = A * (math.sin(2 * math.pi * F * t) - math.sin(2 * math.pi * F * t0))
    if np.max(np.abs(dz - want)) > 1e-9 or np.max(np.abs(s[:, :2] - sieve0[:, :2])) > 1e-12:
        fail(f"t = {t}: sieve moved by {dz.min()}..{dz.max()} m, wanted {want}")
print(f"PASS: {len(dumps)} dumps read by meshio {meshio.__version__}")
