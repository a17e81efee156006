#include "app/outputs/csv_outputs.hpp"

#include <stdexcept>

#include "app/outputs/number_format.hpp"

namespace sievelab {

namespace {

// Comma-joined fields, numbers in their shortest round-trip form.
class Line {
 public:
  Line& operator<<(double x) { return field(format_number(x)); }
  Line& operator<<(float x) { return field(format_number(x)); }
  Line& operator<<(long long x) { return field(std::to_string(x)); }
  Line& operator<<(const char* s) { return field(s); }
  const std::string& str() const { return text_; }
 private:
  Line& field(const std::string& s) {
    if (!text_.empty()) text_ += ',';
    text_ += s;
    return *this;
  }
  std::string text_;
};

}  // namespace

CsvFile::CsvFile(const std::filesystem::path& path, const std::string& header, bool append)
    : out_(path, append ? OutputStream::Mode::append : OutputStream::Mode::create) {
  if (append) return;
  add_line(header);
  flush();
}

void CsvFile::add_line(const std::string& line) {
  out_.write(line);
  out_.write("\n");
}

void CsvFile::flush() { out_.flush(); }

std::string timeseries_line(const Sample& s) {
  Line line;
  line << s.t_s << s.residue << s.blocked_fraction << s.rel_velocity_mps << s.small_bottom_fraction
       << static_cast<long long>(s.particles_left) << static_cast<long long>(s.blocked_apertures)
       << s.small_reached_bottom_fraction << s.small_touched_mesh_fraction;
  return line.str();
}

std::string cycles_line(const CycleSample& c) {
  Line line;
  line << static_cast<long long>(c.cycle) << c.t_start_s << c.t_end_s << c.frequency_hz << c.blocked_mean
       << c.blocked_max << c.blocked_persistent << static_cast<long long>(c.plugs_started) << c.dwell_mean_s;
  return line.str();
}

void append_blocking(CsvFile& file, double t_s, const std::vector<ApertureState>& apertures) {
  for (const ApertureState& a : apertures) {
    if (!a.blocked) continue;
    Line line;
    line << t_s << static_cast<long long>(a.index.i) << static_cast<long long>(a.index.j)
         << a.centre_x_m << a.centre_y_m << 1LL
         << static_cast<long long>(a.particle_id) << a.blocked_since_s << a.dwell_s << a.longest_dwell_s
         << static_cast<long long>(a.distinct_plugs);
    file.add_line(line.str());
  }
}

void write_apertures(const std::filesystem::path& path, const std::vector<ApertureState>& apertures) {
  CsvFile file(path, kAperturesHeader);
  for (const ApertureState& a : apertures) {
    Line line;
    line << static_cast<long long>(a.index.i) << static_cast<long long>(a.index.j)
         << a.centre_x_m << a.centre_y_m;
    file.add_line(line.str());
  }
  file.flush();
}

void append_particles(CsvFile& file, double t_s, const std::vector<Simulation::ParticleRow>& rows) {
  for (const Simulation::ParticleRow& p : rows) {
    Line line;
    line << t_s << static_cast<long long>(p.id) << p.x_m << p.y_m << p.z_m << p.vx_mps << p.vy_mps << p.vz_mps
         << p.wx_rps << p.wy_rps << p.wz_rps << p.radius_m;
    file.add_line(line.str());
  }
}

}  // namespace sievelab
