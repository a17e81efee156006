// --vtk (app/outputs/vtk_writer.hpp): the dumps read back as XML hold one point per live particle with
// the radii and ids of particles.csv and of the Simulation; the sieve moves with the mesh; the
// .pvd collection lists both parts at every dump; a resumed series keeps only earlier dumps.
#include "app/outputs/vtk_writer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#ifdef SIEVELAB_HAVE_LIBXML2
#include <libxml/parser.h>
#include <libxml/tree.h>
#endif

#include "app/commands/run_command.hpp"
#include "app/scene/scene_file.hpp"
#include "tests/app/temp_dir.hpp"

namespace sievelab {
namespace {

namespace fs = std::filesystem;

const fs::path kScenes = fs::path(SIEVELAB_SOURCE_DIR) / "tests" / "app" / "scenes";

#ifdef SIEVELAB_HAVE_LIBXML2
// A VTK XML file parsed by libxml2: its Piece's counts, every DataArray by name, the
// collection's DataSet attributes.
struct VtkXml {
  long points = -1, cells = -1;
  std::map<std::string, std::vector<double>> arrays;
  std::vector<std::map<std::string, std::string>> datasets;
};

std::string attribute(xmlNode* node, const char* name) {
  xmlChar* value = xmlGetProp(node, reinterpret_cast<const xmlChar*>(name));
  std::string out = value ? reinterpret_cast<const char*>(value) : "";
  xmlFree(value);
  return out;
}

void walk(xmlNode* node, VtkXml& out) {
  for (; node; node = node->next) {
    if (node->type != XML_ELEMENT_NODE) continue;
    const std::string tag = reinterpret_cast<const char*>(node->name);
    if (tag == "Piece") {
      out.points = std::stol(attribute(node, "NumberOfPoints"));
      out.cells = std::stol(attribute(node, "NumberOfCells"));
    } else if (tag == "DataArray") {
      xmlChar* text = xmlNodeGetContent(node);
      std::istringstream in(reinterpret_cast<const char*>(text));
      xmlFree(text);
      std::vector<double>& values = out.arrays[attribute(node, "Name")];
      for (double v; in >> v;) values.push_back(v);
    } else if (tag == "DataSet") {
      out.datasets.push_back({{"timestep", attribute(node, "timestep")}, {"part", attribute(node, "part")},
                              {"file", attribute(node, "file")}});
    }
    walk(node->children, out);
  }
}

VtkXml read_vtk(const fs::path& path) {
  VtkXml out;
  xmlDoc* doc = xmlReadFile(path.c_str(), nullptr, XML_PARSE_NONET);
  if (!doc) {
    ADD_FAILURE() << path << " is not well-formed XML";
    return out;
  }
  walk(xmlDocGetRootElement(doc), out);
  xmlFreeDoc(doc);
  return out;
}

// particles.csv rows at time t_s: id -> radius_m
std::map<long, double> csv_radii_at(const fs::path& csv, double t_s) {
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  std::map<long, double> out;
  while (std::getline(in, line)) {
    std::vector<double> f;
    std::istringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) f.push_back(std::stod(cell));
    if (f.size() == 12 && f[0] == t_s) out[static_cast<long>(f[1])] = f[11];
  }
  return out;
}

TEST(VtkRun, ParticleDumpsMatchParticlesCsvAndThePvdListsEveryDump) {
  const fs::path dir = test_temp_dir("vtk_run");
  fs::remove_all(dir / "out");
  RunOptions o;
  o.scene = (kScenes / "drop.toml").string();  // 3 spheres, 0.02 s, samples every 5 ms
  o.out_dir = (dir / "out").string();
  o.vtk_dir = (dir / "out" / "vtk").string();
  o.threads = 1;
  o.quiet = true;
  ASSERT_EQ(run_command(o), kExitOk);
  const VtkXml pvd = read_vtk(dir / "out" / "vtk" / "sievelab.pvd");
  ASSERT_EQ(pvd.datasets.size(), 2u * 5u) << "t = 0, 0.005, ..., 0.02: particles and sieve each";
  double previous = -1;
  for (std::size_t k = 0; k < pvd.datasets.size(); k += 2) {
    const double t = std::stod(pvd.datasets[k].at("timestep"));
    EXPECT_GT(t, previous);
    previous = t;
    EXPECT_EQ(pvd.datasets[k].at("part"), "0");
    EXPECT_EQ(pvd.datasets[k + 1].at("part"), "1");
    for (int part = 0; part < 2; ++part)
      EXPECT_TRUE(fs::exists(dir / "out" / "vtk" / pvd.datasets[k + part].at("file")));
    // every dump against particles.csv at the same time: one point per particle, same radii
    const VtkXml vtu = read_vtk(dir / "out" / "vtk" / pvd.datasets[k].at("file"));
    const std::map<long, double> csv = csv_radii_at(dir / "out" / "particles.csv", t);
    ASSERT_EQ(vtu.points, static_cast<long>(csv.size())) << "t = " << t;
    ASSERT_EQ(vtu.arrays.at("radius_m").size(), csv.size());
    ASSERT_EQ(vtu.arrays.at("velocity_mps").size(), 3 * csv.size());
    ASSERT_EQ(vtu.arrays.at("position_m").size(), 3 * csv.size());
    for (std::size_t i = 0; i < csv.size(); ++i) {
      const long id = static_cast<long>(vtu.arrays.at("id")[i]);
      ASSERT_TRUE(csv.count(id)) << "id " << id;
      EXPECT_EQ(vtu.arrays.at("radius_m")[i], csv.at(id));
    }
  }
}

TEST(VtkSeries, PointsAreTheLiveParticlesOfTheSimulationAndTheSieveMoves) {
  LoadedScene loaded = load_scene_file(kScenes / "drop.toml", {"mesh.kind=\"woven\"", "vibration.amplitude_m=1e-3"});
  Simulation sim(loaded.scene, SimulationOptions{1, false});
  const SieveDrawing drawing = sieve_drawing_of(sim);
  const fs::path dir = test_temp_dir("vtk_series") / "v";
  fs::remove_all(dir);
  VtkSeries series(dir, 0.002, drawing);
  for (int k = 0; k < 500; ++k) {
    sim.step();
    series.after_step(sim);
  }
  ASSERT_GE(series.dumps(), 2);
  const VtkXml last = read_vtk(dir / "particles_000002.vtu");
  ASSERT_EQ(last.points, sim.particle_count());
  std::map<long, Simulation::ParticleRow> rows;  // (the dump is of t = 4 ms; radii and classes stay)
  for (const Simulation::ParticleRow& r : sim.particle_rows()) rows[r.id] = r;
  for (std::size_t i = 0; i < last.arrays.at("id").size(); ++i) {
    const Simulation::ParticleRow& r = rows.at(static_cast<long>(last.arrays.at("id")[i]));
    EXPECT_EQ(last.arrays.at("radius_m")[i], r.radius_m);
    EXPECT_EQ(last.arrays.at("size_class")[i], static_cast<double>(r.size_class));
  }

  // the woven sieve: poly-lines at the mesh's displacement, wire radius on every wire point
  const VtkXml rest = read_vtk(dir / "sieve_000000.vtu"), moved = read_vtk(dir / "sieve_000001.vtu");
  ASSERT_GT(rest.cells, 48) << "wires and the column's 48 quads";
  ASSERT_EQ(rest.points, moved.points);
  const std::vector<double>& z0 = rest.arrays.at("position_m");
  const std::vector<double>& z1 = moved.arrays.at("position_m");
  const double shift = z1[2] - z0[2];
  EXPECT_GT(std::abs(shift), 1e-5) << "the mesh moved between t = 0 and 2 ms";
  for (std::size_t p = 2; p < z0.size(); p += 3) EXPECT_NEAR(z1[p] - z0[p], shift, 1e-12);
  EXPECT_EQ(rest.arrays.at("radius_m")[0], 0.5 * drawing.mesh.wire_m);
}
#endif

TEST(VtkSeries, ResumedSeriesKeepsTheDumpsUpToItsTimeOnly) {
  LoadedScene loaded = load_scene_file(kScenes / "drop.toml");
  Simulation sim(loaded.scene, SimulationOptions{1, false});
  const SieveDrawing drawing = sieve_drawing_of(sim);
  const fs::path dir = test_temp_dir("vtk_resume") / "v";
  fs::remove_all(dir);
  {
    VtkSeries series(dir, 0.001, drawing);
    series.after_step(sim);
    for (int k = 0; k < 400; ++k) { sim.step(); series.after_step(sim); }
    EXPECT_EQ(series.dumps(), 5);  // t = 0, 1, 2, 3, 4 ms
  }
  VtkSeries resumed(dir, 0.001, drawing, 0.0025);
  EXPECT_EQ(resumed.dumps(), 3);
  EXPECT_TRUE(fs::exists(dir / "particles_000002.vtu"));
  EXPECT_FALSE(fs::exists(dir / "particles_000003.vtu"));
  EXPECT_FALSE(fs::exists(dir / "sieve_000004.vtu"));
  std::ifstream pvd(dir / "sievelab.pvd");
  const std::string text((std::istreambuf_iterator<char>(pvd)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("particles_000002.vtu"), std::string::npos);
  EXPECT_EQ(text.find("particles_000003.vtu"), std::string::npos);
}

}  // namespace
}  // namespace sievelab
