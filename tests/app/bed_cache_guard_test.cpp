// The settled-bed cache checks a loaded entry with the guards a run applies before its first
// step (Simulation::state_fault). An entry whose checksum is valid but whose contents were
// edited (a particle moved into another, a NaN) was used as it was: the run then started from
// overlapping particles, or stopped with exit 3 and a message that did not mention the cache.
// Such an entry is removed, the note says the bed came from the cache and how to clear it, and
// the bed settles anew: the same bits as a run with no cache.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "app/cache/bed_cache.hpp"
#include "app/outputs/state_io.hpp"
#include "core/sim/simulation.hpp"
#include "core/sim/world.hpp"
#include "temp_dir.hpp"

namespace sievelab {
namespace {

namespace fs = std::filesystem;

Scene small_bed() {
  Scene s;
  s.name = "cache guard";
  s.column.diameter_m = 0.06;
  s.particles.small_count = 20;
  s.particles.large_count = 20;
  return s;
}

fs::path only_entry(const fs::path& dir) {
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".bed") return e.path();
  return {};
}

// Writes the cache's entry again with one edit, under its own key: a whole file, valid checksum.
template <class Edit>
void edit_entry(const fs::path& entry, const Scene& scene, Edit edit) {
  Simulation sim(scene, SimulationOptions{1, false});
  const std::string key = BedCache::key_of(sim, scene);
  load_state_file(sim, entry, key);
  edit(sim.world().state.particles);
  save_state_file(sim, entry, key);
}

void expect_discarded_and_settled_anew(const char* what, void (*edit)(Particles&)) {
  const fs::path dir = test_temp_dir(std::string("bed_cache_guard_") + what);
  fs::remove_all(dir);
  const Scene scene = small_bed();
  const BedCache cache(dir);
  Simulation first(scene, SimulationOptions{1, false});
  ASSERT_TRUE(cache.settle(first, scene).stored);
  const fs::path entry = only_entry(dir);
  ASSERT_FALSE(entry.empty());
  edit_entry(entry, scene, edit);

  Simulation again(scene, SimulationOptions{1, false});
  const BedCache::Settled got = cache.settle(again, scene);
  EXPECT_FALSE(got.from_cache) << what;
  EXPECT_TRUE(got.settled) << what;
  EXPECT_NE(got.note.find("from the cache"), std::string::npos) << got.note;
  EXPECT_NE(got.note.find("--no-bed-cache"), std::string::npos) << got.note;
  EXPECT_NE(got.note.find(dir.string()), std::string::npos) << got.note;
  EXPECT_EQ(again.state_hash(), first.state_hash()) << what << ": settled anew, the same bed";
  EXPECT_TRUE(again.state_fault().empty());
  // the bad entry was replaced by the good bed: a third run loads it
  Simulation third(scene, SimulationOptions{1, false});
  EXPECT_TRUE(cache.settle(third, scene).from_cache) << what;
  EXPECT_EQ(third.state_hash(), first.state_hash());
  fs::remove_all(dir);
}

TEST(BedCacheGuard, AnEntryWithOverlappingParticlesIsDiscarded) {
  expect_discarded_and_settled_anew("overlap", [](Particles& p) {
    p.x[1] = p.x[0];
    p.y[1] = p.y[0];
    p.z[1] = p.z[0] + 0.1 * p.radius[0];
  });
}

TEST(BedCacheGuard, AnEntryWithANaNIsDiscarded) {
  expect_discarded_and_settled_anew("nan", [](Particles& p) { p.vz[3] = std::nan(""); });
}

TEST(BedCacheGuard, AnEntryWithAParticleOutsideTheDomainIsDiscarded) {
  expect_discarded_and_settled_anew("domain", [](Particles& p) { p.z[2] = 1e6; });
}

}  // namespace
}  // namespace sievelab
