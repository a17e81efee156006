// Colours of the scene: particle colour modes, the fixed palette, a sequential colour scale.
#pragma once
#include <string>

#include <Eigen/Core>

namespace sievelab {

// What a particle's colour shows.
enum class ColourBy { size_class, speed, height };

// "size" | "speed" | "height"
bool parse_colour_by(const std::string& text, ColourBy& out);
const char* to_string(ColourBy colour_by);

// Linear RGB(A) in [0, 1], what the shaders get before shading.
struct Palette {
  Eigen::Vector3f background{0.93f, 0.94f, 0.96f};
  Eigen::Vector3f small_particle{0.95f, 0.55f, 0.10f};  // orange
  Eigen::Vector3f large_particle{0.20f, 0.45f, 0.85f};  // blue
  Eigen::Vector3f mesh{0.50f, 0.52f, 0.56f};            // wires, bars, beads, floor
  Eigen::Vector4f column{0.55f, 0.70f, 0.85f, 0.22f};   // translucent wall
  Eigen::Vector3f blocked_aperture{0.90f, 0.08f, 0.08f};  // red, as the paper's blocking maps
};

// A perceptually ordered colour for t in [0, 1] (viridis, polynomial fit of the matplotlib
// table; t is clamped).
Eigen::Vector3f sequential_colour(float t);

}  // namespace sievelab
