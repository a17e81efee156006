"""The same scene and seed give the CLI's state and samples bit for bit, with or without the
settled-bed cache."""
import os

import numpy as np

import sievelab
from conftest import SMALL_BED, run_cli

COLUMNS = ["t_s", "residue", "blocked_fraction", "rel_velocity_mps", "small_bottom_fraction",
           "particles_left", "blocked_apertures"]


def test_state_hash_and_timeseries_equal_the_cli_without_the_bed_cache(small_run, tmp_path):
    summary, csv_columns = run_cli(tmp_path, SMALL_BED, "--threads", "1", "--no-bed-cache")
    assert small_run.state_hash_hex() == summary["state_hash"]
    assert small_run.step_count == summary["total_steps"]
    ours = small_run.timeseries()
    for key in COLUMNS:  # the CSV's shortest round-trip decimals read back to the same doubles
        if key == "t_s":  # the CSV rounds times to the step's resolution (0.03, not 0.029999999999998948)
            np.testing.assert_allclose(ours[key], csv_columns[key], rtol=0, atol=1e-12, err_msg=key)
        else:
            np.testing.assert_array_equal(ours[key], csv_columns[key], err_msg=key)


def test_state_hash_equals_the_cli_with_the_bed_cache_and_two_threads(small_run, tmp_path):
    env = dict(os.environ, SIEVELAB_BED_CACHE=str(tmp_path / "beds"))
    first, _ = run_cli(tmp_path / "first", SMALL_BED, "--threads", "2", env=env)
    second, _ = run_cli(tmp_path / "second", SMALL_BED, "--threads", "2", env=env)
    assert not first["bed_from_cache"] and second["bed_from_cache"]
    assert first["state_hash"] == second["state_hash"] == small_run.state_hash_hex()
    two_threads = sievelab.Simulation("default", SMALL_BED, threads=2)
    two_threads.run()
    assert two_threads.threads == 2
    assert two_threads.state_hash() == small_run.state_hash()


def test_state_hash_hex_is_the_int_hash_in_hex(small_run):
    assert small_run.state_hash_hex() == format(small_run.state_hash(), "016x")
