"""Shared pieces of the Python module's tests: a small scene and the CLI to compare with.

ctest runs these with PYTHONPATH at BUILD/python and SIEVELAB_CLI at the built `sievelab`
(python/CMakeLists.txt).
"""
import csv
import json
import os
import subprocess

import numpy as np
import pytest

import sievelab

# The default scene with a bed of 90 spheres in a narrower column: it settles in about a second,
# and 0.05 s of vibration (5000 steps of 1e-5 s) crosses the mesh's first blocking events.
SMALL_BED = {
    "particles.small_count": 30,
    "particles.large_count": 60,
    "column.diameter_m": 0.08,
    "time.duration_s": 0.05,
}


def cli_path():
    path = os.environ.get("SIEVELAB_CLI")
    if not path or not os.path.exists(path):
        pytest.skip("SIEVELAB_CLI does not name the built sievelab executable")
    return path


def set_arguments(overrides):
    args = []
    for key, value in overrides.items():
        args += ["--set", f"{key}={value}"]
    return args


def run_cli(out_dir, overrides, *extra, env=None):
    """`sievelab run default` into out_dir; returns (summary.json as a dict, timeseries columns)."""
    command = [cli_path(), "run", "default", *set_arguments(overrides), "--out", str(out_dir), "--force", "-q", *extra]
    subprocess.run(command, check=True, env=env)
    with open(os.path.join(out_dir, "summary.json")) as f:
        summary = json.load(f)
    with open(os.path.join(out_dir, "timeseries.csv")) as f:
        rows = list(csv.DictReader(f))
    columns = {key: np.array([float(r[key]) for r in rows]) for key in rows[0]}
    return summary, columns


@pytest.fixture(scope="module")
def small_run():
    """The small bed run to its end from Python, on one thread."""
    sim = sievelab.Simulation("default", SMALL_BED, threads=1)
    sim.run()
    return sim
