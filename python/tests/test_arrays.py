"""Arrays come out with the right shapes, dtypes and units (SI, named by their suffix)."""
import numpy as np
import pytest

import sievelab
from conftest import SMALL_BED


def test_particles_are_in_metres_and_ordered_by_id(small_run):
    p = small_run.particles()
    n = small_run.particle_count
    assert p["id"].dtype == np.uint32 and p["id"].shape == (n,)
    assert np.all(np.diff(p["id"].astype(np.int64)) > 0)
    for key in ("position_m", "velocity_mps", "angular_velocity_rps"):
        assert p[key].dtype == np.float64 and p[key].shape == (n, 3), key
    assert p["radius_m"].dtype == np.float64 and p["radius_m"].shape == (n,)
    assert p["large"].dtype == np.bool_
    # radii are the scene's diameters / 2 in metres (7 mm and 10.5 mm spheres)
    np.testing.assert_allclose(p["radius_m"][~p["large"]], 0.0035, rtol=1e-12)
    np.testing.assert_allclose(p["radius_m"][p["large"]], 0.00525, rtol=1e-12)
    # inside the 80 mm column: a sphere pressing on the soft wall overlaps it by microns, far under
    # 1 % of the small radius (35 um); a unit slip (mm for m) would put them 1000 times out
    r_xy = np.hypot(p["position_m"][:, 0], p["position_m"][:, 1])
    assert np.all(r_xy + p["radius_m"] <= 0.04 + 0.01 * 0.0035)
    np.testing.assert_array_equal(small_run.positions_m(), p["position_m"])
    np.testing.assert_array_equal(small_run.velocities_mps(), p["velocity_mps"])
    np.testing.assert_array_equal(small_run.radii_m(), p["radius_m"])


def test_arrays_are_copies(small_run):
    positions = small_run.positions_m()
    positions[:] = 0
    assert np.any(small_run.positions_m() != 0)


def test_timeseries_columns_are_on_the_output_grid(small_run):
    ts = small_run.timeseries()
    samples = round(small_run.duration_s / small_run.every_s) + 1  # t = 0, 0.01, ..., 0.05
    for key in ("t_s", "residue", "blocked_fraction", "rel_velocity_mps", "small_bottom_fraction"):
        assert ts[key].dtype == np.float64 and ts[key].shape == (samples,), key
    for key in ("particles_left", "blocked_apertures"):
        assert ts[key].dtype == np.int64 and ts[key].shape == (samples,), key
    np.testing.assert_allclose(ts["t_s"], np.arange(samples) * small_run.every_s, atol=0.5 * small_run.dt_s)
    assert ts["residue"][0] == 1.0 and np.all(np.diff(ts["residue"]) <= 0)  # sieved spheres do not come back
    assert np.all((ts["blocked_fraction"] >= 0) & (ts["blocked_fraction"] <= 1))
    sample = small_run.sample
    assert isinstance(sample, sievelab.Sample)
    assert (sample.t_s, sample.residue, sample.blocked_fraction, sample.rel_velocity_mps, sample.small_bottom_fraction) \
        == (ts["t_s"][-1], ts["residue"][-1], ts["blocked_fraction"][-1], ts["rel_velocity_mps"][-1],
            ts["small_bottom_fraction"][-1])


def test_apertures_and_their_plug_history(small_run):
    a = small_run.apertures()
    n = len(a["i"])
    assert n > 0
    assert a["centre_m"].dtype == np.float64 and a["centre_m"].shape == (n, 2)
    assert np.all(np.hypot(a["centre_m"][:, 0], a["centre_m"][:, 1]) < 0.04)  # countable: inside the column
    for key in ("i", "j"):
        assert a[key].dtype == np.int64 and a[key].shape == (n,)
    assert a["blocked"].dtype == np.bool_
    for key in ("blocked_since_s", "dwell_s", "longest_dwell_s"):
        assert a[key].dtype == np.float64 and a[key].shape == (n,), key
    for key in ("particle_id", "distinct_plugs"):
        assert a[key].dtype == np.uint32 and a[key].shape == (n,), key
    assert np.all(a["longest_dwell_s"] >= a["dwell_s"])
    blocked = small_run.apertures(blocked_only=True)
    assert len(blocked["i"]) == int(a["blocked"].sum()) == small_run.sample.blocked_apertures
    assert np.all(blocked["blocked"])
    assert np.all(np.isin(blocked["particle_id"], small_run.particles()["id"]))


def test_cycle_statistics_are_columns_of_one_length(small_run):
    c = small_run.cycles()
    n = len(c["cycle"])
    assert c["cycle"].dtype == np.int64
    for key in ("t_start_s", "t_end_s", "frequency_hz", "blocked_mean", "blocked_max", "blocked_persistent"):
        assert c[key].dtype == np.float64 and c[key].shape == (n,), key
    assert (small_run.last_cycle is None) == (n == 0)


def test_energy_ledger_balances(small_run):
    e = small_run.energy()
    assert e["kinetic_j"] >= 0 and e["dissipated_j"] >= 0
    # the run's own integration error, well under the energy put through (core/sim/energy.hpp)
    assert abs(e["residual_j"]) < 0.01 * (e["work_in_j"] + e["dissipated_j"] + e["initial_j"])


@pytest.mark.skipif(not sievelab.HAVE_RENDER, reason="built without the off-screen renderer")
def test_a_frame_is_an_rgb_image(small_run):
    image = small_run.frame(160, 120)
    assert image.dtype == np.uint8 and image.shape == (120, 160, 3)
    assert image.std() > 5  # a picture, not a blank
    top = small_run.frame(64, 48, view="top", colour_by="speed", alpha=True)
    assert top.shape == (48, 64, 4) and np.all(top[:, :, 3] == 255)
    with pytest.raises(ValueError, match="view"):
        small_run.frame(64, 48, view="under")


def test_a_simulation_before_settling_has_no_sample():
    sim = sievelab.Simulation("default", SMALL_BED, threads=1)
    assert sim.sample is None and not sim.settled and sim.time_s == 0
    assert len(sim.timeseries()["t_s"]) == 0
    assert sim.particle_count == 90
