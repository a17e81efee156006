"""sievelab: DEM simulation of vertical vibratory screening, from Python.

    import sievelab
    sim = sievelab.Simulation("default", {"vibration.frequency_hz": 36, "time.duration_s": 0.5})
    sim.run()                                # settle, then vibrate for time.duration_s
    curve = sim.timeseries()                 # NumPy arrays: t_s, residue, blocked_fraction, ...
    print(sim.sample.residue, sim.state_hash_hex())

The same scene and seed give the same state_hash as `sievelab run`. docs/python.md has the API.
"""
import os as _os

# An installed package carries the presets beside it (the source tree's are found without this).
_scenes = _os.path.join(_os.path.dirname(__file__), "scenes")
if _os.path.isdir(_scenes):
    _os.environ.setdefault("SIEVELAB_SCENES_DIR", _scenes)

from ._sievelab import (  # noqa: E402
    HAVE_RENDER,
    CycleSample,
    Sample,
    SceneError,
    Simulation,
    StabilityError,
    StateFileError,
    __version__,
    presets,
    scene_keys,
)

__all__ = [
    "HAVE_RENDER",
    "CycleSample",
    "Sample",
    "SceneError",
    "Simulation",
    "StabilityError",
    "StateFileError",
    "__version__",
    "presets",
    "scene_keys",
]
