#include "app/outputs/vtk_writer.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "app/outputs/atomic_write.hpp"
#include "app/outputs/csv_outputs.hpp"
#include "app/outputs/number_format.hpp"

namespace sievelab {

namespace fs = std::filesystem;

namespace {

constexpr const char* kTimesFile = "vtk_times.csv";
constexpr const char* kTimesHeader = "t_s,index";
constexpr const char* kCollection = "sievelab.pvd";

template <class T, class F>
void data_array(std::ostringstream& out, const char* type, const char* name, int components,
                const std::vector<T>& items, F&& write_item) {
  out << "        <DataArray type=\"" << type << "\" Name=\"" << name << "\"";
  if (components > 1) out << " NumberOfComponents=\"" << components << "\"";
  out << " format=\"ascii\">\n         ";
  for (const T& item : items) write_item(item);
  out << "\n        </DataArray>\n";
}

void head(std::ostringstream& out, std::size_t points, std::size_t cells) {
  out << "<?xml version=\"1.0\"?>\n"
         "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
         "  <UnstructuredGrid>\n"
      << "    <Piece NumberOfPoints=\"" << points << "\" NumberOfCells=\"" << cells << "\">\n";
}

void cells_block(std::ostringstream& out, const std::vector<std::int64_t>& connectivity,
                 const std::vector<std::int64_t>& offsets, const std::vector<std::uint8_t>& types) {
  out << "      <Cells>\n";
  data_array(out, "Int64", "connectivity", 1, connectivity, [&](std::int64_t v) { out << ' ' << v; });
  data_array(out, "Int64", "offsets", 1, offsets, [&](std::int64_t v) { out << ' ' << v; });
  data_array(out, "UInt8", "types", 1, types, [&](std::uint8_t v) { out << ' ' << static_cast<int>(v); });
  out << "      </Cells>\n";
}

void tail(std::ostringstream& out) { out << "    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n"; }

}  // namespace

SieveDrawing sieve_drawing_of(const Simulation& sim) {
  const Snapshot shot = sim.snapshot();
  return {shot.mesh, shot.column_enabled, 0.5 * shot.column_diameter_m, shot.column_height_m};
}

std::string particles_vtu_text(const std::vector<Simulation::ParticleRow>& rows) {
  std::ostringstream out;
  const auto num = [&](double x) { out << ' ' << format_number(x); };
  head(out, rows.size(), rows.size());
  out << "      <PointData Scalars=\"radius_m\" Vectors=\"velocity_mps\">\n";
  data_array(out, "Float64", "radius_m", 1, rows, [&](const auto& r) { num(r.radius_m); });
  data_array(out, "Float64", "velocity_mps", 3, rows, [&](const auto& r) { num(r.vx_mps); num(r.vy_mps); num(r.vz_mps); });
  data_array(out, "UInt32", "id", 1, rows, [&](const auto& r) { out << ' ' << r.id; });
  data_array(out, "UInt8", "size_class", 1, rows, [&](const auto& r) { out << ' ' << static_cast<int>(r.size_class); });
  out << "      </PointData>\n      <Points>\n";
  data_array(out, "Float64", "position_m", 3, rows, [&](const auto& r) { num(r.x_m); num(r.y_m); num(r.z_m); });
  out << "      </Points>\n";
  std::vector<std::int64_t> connectivity(rows.size()), offsets(rows.size());
  for (std::size_t k = 0; k < rows.size(); ++k) { connectivity[k] = static_cast<std::int64_t>(k); offsets[k] = static_cast<std::int64_t>(k + 1); }
  cells_block(out, connectivity, offsets, std::vector<std::uint8_t>(rows.size(), kVtkVertex));
  tail(out);
  return out.str();
}

std::string cells_vtu_text(const VtkCells& c) {
  std::ostringstream out;
  const auto num = [&](double x) { out << ' ' << format_number(x); };
  head(out, c.points.size(), c.types.size());
  out << "      <PointData Scalars=\"radius_m\">\n";
  data_array(out, "Float64", "radius_m", 1, c.radius_m, num);
  out << "      </PointData>\n      <Points>\n";
  data_array(out, "Float64", "position_m", 3, c.points, [&](const Vec3& p) { num(p.x()); num(p.y()); num(p.z()); });
  out << "      </Points>\n";
  cells_block(out, c.connectivity, c.offsets, c.types);
  tail(out);
  return out.str();
}

VtkSeries::VtkSeries(const fs::path& dir, double every_s, const SieveDrawing& drawing, double resume_t_s)
    : dir_(dir), every_s_(every_s), drawing_(drawing) {
  fs::create_directories(dir_);
  const fs::path times = dir_ / kTimesFile;
  if (resume_t_s >= 0 && fs::exists(times)) {
    std::ifstream in(times);
    std::string line;
    std::getline(in, line);  // header
    while (std::getline(in, line)) {
      double t = 0;
      int index = 0;
      // the times are rounded to the step's decimals: a millionth of the interval absorbs that
      if (std::sscanf(line.c_str(), "%lf,%d", &t, &index) == 2 && t <= resume_t_s + 1e-6 * every_s_)
        entries_.push_back({t, index});
    }
  }
  // the dumps of the run (or of its part after the resume point) are written afresh
  for (const auto& file : fs::directory_iterator(dir_)) {
    const std::string n = file.path().filename().string();
    int index = -1;
    if (std::sscanf(n.c_str(), "particles_%d.vtu", &index) != 1 && std::sscanf(n.c_str(), "sieve_%d.vtu", &index) != 1)
      continue;
    if (index >= dumps()) fs::remove(file.path());
  }
  std::string rewritten = std::string(kTimesHeader) + "\n";
  for (const Entry& e : entries_) rewritten += format_number(e.t_s) + "," + std::to_string(e.index) + "\n";
  write_file_atomically(times, rewritten);
  if (!entries_.empty()) next_due_s_ = (std::floor(resume_t_s / every_s_ + 1e-6) + 1) * every_s_;
  write_collection();
}

std::string VtkSeries::name(const char* part, int index) const {
  char text[48];
  std::snprintf(text, sizeof text, "%s_%06d.vtu", part, index);
  return text;
}

void VtkSeries::after_step(const Simulation& sim) {
  const double t = round_to_resolution(sim.time_s(), sim.time_step().dt_s);  // as the CSV rows have it
  // a millionth of the interval absorbs the rounding of t = n dt (as render/frame_writer.cpp)
  if (!entries_.empty() && t < next_due_s_ - 1e-6 * every_s_) return;
  const int index = dumps();
  write_file_atomically(dir_ / name("particles", index), particles_vtu_text(sim.particle_rows()));
  write_file_atomically(dir_ / name("sieve", index), cells_vtu_text(sieve_cells(drawing_, sim.mesh_z_m())));
  entries_.push_back({t, index});
  {
    OutputStream times(dir_ / kTimesFile, OutputStream::Mode::append);
    times.write(format_number(t) + "," + std::to_string(index) + "\n");
    times.flush();
  }
  next_due_s_ = every_s_ > 0 ? (std::floor(t / every_s_ + 1e-6) + 1) * every_s_ : t;
  write_collection();
}

void VtkSeries::write_collection() const {
  std::ostringstream out;
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n  <Collection>\n";
  for (const Entry& e : entries_) {
    const std::string t = format_number(e.t_s);
    out << "    <DataSet timestep=\"" << t << "\" part=\"0\" name=\"particles\" file=\"" << name("particles", e.index)
        << "\"/>\n";
    out << "    <DataSet timestep=\"" << t << "\" part=\"1\" name=\"sieve\" file=\"" << name("sieve", e.index)
        << "\"/>\n";
  }
  out << "  </Collection>\n</VTKFile>\n";
  write_file_atomically(dir_ / kCollection, out.str());
}

}  // namespace sievelab
