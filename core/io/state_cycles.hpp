// The state file's section for the plug history, the cycle-resolved blocking and the Table 2
// flags (core/sim/cycle_blocking.hpp, bed_bottom.hpp): appended after the rest of the state,
// so that a resumed run writes the same cycles.csv and the same cumulative fractions.
#pragma once
#include <cstdint>
#include <vector>

#include "core/io/binary_stream.hpp"
#include "core/sim/cycle_blocking.hpp"
#include "core/sim/snapshot.hpp"

namespace sievelab {

struct State;

struct SavedCycles {
  struct Plugs {
    double dwell_s = 0, longest_dwell_s = 0;
    std::vector<std::uint32_t> ids;
  };
  std::vector<Plugs> apertures;
  std::uint64_t plug_starts = 0;
  std::vector<std::uint8_t> small_reached;
  std::vector<double> reached_bottom, touched_mesh;  // per sample of the curve
  CycleBlocking tracker;
};

void put_cycle_section(ByteWriter& out, const State& s);
SavedCycles get_cycle_section(ByteReader& in);
// Throws StateFileError when the section's counts do not match the saved map and curve.
void check_cycle_section(const SavedCycles& saved, std::size_t apertures, std::size_t samples);
// Into s, whose apertures and curve are already the saved ones (checked before).
void apply_cycle_section(State& s, SavedCycles&& saved);

}  // namespace sievelab
