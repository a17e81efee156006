// The module's exception classes and the translation of sievelab's C++ exceptions into them.
#pragma once
#include <pybind11/pybind11.h>

namespace sievelab {

// Adds to m: SceneError(ValueError) with .key, .allowed, .where (a scene key refused as the
// CLI refuses it, or a scene the physics cannot run), StabilityError(RuntimeError) with .step
// and .particle_id (a stability guard tripped), StateFileError(OSError) (a state file refused).
void register_errors(pybind11::module_& m);

}  // namespace sievelab
