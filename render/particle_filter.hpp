// Which spheres a frame draws and which it highlights (RenderOptions' window filters): a pure
// function of the snapshot and the options, so the renderer's particle loop asks it per sphere.
#pragma once
#include <cstddef>

namespace sievelab {

struct Snapshot;
struct RenderOptions;

// False when sphere i is filtered out: particles hidden, its size class hidden, or its centre
// beyond the cut plane y <= cut_y_max_m.
bool particle_drawn(const Snapshot& snapshot, const RenderOptions& options, std::size_t i);
// True when sphere i plugs an aperture now (ApertureState::particle_id of a blocked one).
bool particle_plugs(const Snapshot& snapshot, std::size_t i);

}  // namespace sievelab
