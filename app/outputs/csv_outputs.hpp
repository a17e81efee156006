// The run's CSV files (DESIGN.md "Public contracts"). Each is written as the run goes and
// flushed after every sample, so a run that stops (stability guard, Ctrl-C, a crash) keeps
// every sample it computed.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "app/outputs/atomic_write.hpp"
#include "core/sim/simulation.hpp"
#include "core/sim/snapshot.hpp"

namespace sievelab {

// One CSV file: the header at open, then whole lines; throws WriteError (app/outputs/atomic_write.hpp)
// on I/O failure. A new file is created exclusively (it must not exist); append: continue an
// existing file (a resumed run, app/commands/run_resume.hpp), no header written.
class CsvFile {
 public:
  CsvFile(const std::filesystem::path& path, const std::string& header, bool append = false);
  void add_line(const std::string& line);  // without the newline
  void flush();                            // after each sample
  const std::filesystem::path& path() const { return out_.path(); }
 private:
  OutputStream out_;
};

// timeseries.csv: one line per sample.
inline constexpr const char* kTimeseriesHeader =
    "t_s,residue,blocked_fraction,rel_velocity_mps,small_bottom_fraction,particles_left,blocked_apertures,"
    "small_reached_bottom_fraction,small_touched_mesh_fraction";
std::string timeseries_line(const Sample& s);

// blocking.csv: the blocked apertures at each sample (unblocked ones are not written; the
// full list of countable apertures is apertures.csv). since_s: when it became blocked; then
// the plug history (docs/blocking.md): dwell of this plug, longest plug so far, distinct pluggers.
inline constexpr const char* kBlockingHeader =
    "t_s,i,j,x_m,y_m,blocked,particle_id,since_s,dwell_s,longest_dwell_s,distinct_plugs";
void append_blocking(CsvFile& file, double t_s, const std::vector<ApertureState>& apertures);

// cycles.csv: one line per completed vibration period (core/sim/cycle_blocking.hpp).
inline constexpr const char* kCyclesHeader =
    "cycle,t_start_s,t_end_s,frequency_hz,blocked_mean,blocked_max,blocked_persistent,plugs_started,dwell_mean_s";
std::string cycles_line(const CycleSample& c);

// apertures.csv: every countable aperture (wholly inside the column), once.
inline constexpr const char* kAperturesHeader = "i,j,x_m,y_m";
void write_apertures(const std::filesystem::path& path, const std::vector<ApertureState>& apertures);

// particles.csv: every particle still in the simulation at each sample; DESIGN.md's columns,
// then radius_m (so that a viewer can tell small from large).
inline constexpr const char* kParticlesHeader =
    "t_s,id,x_m,y_m,z_m,vx_mps,vy_mps,vz_mps,wx_rps,wy_rps,wz_rps,radius_m";
void append_particles(CsvFile& file, double t_s, const std::vector<Simulation::ParticleRow>& rows);

}  // namespace sievelab
