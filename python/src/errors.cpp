#include "python/src/errors.hpp"

#include <exception>
#include <string>

#include "app/scene/scene_file.hpp"
#include "app/scene/scene_keys.hpp"
#include "core/io/binary_stream.hpp"
#include "core/sim/simulation.hpp"

namespace py = pybind11;

namespace sievelab {

namespace {

// Owned by the module (its attributes); borrowed here for the translator.
PyObject* g_scene_error = nullptr;
PyObject* g_stability_error = nullptr;
PyObject* g_state_file_error = nullptr;

PyObject* new_exception(py::module_& m, const char* name, PyObject* base, const char* doc) {
  const std::string qualified = std::string("sievelab.") + name;
  PyObject* type = PyErr_NewExceptionWithDoc(qualified.c_str(), doc, base, nullptr);
  if (type == nullptr) throw py::error_already_set();
  m.add_object(name, py::handle(type));  // the module keeps the reference
  return type;
}

// Raises type(message) with the given attributes set on the instance.
template <typename... Attributes>
void raise(PyObject* type, const std::string& message, Attributes&&... attributes) {
  py::object error = py::reinterpret_borrow<py::object>(type)(message);
  ((error.attr(attributes.first) = attributes.second), ...);
  PyErr_SetObject(type, error.ptr());
}

py::object allowed_of(const std::string& key) {
  const SceneKey* k = find_scene_key(key);
  if (k == nullptr) return py::none();
  return py::str(describe_allowed(*k));
}

void translate(std::exception_ptr p) {
  try {
    if (p) std::rethrow_exception(p);
  } catch (const SceneFileError& e) {
    raise(g_scene_error, e.what(), std::pair{"key", py::str(e.key())}, std::pair{"allowed", allowed_of(e.key())},
          std::pair{"where", py::str(e.origin().describe())});
  } catch (const StabilityError& e) {
    raise(g_stability_error, e.what(), std::pair{"step", py::int_(e.step())},
          std::pair{"particle_id", py::int_(e.particle_id())});
  } catch (const StateFileError& e) {
    PyErr_SetString(g_state_file_error, e.what());
  }
}

}  // namespace

void register_errors(py::module_& m) {
  g_scene_error = new_exception(
      m, "SceneError", PyExc_ValueError,
      "A scene, or a key of it, refused as `sievelab run` refuses it. The message is the CLI's "
      "('--set 'time.dt_s=1': time.dt_s: 1 is out of range (allowed: ...)'); .key names the key "
      "('' for a syntax error or a missing file), .allowed is its allowed range as text (None when "
      "the key is unknown), .where is where the value was written (file:line or the override).");
  g_stability_error = new_exception(
      m, "StabilityError", PyExc_RuntimeError,
      "A stability guard stopped the run (exit status 3 of the CLI): .step is the step, .particle_id "
      "the particle to blame (-1 when none is). The state is the one the guard found.");
  g_state_file_error = new_exception(m, "StateFileError", PyExc_OSError,
                                     "A state file that cannot be written, or is refused on loading "
                                     "(the simulation is unchanged then); the message names why.");
  py::register_exception_translator(&translate);
}

}  // namespace sievelab
