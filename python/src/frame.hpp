// An off-screen frame of a snapshot (render/snapshot_renderer.hpp) as a NumPy image, for the
// Python module: one GL context and renderer per process, made at the first frame and kept.
#pragma once
#include <pybind11/numpy.h>

#include <cstdint>
#include <string>

namespace sievelab {

struct Snapshot;

// height x width x 3 (or x 4 with alpha) uint8, row 0 at the top. view: "oblique" | "top" |
// "side"; colour_by: "size" | "speed" | "height". Throws ValueError for a bad argument,
// RuntimeError when no off-screen GL context can be made.
pybind11::array_t<std::uint8_t> frame_image(const Snapshot& snapshot, int width_px, int height_px,
                                            const std::string& view, const std::string& colour_by, bool alpha);

// Destroys the renderer with its context current, then the context (at interpreter exit).
void release_frame_renderer();

}  // namespace sievelab
