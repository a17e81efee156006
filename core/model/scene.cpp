#include "core/model/scene.hpp"

namespace sievelab {

const char* to_string(MeshKind kind) {
  switch (kind) {
    case MeshKind::woven: return "woven";
    case MeshKind::plate: return "plate";
    case MeshKind::bead: return "bead";
    case MeshKind::floor: return "floor";
    case MeshKind::none: return "none";
  }
  return "?";
}

const char* to_string(Arrangement arrangement) {
  switch (arrangement) {
    case Arrangement::random: return "random";
    case Arrangement::small_top: return "small_top";
    case Arrangement::small_bottom: return "small_bottom";
  }
  return "?";
}

bool parse_mesh_kind(const std::string& text, MeshKind& out) {
  for (MeshKind k : {MeshKind::woven, MeshKind::plate, MeshKind::bead, MeshKind::floor, MeshKind::none})
    if (text == to_string(k)) { out = k; return true; }
  return false;
}

bool parse_arrangement(const std::string& text, Arrangement& out) {
  for (Arrangement a : {Arrangement::random, Arrangement::small_top, Arrangement::small_bottom})
    if (text == to_string(a)) { out = a; return true; }
  return false;
}

const char* to_string(BeadAperture aperture) {
  switch (aperture) {
    case BeadAperture::between_chains: return "between_chains";
    case BeadAperture::passing: return "passing";
  }
  return "?";
}

bool parse_bead_aperture(const std::string& text, BeadAperture& out) {
  for (BeadAperture a : {BeadAperture::between_chains, BeadAperture::passing})
    if (text == to_string(a)) { out = a; return true; }
  return false;
}

}  // namespace sievelab
