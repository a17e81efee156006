#include "python/src/sample_types.hpp"

#include <string>

#include "app/outputs/number_format.hpp"
#include "core/sim/snapshot.hpp"

namespace py = pybind11;

namespace sievelab {

void bind_sample_types(py::module_& m) {
  py::class_<Sample>(m, "Sample", "One sample of the bed diagnostics (DESIGN.md 'Definitions'); a row of timeseries.csv.")
      .def_readonly("t_s", &Sample::t_s)
      .def_readonly("residue", &Sample::residue, "small particles above the mesh / small particles at t = 0")
      .def_readonly("blocked_fraction", &Sample::blocked_fraction, "blocked / countable apertures")
      .def_readonly("rel_velocity_mps", &Sample::rel_velocity_mps, "mean vz of large minus small particles on the mesh")
      .def_readonly("small_bottom_fraction", &Sample::small_bottom_fraction,
                    "small particles within one large diameter of the mesh top / small particles on the mesh")
      .def_readonly("particles_left", &Sample::particles_left)
      .def_readonly("blocked_apertures", &Sample::blocked_apertures)
      .def("__repr__", [](const Sample& s) {
        return "Sample(t_s=" + format_number(s.t_s) + ", residue=" + format_number(s.residue) +
               ", blocked_fraction=" + format_number(s.blocked_fraction) + ", rel_velocity_mps=" +
               format_number(s.rel_velocity_mps) + ", small_bottom_fraction=" + format_number(s.small_bottom_fraction) +
               ", particles_left=" + std::to_string(s.particles_left) + ")";
      });
  py::class_<CycleSample>(m, "CycleSample", "Blocking over one vibration period (DESIGN.md 'cycle-resolved blocking').")
      .def_readonly("cycle", &CycleSample::cycle)
      .def_readonly("t_start_s", &CycleSample::t_start_s)
      .def_readonly("t_end_s", &CycleSample::t_end_s)
      .def_readonly("frequency_hz", &CycleSample::frequency_hz)
      .def_readonly("blocked_mean", &CycleSample::blocked_mean, "time mean of the blocked fraction over the period")
      .def_readonly("blocked_max", &CycleSample::blocked_max)
      .def_readonly("blocked_persistent", &CycleSample::blocked_persistent,
                    "apertures blocked through the whole period / countable")
      .def("__repr__", [](const CycleSample& c) {
        return "CycleSample(cycle=" + std::to_string(c.cycle) + ", t_start_s=" + format_number(c.t_start_s) +
               ", blocked_mean=" + format_number(c.blocked_mean) + ")";
      });
}

}  // namespace sievelab
