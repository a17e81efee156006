// The step's bits, pinned (as Box2D's determinism test pins its EXPECTED_HASH): a short run
// of a small settled bed on each mesh kind must give the state_hash written below, on 1 and 2
// threads, and the generic force pass (every scene feature tested at run time) must give the
// same bits as the pass specialised for the scene. A change that moves any bit of any
// particle fails here; one that is meant to change the physics updates the hashes with it.
// CI runs these in builds with the CPU clones (core/util/cpu_clones.hpp) on and off.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <string>

#include "core/sim/simulation.hpp"
#include "core/sim/world.hpp"
#include "test_scenes.hpp"

namespace sievelab {
namespace {

// No mesh: the bed settles on the shutter and then drops onto a floor plane just under it (the
// specialisation with planes).
Scene pinned_bed_on_planes() {
  Scene s = test::small_bed(MeshKind::none);
  PlaneWall floor;
  floor.point_m = {0, 0, 0.99e-3};  // the shutter's top is 1 mm above z = 0 with no mesh
  s.plane = {floor};
  return s;
}

constexpr int kSteps = 400;  // after settling: the bed on the mesh, vibrated

std::uint64_t hash_of_run(const Scene& scene, int threads, bool generic) {
  Simulation sim(scene, SimulationOptions{threads, false});
  sim.world().generic_step = generic;
  sim.settle();
  for (int k = 0; k < kSteps; ++k) sim.step();
  return sim.state_hash();
}

std::string hex(std::uint64_t h) {
  char s[17];
  std::snprintf(s, sizeof s, "%016llx", static_cast<unsigned long long>(h));
  return s;
}

// The expected hashes: a short run of each scene below (the step's bits on this scene).
constexpr const char* kWoven = "29a507487f13299a";
constexpr const char* kPlate = "4cda8d24749f4025";
constexpr const char* kBead = "04b4b61b4167b36d";
constexpr const char* kFloor = "96a1b754d100c4d7";
constexpr const char* kPlanes = "b53b78a18341108d";

void expect_pinned(const Scene& scene, const char* expected) {
  EXPECT_EQ(hex(hash_of_run(scene, 1, false)), expected) << "1 thread";
  EXPECT_EQ(hex(hash_of_run(scene, 2, false)), expected) << "2 threads";
}

TEST(PinnedHash, Woven) { expect_pinned(test::small_bed(MeshKind::woven), kWoven); }
TEST(PinnedHash, Plate) { expect_pinned(test::small_bed(MeshKind::plate), kPlate); }
TEST(PinnedHash, Bead) { expect_pinned(test::small_bed(MeshKind::bead), kBead); }
TEST(PinnedHash, Floor) { expect_pinned(test::small_bed(MeshKind::floor), kFloor); }
TEST(PinnedHash, PlaneWithoutMesh) { expect_pinned(pinned_bed_on_planes(), kPlanes); }

// The window runs some steps on one thread (while it draws a frame) and the rest on all of
// them (Simulation::set_solo_stepping), the solo ones in one block: switching back and forth,
// the list cut again at each switch and built during both, keeps the bits.
std::uint64_t hash_switching_solo(const Scene& scene, int period) {
  Simulation sim(scene, SimulationOptions{2, false});
  sim.settle();
  const VerletList& list = sim.world().state.neighbours;
  int solo_steps = 0, solo_steps_in_one_block = 0, pooled_steps_in_two = 0;
  for (int k = 0; k < kSteps; ++k) {
    const bool solo = k / period % 2 == 1;
    sim.set_solo_stepping(solo);
    sim.step();
    const bool one_block = list.block_start[1] == sim.world().state.particles.size();
    solo_steps += solo;
    solo_steps_in_one_block += solo && one_block;
    pooled_steps_in_two += !solo && !one_block;
  }
  EXPECT_EQ(solo_steps_in_one_block, solo_steps);
  EXPECT_EQ(pooled_steps_in_two, kSteps - solo_steps);
  return sim.state_hash();
}
TEST(PinnedHash, SoloSteppingSwitchedMidRunKeepsTheBits) {
  EXPECT_EQ(hex(hash_switching_solo(test::small_bed(MeshKind::woven), 7)), kWoven);
  EXPECT_EQ(hex(hash_switching_solo(test::small_bed(MeshKind::floor), 5)), kFloor);
  EXPECT_EQ(hex(hash_switching_solo(pinned_bed_on_planes(), 40)), kPlanes);
}

// Where the blocks are cut follows the clock on more than one thread (core/sim/block_balance.hpp),
// so the bits must not depend on it: cuts far from equal, kept at every rebuild (a pool of two
// stepping on one of them: nothing is timed), give the pinned hashes.
std::uint64_t hash_with_cut(const Scene& scene, double first_share) {
  Simulation sim(scene, SimulationOptions{2, false});
  sim.world().pool->set_solo(true);  // the pool alone: its two blocks on one thread, nothing timed
  sim.world().balance = BlockBalance{};  // (the first forces ran on both threads, timed)
  sim.world().state.neighbours.block_share = {first_share, 1 - first_share};
  sim.settle();
  for (int k = 0; k < kSteps; ++k) sim.step();
  const VerletList& list = sim.world().state.neighbours;
  const double n = static_cast<double>(sim.world().state.particles.size());
  EXPECT_NEAR(list.block_start[1], first_share * n, 1.0) << "the list was cut as asked";
  return sim.state_hash();
}
TEST(PinnedHash, AnyCutOfTheBlocksKeepsTheBits) {
  EXPECT_EQ(hex(hash_with_cut(test::small_bed(MeshKind::woven), 0.13)), kWoven);
  EXPECT_EQ(hex(hash_with_cut(test::small_bed(MeshKind::woven), 0.71)), kWoven);
  EXPECT_EQ(hex(hash_with_cut(test::small_bed(MeshKind::plate), 0.29)), kPlate);
  EXPECT_EQ(hex(hash_with_cut(test::small_bed(MeshKind::bead), 0.64)), kBead);
  EXPECT_EQ(hex(hash_with_cut(test::small_bed(MeshKind::floor), 0.22)), kFloor);
  EXPECT_EQ(hex(hash_with_cut(pinned_bed_on_planes(), 0.75)), kPlanes);
}

// A pool of one thread runs one block: no pair crosses, pass B has nothing to do, and the
// bits are the pinned ones (expect_pinned's one-thread runs) as for the cut blocks of two.
TEST(PinnedHash, OneThreadStepsOneBlock) {
  Simulation sim(test::small_bed(MeshKind::woven), SimulationOptions{1, false});
  sim.settle();
  for (int k = 0; k < kSteps; ++k) sim.step();
  const VerletList& list = sim.world().state.neighbours;
  EXPECT_EQ(list.block_start[1], sim.world().state.particles.size());
  EXPECT_EQ(list.cross_pairs(), 0u);
  EXPECT_EQ(hex(sim.state_hash()), kWoven);
}

// The generic pass is the yardstick of the specialised ones: the same numbers in the same
// order, so the same pinned hash.
TEST(GenericPass, SameBitsAsTheWovenPass) { EXPECT_EQ(hex(hash_of_run(test::small_bed(MeshKind::woven), 1, true)), kWoven); }
TEST(GenericPass, SameBitsAsThePlatePass) { EXPECT_EQ(hex(hash_of_run(test::small_bed(MeshKind::plate), 1, true)), kPlate); }
TEST(GenericPass, SameBitsAsTheBeadPass) { EXPECT_EQ(hex(hash_of_run(test::small_bed(MeshKind::bead), 1, true)), kBead); }
TEST(GenericPass, SameBitsAsTheFloorPass) { EXPECT_EQ(hex(hash_of_run(test::small_bed(MeshKind::floor), 1, true)), kFloor); }
TEST(GenericPass, SameBitsAsThePassWithPlanes) { EXPECT_EQ(hex(hash_of_run(pinned_bed_on_planes(), 1, true)), kPlanes); }

}  // namespace
}  // namespace sievelab
