"""The teaching example runs as a plain script (tiny duration and bed, the Agg backend)."""
import os
import subprocess
import sys

import pytest


def test_teaching_sweep_runs(tmp_path):
    source = os.environ.get("SIEVELAB_SOURCE_DIR")
    if not source:
        pytest.skip("SIEVELAB_SOURCE_DIR is not set")
    script = os.path.join(source, "examples", "python", "teaching_sweep.py")
    env = dict(os.environ, MPLBACKEND="Agg")
    subprocess.run([sys.executable, script, "--duration-s", "0.02", "--counts", "30", "60",
                    "--frequencies", "20", "36", "--out", str(tmp_path)], check=True, env=env)
    figure = tmp_path / "teaching_sweep.png"
    assert figure.exists() and figure.stat().st_size > 10_000
    assert (tmp_path / "teaching_sweep.csv").read_text().splitlines()[0] == "frequency_hz,final_residue,final_blocked_fraction"
