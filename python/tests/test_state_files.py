"""State files: the CLI's loads in Python and continues bit for bit; Python's loads back; one
saved for another scene is refused."""
import numpy as np

import sievelab
from conftest import SMALL_BED, run_cli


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
