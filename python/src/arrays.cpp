#include "python/src/arrays.hpp"

#include <array>

namespace py = pybind11;

namespace sievelab {

namespace {

// An n x 3 float64 array: vector(row) gives the three components.
template <typename Row, typename Vector>
py::array_t<double> vectors(const std::vector<Row>& rows, Vector vector) {
  py::array_t<double> out({static_cast<py::ssize_t>(rows.size()), py::ssize_t{3}});
  auto view = out.mutable_unchecked<2>();
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const std::array<double, 3> v = vector(rows[k]);
    for (py::ssize_t c = 0; c < 3; ++c) view(static_cast<py::ssize_t>(k), c) = v[static_cast<std::size_t>(c)];
  }
  return out;
}

}  // namespace

py::dict curve_arrays(const std::vector<Sample>& curve) {
  py::dict d;
  d["t_s"] = column<double>(curve, [](const Sample& s) { return s.t_s; });
  d["residue"] = column<double>(curve, [](const Sample& s) { return s.residue; });
  d["blocked_fraction"] = column<double>(curve, [](const Sample& s) { return s.blocked_fraction; });
  d["rel_velocity_mps"] = column<double>(curve, [](const Sample& s) { return s.rel_velocity_mps; });
  d["small_bottom_fraction"] = column<double>(curve, [](const Sample& s) { return s.small_bottom_fraction; });
  d["particles_left"] = column<std::int64_t>(curve, [](const Sample& s) { return s.particles_left; });
  d["blocked_apertures"] = column<std::int64_t>(curve, [](const Sample& s) { return s.blocked_apertures; });
  return d;
}

py::dict cycle_arrays(const std::vector<CycleSample>& cycles) {
  py::dict d;
  d["cycle"] = column<std::int64_t>(cycles, [](const CycleSample& c) { return c.cycle; });
  d["t_start_s"] = column<double>(cycles, [](const CycleSample& c) { return c.t_start_s; });
  d["t_end_s"] = column<double>(cycles, [](const CycleSample& c) { return c.t_end_s; });
  d["frequency_hz"] = column<double>(cycles, [](const CycleSample& c) { return c.frequency_hz; });
  d["blocked_mean"] = column<double>(cycles, [](const CycleSample& c) { return c.blocked_mean; });
  d["blocked_max"] = column<double>(cycles, [](const CycleSample& c) { return c.blocked_max; });
  d["blocked_persistent"] = column<double>(cycles, [](const CycleSample& c) { return c.blocked_persistent; });
  return d;
}

py::dict aperture_arrays(const std::vector<ApertureState>& all, bool blocked_only) {
  std::vector<ApertureState> apertures;
  for (const ApertureState& a : all)
    if (a.blocked || !blocked_only) apertures.push_back(a);
  py::dict d;
  d["i"] = column<std::int64_t>(apertures, [](const ApertureState& a) { return a.index.i; });
  d["j"] = column<std::int64_t>(apertures, [](const ApertureState& a) { return a.index.j; });
  py::array_t<double> centre({static_cast<py::ssize_t>(apertures.size()), py::ssize_t{2}});
  auto view = centre.mutable_unchecked<2>();
  for (std::size_t k = 0; k < apertures.size(); ++k) {
    view(static_cast<py::ssize_t>(k), 0) = apertures[k].centre_x_m;
    view(static_cast<py::ssize_t>(k), 1) = apertures[k].centre_y_m;
  }
  d["centre_m"] = centre;
  d["blocked"] = column<bool>(apertures, [](const ApertureState& a) { return a.blocked; });
  d["particle_id"] = column<std::uint32_t>(apertures, [](const ApertureState& a) { return a.particle_id; });
  d["blocked_since_s"] = column<double>(apertures, [](const ApertureState& a) { return a.blocked_since_s; });
  d["dwell_s"] = column<double>(apertures, [](const ApertureState& a) { return a.dwell_s; });
  d["longest_dwell_s"] = column<double>(apertures, [](const ApertureState& a) { return a.longest_dwell_s; });
  d["distinct_plugs"] = column<std::uint32_t>(apertures, [](const ApertureState& a) { return a.distinct_plugs; });
  return d;
}

py::dict particle_arrays(const std::vector<Simulation::ParticleRow>& rows) {
  using Row = Simulation::ParticleRow;
  py::dict d;
  d["id"] = column<std::uint32_t>(rows, [](const Row& r) { return r.id; });
  d["position_m"] = vectors(rows, [](const Row& r) { return std::array{r.x_m, r.y_m, r.z_m}; });
  d["velocity_mps"] = vectors(rows, [](const Row& r) { return std::array{r.vx_mps, r.vy_mps, r.vz_mps}; });
  d["angular_velocity_rps"] = vectors(rows, [](const Row& r) { return std::array{r.wx_rps, r.wy_rps, r.wz_rps}; });
  d["radius_m"] = column<double>(rows, [](const Row& r) { return r.radius_m; });
  d["large"] = column<bool>(rows, [](const Row& r) { return r.size_class == SizeClass::large; });
  return d;
}

}  // namespace sievelab
