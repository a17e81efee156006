"""set_vibration mid-run changes the bed's motion from the next step on."""
import numpy as np
import pytest

import sievelab
from conftest import SMALL_BED


def test_set_vibration_mid_run_changes_the_sample():
    steady = sievelab.Simulation("default", SMALL_BED, threads=1)
    changed = sievelab.Simulation("default", SMALL_BED, threads=1)
    for sim in (steady, changed):
        sim.run_until(0.02)
    assert changed.state_hash() == steady.state_hash()
    changed.set_vibration(28.0, 0.0)  # stop the mesh: A ramps to 0 over one 28 Hz period (36 ms)
    assert changed.state_hash() == steady.state_hash()  # it takes effect at the next step
    changed.step()
    steady.step()
    # no jump: z and v are continuous, the amplitude moves from 1.5 mm along a smoothstep
    assert abs(changed.mesh_z_m - steady.mesh_z_m) < 1e-9
    for sim in (steady, changed):
        sim.run_until(0.08)
    assert changed.mesh_z_m == 0.0 and changed.mesh_vz_mps == 0.0  # at rest once the ramp is over
    assert steady.mesh_vz_mps != 0.0
    assert changed.state_hash() != steady.state_hash()
    a, b = steady.sample, changed.sample
    assert a.t_s == b.t_s
    assert (a.rel_velocity_mps, a.small_bottom_fraction) != (b.rel_velocity_mps, b.small_bottom_fraction)
    # the samples up to the change are the same
    ts_a, ts_b = steady.timeseries(), changed.timeseries()
    np.testing.assert_array_equal(ts_a["rel_velocity_mps"][:3], ts_b["rel_velocity_mps"][:3])


def test_set_vibration_before_settling_settles_first_and_keeps_the_change():
    sim = sievelab.Simulation("default", SMALL_BED, threads=1)
    with pytest.raises(sievelab.SceneError):
        sim.set_vibration(-1.0, 0.001)
    assert not sim.settled  # a refused value changes nothing, not even settling
    sim.set_vibration(28.0, 0.0)
    assert sim.settled
    sim.run_until(0.05)  # past the ramp (one 28 Hz period): the scene's own 1.5 mm did not come back
    assert sim.mesh_z_m == 0.0 and sim.mesh_vz_mps == 0.0
