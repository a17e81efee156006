"""The same scene and seed give the CLI's state and samples bit for bit, with or without the
settled-bed cache, and the state files of either load in the other."""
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


def test_the_cli_state_file_loads_in_python_and_python_continues_it(small_run, tmp_path):
    half = dict(SMALL_BED, **{"time.duration_s": 0.03})
    summary, _ = run_cli(tmp_path, half, "--threads", "1", "--no-bed-cache")
    sim = sievelab.Simulation("default", SMALL_BED, threads=1)
    sim.load_state(tmp_path / "state.bin")
    assert sim.state_hash_hex() == summary["state_hash"]
    sim.run()  # on to 0.05 s: the uninterrupted run's state
    assert sim.state_hash() == small_run.state_hash()
    np.testing.assert_array_equal(sim.timeseries()["residue"], small_run.timeseries()["residue"])


def test_a_state_saved_by_python_loads_back_bit_for_bit(tmp_path):
    sim = sievelab.Simulation("default", SMALL_BED, threads=1)
    sim.run_until(0.02)
    sim.save_state(tmp_path / "state.bin")
    expected = sim.state_hash()
    sim.run_until(0.03)
    sim.load_state(tmp_path / "state.bin")
    assert sim.state_hash() == expected and abs(sim.time_s - 0.02) < 0.5 * sim.dt_s


def test_a_state_of_another_scene_is_refused_and_changes_nothing(tmp_path):
    sim = sievelab.Simulation("default", SMALL_BED, threads=1)
    sim.settle()
    sim.save_state(tmp_path / "state.bin")
    other = sievelab.Simulation("default", dict(SMALL_BED, **{"vibration.frequency_hz": 36}), threads=1)
    before = other.state_hash()
    try:
        other.load_state(tmp_path / "state.bin")
        raise AssertionError("a state saved for another scene was accepted")
    except sievelab.StateFileError as e:
        assert "frequency_hz" in str(e)
    assert other.state_hash() == before
