// sievelab's records as NumPy arrays: one dict of equal-length arrays per record type (a column
// per field, as the CSV files have them), always copies, in SI units named by their suffix.
#pragma once
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <vector>

#include "core/sim/simulation.hpp"
#include "core/sim/snapshot.hpp"

namespace sievelab {

// t_s, residue, blocked_fraction, rel_velocity_mps, small_bottom_fraction (float64),
// particles_left, blocked_apertures (int64): timeseries.csv's columns.
pybind11::dict curve_arrays(const std::vector<Sample>& curve);
// cycle (int64), t_start_s, t_end_s, frequency_hz, blocked_mean, blocked_max, blocked_persistent.
pybind11::dict cycle_arrays(const std::vector<CycleSample>& cycles);
// i, j (int64), centre_m (n x 2), blocked (bool), particle_id (uint32, valid when blocked),
// blocked_since_s, dwell_s, longest_dwell_s, distinct_plugs (uint32); blocked_only keeps those.
pybind11::dict aperture_arrays(const std::vector<ApertureState>& apertures, bool blocked_only);
// id (uint32), position_m, velocity_mps, angular_velocity_rps (n x 3), radius_m (n), large (bool);
// ordered by id.
pybind11::dict particle_arrays(const std::vector<Simulation::ParticleRow>& rows);

// One column of rows: field(row) for each row.
template <typename T, typename Row, typename Field>
pybind11::array_t<T> column(const std::vector<Row>& rows, Field field) {
  pybind11::array_t<T> out(static_cast<pybind11::ssize_t>(rows.size()));
  auto view = out.template mutable_unchecked<1>();
  for (std::size_t k = 0; k < rows.size(); ++k) view(static_cast<pybind11::ssize_t>(k)) = static_cast<T>(field(rows[k]));
  return out;
}

}  // namespace sievelab
