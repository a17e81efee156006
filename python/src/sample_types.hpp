// Sample and CycleSample (core/sim/snapshot.hpp) as read-only Python classes.
#pragma once
#include <pybind11/pybind11.h>

namespace sievelab {

void bind_sample_types(pybind11::module_& m);

}  // namespace sievelab
