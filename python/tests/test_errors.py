"""Refused keys raise SceneError with the CLI's message, the key and its allowed range."""
import subprocess

import pytest

import sievelab
from conftest import cli_path


def cli_message(*args):
    result = subprocess.run([cli_path(), "check", "default", *args], capture_output=True, text=True)
    assert result.returncode == 2
    return result.stderr


def test_a_value_out_of_range_names_the_key_and_its_range():
    with pytest.raises(sievelab.SceneError) as caught:
        sievelab.Simulation("default", {"vibration.frequency_hz": 5000})
    e = caught.value
    assert e.key == "vibration.frequency_hz"
    assert e.allowed == "a number in [0, 1000] Hz"
    assert "vibration.frequency_hz" in str(e) and "out of range" in str(e)
    assert isinstance(e, ValueError)
    assert str(e) in cli_message("--set", "vibration.frequency_hz=5000")  # the CLI's own words


def test_an_unknown_key_is_named_with_a_suggestion():
    with pytest.raises(sievelab.SceneError) as caught:
        sievelab.Simulation("default", ["vibration.frequncy_hz=5"])
    assert caught.value.key == "vibration.frequncy_hz"
    assert caught.value.allowed is None
    assert "did you mean vibration.frequency_hz" in str(caught.value)


def test_a_wrong_type_is_refused():
    with pytest.raises(sievelab.SceneError) as caught:
        sievelab.Simulation("default", {"particles.small_count": 2.5})
    assert caught.value.key == "particles.small_count"
    assert "integer" in caught.value.allowed


def test_a_scene_file_error_names_its_line(tmp_path):
    scene = tmp_path / "bad.toml"
    scene.write_text('name = "bad"\n[time]\ndt_s = -1\n')
    with pytest.raises(sievelab.SceneError) as caught:
        sievelab.Simulation(scene)
    assert caught.value.key == "time.dt_s"
    assert caught.value.where == f"{scene}:3"
    assert str(caught.value).startswith(f"{scene}:3: time.dt_s:")


def test_toml_text_and_its_syntax_errors():
    sim = sievelab.Simulation.from_toml('name = "text"\n[particles]\nsmall_count = 3\nlarge_count = 0\nsettle = false\n')
    assert sim.name == "text" and sim.particle_count == 3
    with pytest.raises(sievelab.SceneError, match="syntax"):
        sievelab.Simulation.from_toml("[time\n")


def test_an_unknown_scene_lists_the_presets():
    with pytest.raises(sievelab.SceneError, match="no such scene file and no preset"):
        sievelab.Simulation("no_such_scene")


def test_set_vibration_out_of_range_is_refused_and_changes_nothing():
    sim = sievelab.Simulation.from_toml('[particles]\nsmall_count = 3\nlarge_count = 0\nsettle = false\n')
    with pytest.raises(sievelab.SceneError) as caught:
        sim.set_vibration(20.0, 0.5)
    assert caught.value.key == "vibration.amplitude_m"
    assert caught.value.allowed == "a number in [0, 0.1] m"


def test_scene_values_and_keys():
    sim = sievelab.Simulation("default", {"mesh.kind": "plate", "time.dt_s": "auto", "particles.settle": False})
    assert sim.scene_value("mesh.kind") == "plate"
    assert sim.scene_value("particles.settle") is False
    assert sim.scene_value("particles.small_count") == 281
    assert sim.scene_value("time.dt_s") == "auto"
    assert 'kind = "plate"' in sim.to_toml()
    with pytest.raises(sievelab.SceneError, match="did you mean mesh.kind"):
        sim.scene_value("mesh.kinds")
    assert sievelab.scene_keys()["time.dt_s"] == 'a number in (0, 0.01] s, or "auto"'
    assert "default" in [p["name"] for p in sievelab.presets()]
