#include "render/colour_map.hpp"

#include <algorithm>

namespace sievelab {

bool parse_colour_by(const std::string& text, ColourBy& out) {
  if (text == "size") out = ColourBy::size_class;
  else if (text == "speed") out = ColourBy::speed;
  else if (text == "height") out = ColourBy::height;
  else return false;
  return true;
}

const char* to_string(ColourBy colour_by) {
  switch (colour_by) {
    case ColourBy::size_class: return "size";
    case ColourBy::speed: return "speed";
    case ColourBy::height: return "height";
  }
  return "?";
}

Eigen::Vector3f sequential_colour(float t) {
  t = std::clamp(t, 0.0f, 1.0f);
  // Degree-6 least-squares fit of viridis (Matt Zucker, shadertoy.com/view/WlfXRN).
  const Eigen::Vector3f c0(0.2777273f, 0.0054073f, 0.3340998f), c1(0.1050930f, 1.4046135f, 1.3845902f),
      c2(-0.3308618f, 0.2148476f, 0.0950952f), c3(-4.6342305f, -5.7991010f, -19.3324410f),
      c4(6.2282699f, 14.1799334f, 56.6905526f), c5(4.7763850f, -13.7451454f, -65.3530326f),
      c6(-5.4354559f, 4.6458526f, 26.3124352f);
  const Eigen::Vector3f c = c0 + t * (c1 + t * (c2 + t * (c3 + t * (c4 + t * (c5 + t * c6)))));
  return c.cwiseMax(0.0f).cwiseMin(1.0f);
}

}  // namespace sievelab
