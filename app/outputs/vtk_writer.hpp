// `sievelab run --vtk DIR`: ParaView dumps of the bed and the moving sieve, XML VTK in ASCII.
//   DIR/particles_NNNNNN.vtu  one vertex per live particle; point data radius_m, velocity_mps
//                             (3 components), id, size_class (0 small, 1 large)
//   DIR/sieve_NNNNNN.vtu      the sieve and column at that time (app/outputs/vtk_geometry.hpp)
//   DIR/sievelab.pvd          the collection: both parts at every dump time; open it in
//                             ParaView and press play (rewritten after every dump, so an
//                             interrupted run's collection is whole)
//   DIR/vtk_times.csv         t_s,index of each dump: what --resume continues from
// Dumps are due at the first call and then at each multiple of every_s (as the PNG frames).
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "app/outputs/vtk_geometry.hpp"
#include "core/sim/simulation.hpp"

namespace sievelab {

// The sieve and column of a simulation, as the dumps draw them.
SieveDrawing sieve_drawing_of(const Simulation& sim);

std::string particles_vtu_text(const std::vector<Simulation::ParticleRow>& rows);
std::string cells_vtu_text(const VtkCells& cells);

class VtkSeries {
 public:
  // A new series in dir (created; its earlier dumps removed), or with resume_t_s >= 0 the
  // series already there continued after its dumps up to resume_t_s (later ones are dropped).
  // Throws std::runtime_error on I/O failure.
  VtkSeries(const std::filesystem::path& dir, double every_s, const SieveDrawing& drawing, double resume_t_s = -1);
  void after_step(const Simulation& sim);  // writes a dump when one is due
  int dumps() const { return static_cast<int>(entries_.size()); }
  const std::filesystem::path& dir() const { return dir_; }

 private:
  struct Entry {
    double t_s;
    int index;
  };
  std::string name(const char* part, int index) const;
  void write_collection() const;

  std::filesystem::path dir_;
  double every_s_;
  SieveDrawing drawing_;
  std::vector<Entry> entries_;
  double next_due_s_ = 0;
};

}  // namespace sievelab
