// States as bytes (core/io/state_file.hpp): saving, loading and stepping on gives bit for bit the
// run that never stopped; damaged, cut or foreign files are refused and change nothing.
#include "core/io/state_file.hpp"

#include <gtest/gtest.h>

#include <string>

#include "core/sim/simulation.hpp"
#include "core/sim/world.hpp"

namespace sievelab {
namespace {

// A woven bed with friction, small enough to settle in seconds; small spheres fall through it
// within the first tenths of a second, so the saved state has removed particles.
Scene woven_bed() {
  Scene s;
  s.name = "state";
  s.mesh.kind = MeshKind::woven;
  s.column.diameter_m = 0.08;
  s.particles.small_count = 60;
  s.particles.large_count = 120;
  s.particles.seed = 7;
  return s;
}

const char* kSceneText = "[mesh]\nkind = \"woven\"\n[vibration]\nfrequency_hz = 28.0\n";

// The interrupted run's state at t1 and the uninterrupted run's hash and curve at t2.
struct Reference {
  std::string state;  // the state's bytes (a file's contents)
  std::uint64_t hash_t2 = 0;
  std::vector<Sample> samples_after_t1;
  int sieved_at_t1 = 0;
};

constexpr double kT1 = 0.15, kT2 = 0.3, kEvery = 0.05;

const Reference& reference() {
  static const Reference ref = [] {
    Reference r;
    Simulation sim(woven_bed(), SimulationOptions{1, false});
    sim.settle();
    sim.sample();
    for (double t = kEvery; t < kT1 + 1e-9; t += kEvery) { sim.run_until(t); sim.sample(); }
    r.sieved_at_t1 = sim.world().state.small_sieved;
    r.state = sim.save_state_bytes(kSceneText);
    for (double t = kT1 + kEvery; t < kT2 + 1e-9; t += kEvery) { sim.run_until(t); r.samples_after_t1.push_back(sim.sample()); }
    r.hash_t2 = sim.state_hash();
    return r;
  }();
  return ref;
}

TEST(StateFile, LoadAndContinueIsBitwiseTheUninterruptedRun) {
  const Reference& ref = reference();
  ASSERT_GT(ref.sieved_at_t1, 0) << "the saved state should hold removed particles";
  for (int threads : {1, 2}) {
    Simulation sim(woven_bed(), SimulationOptions{threads, false});  // a fresh bed, never settled
    sim.load_state_bytes(ref.state, kSceneText);
    EXPECT_NEAR(sim.time_s(), kT1, 1e-9);
    EXPECT_TRUE(sim.settled());
    EXPECT_EQ(sim.world().state.small_sieved, ref.sieved_at_t1);
    std::vector<Sample> samples;
    for (double t = kT1 + kEvery; t < kT2 + 1e-9; t += kEvery) { sim.run_until(t); samples.push_back(sim.sample()); }
    EXPECT_EQ(sim.state_hash(), ref.hash_t2) << threads << " thread(s)";
    ASSERT_EQ(samples.size(), ref.samples_after_t1.size());
    for (std::size_t k = 0; k < samples.size(); ++k) {
      EXPECT_EQ(samples[k].residue, ref.samples_after_t1[k].residue);
      EXPECT_EQ(samples[k].blocked_apertures, ref.samples_after_t1[k].blocked_apertures);
      EXPECT_EQ(samples[k].rel_velocity_mps, ref.samples_after_t1[k].rel_velocity_mps);
    }
    // the curve before the save came with the state
    EXPECT_EQ(sim.snapshot().curve.size(), 1 + static_cast<std::size_t>(kT1 / kEvery + 0.5) + samples.size());
  }
}

// The paper's default bed (844 spheres on the woven mesh, friction 0.5 / 0.4663): settling it
// takes most of this test's ~15 s.
TEST(StateFile, DefaultWovenBedContinuesBitwiseOnTwoThreads) {
  const Scene scene;  // every key at its DESIGN.md default
  Simulation run(scene, SimulationOptions{1, false});
  run.settle();
  run.run_until(0.05);
  const std::string state = run.save_state_bytes(kSceneText);
  const std::uint64_t saved_step = run.step_count();
  const int saved_particles = run.particle_count();
  run.run_until(0.1);
  Simulation resumed(scene, SimulationOptions{2, false});
  resumed.load_state_bytes(state, kSceneText);
  EXPECT_EQ(resumed.step_count(), saved_step);
  EXPECT_EQ(resumed.particle_count(), saved_particles);
  resumed.run_until(0.1);
  EXPECT_EQ(resumed.state_hash(), run.state_hash());
  EXPECT_EQ(resumed.energy().residual_j(), run.energy().residual_j());
}

// A writer handing its bytes to a sink gives the bytes it would collect, in pieces of about
// kPieceBytes (a large vector in one piece of its own).
TEST(ByteWriter, PiecesToASinkAreTheCollectedBytes) {
  std::string pieces;
  std::vector<std::size_t> sizes;
  ByteWriter collect, sink([&](std::string_view piece) {
    pieces.append(piece);
    sizes.push_back(piece.size());
  });
  const std::vector<double> large(3 * ByteWriter::kPieceBytes / sizeof(double), 0.25);
  for (ByteWriter* w : {&collect, &sink}) {
    for (std::uint32_t k = 0; k < 300000; ++k) w->put(k);  // 1.2 MB of small values
    w->put_vec(large);
    w->put_string("the end");
  }
  sink.flush();
  collect.flush();  // a writer without a sink keeps its bytes
  EXPECT_EQ(pieces, std::string(collect.bytes().begin(), collect.bytes().end()));
  ASSERT_EQ(sizes.size(), 4u);  // 1 MB, the rest before the vector, the vector, the tail
  EXPECT_EQ(sizes[0], ByteWriter::kPieceBytes);
  EXPECT_EQ(sizes[2], large.size() * sizeof(double));
}

// A state larger than a piece (a 3 MB scene text) written in pieces loads back: the header's
// size and checksum, computed in a pass of their own, are the payload's.
TEST(StateFile, AStateWrittenInPiecesLoadsBack) {
  Simulation sim(woven_bed(), SimulationOptions{1, false});
  sim.run_until(0.002);
  const std::string text = kSceneText + std::string("# ") + std::string(3 << 20, 'x') + "\n";
  std::string bytes;
  int count = 0;
  sim.save_state(text, [&](std::string_view piece) {
    bytes.append(piece);
    ++count;
  });
  EXPECT_GE(count, 3);  // the header, the text, the rest
  EXPECT_EQ(bytes, sim.save_state_bytes(text));
  Simulation loaded(woven_bed(), SimulationOptions{1, false});
  loaded.load_state_bytes(bytes, text);
  EXPECT_EQ(loaded.state_hash(), sim.state_hash());
}

// Every refusal leaves the simulation as it was and says what is wrong.
void expect_refused(const std::string& bytes, const std::string& scene_text, const std::string& says) {
  Simulation sim(woven_bed(), SimulationOptions{1, false});
  const std::uint64_t before = sim.state_hash();
  try {
    sim.load_state_bytes(bytes, scene_text);
    ADD_FAILURE() << "loaded " << bytes.size() << " bytes, wanted a refusal mentioning '" << says << "'";
  } catch (const StateFileError& e) {
    EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
  }
  EXPECT_EQ(sim.state_hash(), before) << "a refused load changed the simulation";
  EXPECT_FALSE(sim.settled());
}

TEST(StateFile, RefusesMissingTruncatedCorruptAndForeignFiles) {
  const Reference& ref = reference();
  const std::string& good = ref.state;
  ASSERT_GT(good.size(), 1000u);

  for (std::size_t keep : {std::size_t{0}, std::size_t{20}, good.size() / 2, good.size() - 1})
    expect_refused(good.substr(0, keep), kSceneText, keep < 40 ? "not a sievelab state file" : "truncated");

  std::string flipped = good;
  flipped[flipped.size() / 2] ^= 0x10;
  expect_refused(flipped, kSceneText, "checksum");

  std::string version = good;
  version[8] = 99;
  expect_refused(version, kSceneText, "format version 99");

  // another scene text: the message names the line that differs, under its section
  const std::string other = "[mesh]\nkind = \"woven\"\n[vibration]\nfrequency_hz = 36.0\n";
  expect_refused(ref.state, other, "different scene");
  expect_refused(ref.state, other, "[vibration] saved frequency_hz = 28.0, now frequency_hz = 36.0");
}

TEST(StateFile, SceneDifferencesNameSectionAndLine) {
  EXPECT_EQ(scene_text_differences("a = 1\n", "a = 1\n"), "");
  EXPECT_EQ(scene_text_differences("[time]\ndt_s = 1\n[mesh]\nkind = 1\n", "[time]\ndt_s = 2\n[mesh]\nkind = 3\n"),
            "[time] saved dt_s = 1, now dt_s = 2; [mesh] saved kind = 1, now kind = 3");
  EXPECT_EQ(scene_text_differences("x = 1\n", "x = 1\ny = 2\n"), "saved (nothing), now y = 2");
}

}  // namespace
}  // namespace sievelab
