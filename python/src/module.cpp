// The `sievelab` Python module (the extension sievelab._sievelab): a scene loaded as the CLI loads
// it, stepped with the GIL released, its diagnostics and particles as NumPy arrays. docs/python.md
// is the user's page; python/sievelab/__init__.py re-exports what is defined here.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "app/outputs/number_format.hpp"
#include "app/scene/presets.hpp"
#include "app/scene/scene_file.hpp"
#include "app/scene/scene_keys.hpp"
#include "python/src/arrays.hpp"
#include "python/src/errors.hpp"
#include "python/src/scripted_run.hpp"
#include "python/src/sample_types.hpp"
#if defined(SIEVELAB_HAVE_RENDER)
#include "python/src/frame.hpp"
#endif

namespace py = pybind11;
using namespace pybind11::literals;

namespace sievelab {

namespace {

// One Python object: the run, and whether a call is stepping it with the GIL released (read and
// written only with the GIL held, so the GIL orders them).
struct PySimulation {
  std::unique_ptr<ScriptedRun> run;
  bool stepping = false;
};

// Any call but the stepping one, while another thread steps, would read a state being written.
ScriptedRun& idle(PySimulation& self) {
  if (self.stepping) throw std::runtime_error("this Simulation is stepping in another thread; wait for it");
  return *self.run;
}

class SteppingGuard {
 public:
  explicit SteppingGuard(PySimulation& self) : self_(self) {
    idle(self_);
    self_.stepping = true;
  }
  ~SteppingGuard() { self_.stepping = false; }
  SteppingGuard(const SteppingGuard&) = delete;
  SteppingGuard& operator=(const SteppingGuard&) = delete;

 private:
  PySimulation& self_;
};

// Steps while more() (asked before each step), the GIL released in chunks of about 50 ms of wall
// time; between chunks, with the GIL held, Python's signal handlers run: Ctrl-C raises
// KeyboardInterrupt there, between two whole steps, so the state is one of the run's own.
// The chunks' length decides only when a signal is seen, never a result.
template <typename More>
void step_while(PySimulation& self, More more) {
  SteppingGuard guard(self);
  constexpr auto kChunk = std::chrono::milliseconds(50);
  for (;;) {
    bool done = false;
    {
      py::gil_scoped_release release;
      const auto until = std::chrono::steady_clock::now() + kChunk;
      while (std::chrono::steady_clock::now() < until) {  // more() once per step it allows
        if ((done = !more())) break;
        self.run->step();
      }
    }
    if (PyErr_CheckSignals() != 0) throw py::error_already_set();
    if (done) return;
  }
}

// Settling is one call of the core: Ctrl-C is seen when it ends.
void settle(PySimulation& self) {
  SteppingGuard guard(self);
  {
    py::gil_scoped_release release;
    self.run->start();
  }
  if (PyErr_CheckSignals() != 0) throw py::error_already_set();
}

// A Python value as the value text of a --set override.
std::string override_value(py::handle value) {
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::float_>(value)) return format_toml_float(value.cast<double>());
  return py::str(value).cast<std::string>();  // int, or text as the CLI takes it ("plate", "auto")
}

// {"mesh.kind": "plate"} or ["mesh.kind=plate"]: the CLI's --set arguments.
std::vector<std::string> override_arguments(const py::object& overrides) {
  std::vector<std::string> out;
  if (overrides.is_none()) return out;
  if (py::isinstance<py::dict>(overrides)) {
    for (auto [key, value] : overrides.cast<py::dict>())
      out.push_back(py::str(key).cast<std::string>() + "=" + override_value(value));
  } else if (py::isinstance<py::str>(overrides)) {
    out.push_back(overrides.cast<std::string>());
  } else {
    for (py::handle item : overrides) out.push_back(py::str(item).cast<std::string>());
  }
  return out;
}

std::unique_ptr<PySimulation> make_simulation(LoadedScene loaded, int threads, bool allow_unstable) {
  SimulationOptions options;
  options.threads = threads;
  options.allow_unstable = allow_unstable;
  auto self = std::make_unique<PySimulation>();
  py::gil_scoped_release release;  // building the bed takes a while for a large scene
  self->run = std::make_unique<ScriptedRun>(std::move(loaded), options);
  return self;
}

py::object scene_value(const ScriptedRun& run, const std::string& path) {
  const SceneKey* key = find_scene_key(path);
  if (key == nullptr) {
    std::vector<std::string> names;
    for (const SceneKey& k : scene_keys()) names.push_back(k.path);
    const std::string hint = suggest(path, names);
    const SceneOrigin origin{"scene_value", 0};
    throw SceneFileError(origin.describe() + ": " + path + ": unknown key" + (hint.empty() ? "" : ", did you mean " + hint + "?"),
                         path, origin);
  }
  return std::visit([](const auto& v) { return py::cast(v); }, key->get(run.loaded().scene));
}

// One array of particle_arrays (the dict is a temporary: the array is taken out before it goes).
py::object particle_column(const ScriptedRun& run, const char* key) {
  const py::dict arrays = particle_arrays(run.simulation().particle_rows());
  return arrays[key];
}

py::dict energy_dict(const EnergyLedger& e) {
  return py::dict("kinetic_j"_a = e.kinetic_j, "potential_j"_a = e.potential_j, "elastic_j"_a = e.elastic_j,
                  "work_in_j"_a = e.work_in_j, "dissipated_j"_a = e.dissipated_j, "initial_j"_a = e.initial_j,
                  "residual_j"_a = e.residual_j());
}

py::list preset_list() {
  py::list out;
  for (const Preset& p : list_presets())
    out.append(py::dict("name"_a = p.name, "path"_a = p.path.string(), "description"_a = p.description));
  return out;
}

py::dict key_table() {
  py::dict out;
  for (const SceneKey& k : scene_keys()) out[py::str(k.path)] = describe_allowed(k);
  return out;
}

using SimulationClass = py::class_<PySimulation>;

// Settling, stepping and the live vibration change.
void bind_stepping(SimulationClass& c) {
  c.def("settle", &settle,
        "Settles the bed on the closed shutter (when the scene asks for it) and takes the sample at t = 0. "
        "Once; step() and run_until() call it first. Ctrl-C is seen when settling ends.");
  c.def("step", [](PySimulation& self, std::uint64_t n) { step_while(self, [left = n]() mutable { return left-- > 0; }); },
        "n"_a = 1, "n steps of dt_s (settling first if not yet done); the GIL is released meanwhile.");
  c.def("run_until",
        [](PySimulation& self, double t_s) { step_while(self, [&self, t_s] { return self.run->before(t_s); }); },
        "t_s"_a,
        "Steps until time_s reaches t_s (to within half a step), sampling every output.every_s as "
        "`sievelab run` does. Ctrl-C raises KeyboardInterrupt between two steps; the state is then a "
        "whole step's and run_until() goes on from it bit for bit.");
  c.def("run", [](PySimulation& self) {
        const double end_s = idle(self).loaded().scene.time.duration_s;
        step_while(self, [&self, end_s] { return self.run->before(end_s); });
      }, "run_until(time.duration_s): the whole run of `sievelab run`.");
  c.def("set_vibration", [](PySimulation& self, double f, double a) {
          ScriptedRun::check_vibration(f, a);
          if (!idle(self).started()) settle(self);  // settling starts the scene's own vibration
          self.run->set_vibration(f, a);
        },
        "frequency_hz"_a, "amplitude_m"_a,
        "Changes the vibration from the next step, mesh position and velocity continuous; each value is "
        "checked against its scene key's range (SceneError). Settles the bed first if not yet done.");

}

// The samples, the particles, the blocking map and the energy, as arrays and records; frames.
void bind_readings(SimulationClass& c) {
  c.def_property_readonly("sample", [](PySimulation& self) -> py::object {
        const Snapshot s = idle(self).simulation().snapshot();
        return s.curve.empty() ? py::none() : py::cast(s.curve.back());
      }, "The newest sample (a Sample; None before settle()).");
  c.def_property_readonly("last_cycle", [](PySimulation& self) -> py::object {
        const Snapshot s = idle(self).simulation().snapshot();
        return s.cycles.empty() ? py::none() : py::cast(s.cycles.back());
      }, "The newest completed vibration period's blocking (a CycleSample; None before the first).");
  c.def("timeseries", [](PySimulation& self) { return curve_arrays(idle(self).simulation().snapshot().curve); },
        "Every sample so far as NumPy arrays (copies), keyed by timeseries.csv's columns.");
  c.def("cycles", [](PySimulation& self) { return cycle_arrays(idle(self).simulation().snapshot().cycles); },
        "The completed vibration periods' blocking as NumPy arrays (copies), oldest first.");
  c.def("apertures", [](PySimulation& self, bool blocked_only) {
        return aperture_arrays(idle(self).simulation().apertures(), blocked_only);
      }, "blocked_only"_a = false,
      "The countable apertures at the newest sample (copies): index i, j, centre_m (n x 2), blocked, "
      "particle_id, blocked_since_s and the plug history (dwell_s, longest_dwell_s, distinct_plugs).");
  c.def("particles", [](PySimulation& self) { return particle_arrays(idle(self).simulation().particle_rows()); },
        "The particles now, ordered by id, as NumPy arrays (copies): id, position_m, velocity_mps, "
        "angular_velocity_rps (n x 3), radius_m, large.");
  c.def("positions_m", [](PySimulation& self) { return particle_column(idle(self), "position_m"); },
        "Particle centres (n x 3 float64, m), ordered by id; a copy.");
  c.def("velocities_mps", [](PySimulation& self) { return particle_column(idle(self), "velocity_mps"); },
        "Particle velocities (n x 3 float64, m/s), ordered by id; a copy.");
  c.def("radii_m", [](PySimulation& self) { return particle_column(idle(self), "radius_m"); },
        "Particle radii (n float64, m), ordered by id; a copy.");
  c.def("energy", [](PySimulation& self) { return energy_dict(idle(self).simulation().energy()); },
        "The energy ledger (J) and its residual.");

#if defined(SIEVELAB_HAVE_RENDER)
  c.def("frame", [](PySimulation& self, int width, int height, const std::string& view, const std::string& colour_by,
                    bool alpha) { return frame_image(idle(self).simulation().snapshot(), width, height, view, colour_by, alpha); },
        "width"_a = 640, "height"_a = 480, "view"_a = "oblique", "colour_by"_a = "size", "alpha"_a = false,
        "An off-screen frame as `sievelab run --frames` draws it: a height x width x 3 uint8 RGB image "
        "(x 4 with alpha), row 0 at the top. view: oblique, top or side; colour_by: size, speed or height.");
#endif
}

// State files and hashes, the scene as loaded, the scalar properties.
void bind_state_and_properties(SimulationClass& c) {
  c.def("save_state", [](PySimulation& self, const std::filesystem::path& path) { idle(self).save_state(path); },
        "path"_a, "The whole state to a file (the format of `sievelab run`'s state.bin: either resumes the other).");
  c.def("load_state", [](PySimulation& self, const std::filesystem::path& path) { idle(self).load_state(path); },
        "path"_a, "A state saved for this same scene (StateFileError otherwise, and nothing changes).");
  c.def("state_hash", [](PySimulation& self) { return idle(self).simulation().state_hash(); },
        "FNV-1a over the full state's bits (an int); summary.json's state_hash is state_hash_hex().");
  c.def("state_hash_hex", [](PySimulation& self) { return format_hex64(idle(self).simulation().state_hash()); },
        "The state hash as summary.json writes it (16 hex digits).");
  c.def("scene_value", [](PySimulation& self, const std::string& key) { return scene_value(idle(self), key); },
        "key"_a, "The value of a scene key as loaded, e.g. scene_value('vibration.frequency_hz').");
  c.def("to_toml", [](PySimulation& self) { return scene_to_toml(idle(self).loaded().scene); },
        "The resolved scene (overrides applied) as a scene file's text.");

  c.def_property_readonly("time_s", [](PySimulation& self) { return idle(self).simulation().time_s(); });
  c.def_property_readonly("step_count", [](PySimulation& self) { return idle(self).simulation().step_count(); });
  c.def_property_readonly("particle_count", [](PySimulation& self) { return idle(self).simulation().particle_count(); });
  c.def_property_readonly("threads", [](PySimulation& self) { return idle(self).simulation().threads(); });
  c.def_property_readonly("dt_s", [](PySimulation& self) { return idle(self).simulation().time_step().dt_s; });
  c.def_property_readonly("critical_dt_s", [](PySimulation& self) { return idle(self).simulation().time_step().critical_s; });
  c.def_property_readonly("every_s", [](PySimulation& self) { return idle(self).loaded().scene.output.every_s; });
  c.def_property_readonly("duration_s", [](PySimulation& self) { return idle(self).loaded().scene.time.duration_s; });
  c.def_property_readonly("settled", [](PySimulation& self) { return idle(self).started(); },
                          "Whether settle() has run (the bed settled and the sample at t = 0 taken).");
  c.def_property_readonly("mesh_z_m", [](PySimulation& self) { return idle(self).simulation().mesh_z_m(); });
  c.def_property_readonly("mesh_vz_mps", [](PySimulation& self) { return idle(self).simulation().mesh_vz_mps(); });
  c.def_property_readonly("name", [](PySimulation& self) { return idle(self).loaded().scene.name; });
  c.def_property_readonly("source", [](PySimulation& self) { return idle(self).loaded().source; });
  c.def_property_readonly("warnings", [](PySimulation& self) { return idle(self).simulation().warnings(); });
  c.def("__repr__", [](PySimulation& self) {
    if (self.stepping) return std::string("<sievelab.Simulation (stepping)>");
    const Simulation& sim = self.run->simulation();
    return "<sievelab.Simulation '" + self.run->loaded().scene.name + "': " + std::to_string(sim.particle_count()) +
           " particles, t = " + format_number(sim.time_s()) + " s>";
  });
}

void bind_simulation(py::module_& m) {
  SimulationClass c(m, "Simulation", R"(A scene, settled and vibrated as `sievelab run` does it.

Simulation(scene="default", overrides=None, *, threads=0, allow_unstable=False)
  scene: a scene file's path or a preset's name (sievelab.presets()).
  overrides: {"section.key": value} or ["section.key=value", ...], the CLI's --set.
  threads: 0 for all cores; results are the same bits on any count.
Raises SceneError for a key refused, naming it, StabilityError for a time step above the critical one.)");
  c.def(py::init([](const py::object& scene, const py::object& overrides, int threads, bool allow_unstable) {
          const std::string name = py::str(scene).cast<std::string>();  // a str or an os.PathLike
          LoadedScene loaded = load_scene_file(resolve_scene_argument(name), override_arguments(overrides));
          return make_simulation(std::move(loaded), threads, allow_unstable);
        }),
        "scene"_a = "default", "overrides"_a = py::none(), py::kw_only(), "threads"_a = 0, "allow_unstable"_a = false);
  c.def_static(
      "from_toml",
      [](const std::string& text, const py::object& overrides, const std::string& name, int threads, bool allow_unstable) {
        return make_simulation(load_scene_text(text, name, override_arguments(overrides)), threads, allow_unstable);
      },
      "text"_a, "overrides"_a = py::none(), py::kw_only(), "name"_a = "<toml>", "threads"_a = 0,
      "allow_unstable"_a = false, "A scene from TOML text (the scene file's format, docs/scene-format in DESIGN.md).");

  bind_stepping(c);
  bind_readings(c);
  bind_state_and_properties(c);
}

}  // namespace

}  // namespace sievelab

PYBIND11_MODULE(_sievelab, m) {
  using namespace sievelab;
  m.doc() = "sievelab: DEM simulation of vertical vibratory screening (docs/python.md)";
  m.attr("__version__") = SIEVELAB_VERSION;
  register_errors(m);
  bind_sample_types(m);
  bind_simulation(m);
  m.def("presets", &preset_list, "The preset scenes: [{'name', 'path', 'description'}], sorted by name.");
  m.def("scene_keys", &key_table, "Every scene key and its allowed values, as `sievelab keys` lists them.");
#if defined(SIEVELAB_HAVE_RENDER)
  m.attr("HAVE_RENDER") = true;
  // the GL context goes before the interpreter's teardown unloads anything it needs
  m.add_object("_release_frame_renderer", py::cpp_function(&release_frame_renderer));
  py::module_::import("atexit").attr("register")(m.attr("_release_frame_renderer"));
#else
  m.attr("HAVE_RENDER") = false;
#endif
}
