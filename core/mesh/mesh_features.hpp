// Shared plumbing of the mesh contact kernels: stable feature ids and the bounded contact list.
//
// A feature id names one physical piece of the sieve (a wire, a hole wall, a bead, the plate's
// top face) for as long as the simulation runs, so that the tangential (Mindlin) spring history
// keyed by it survives from step to step. It packs the feature's type, an axis / side and two
// signed lattice indices; the indices are offset by 2^23 so that every lattice index with
// |index| < 2^23 (a sieve 8 million cells wide) maps to a distinct unsigned field.
#pragma once
#include <cstdint>

#include "core/mesh/mesh.hpp"

namespace sievelab {

enum class MeshFeatureType : std::uint64_t {
  woven_wire = 1,  // a = axis (0: runs along x, 1: along y), i = wire index
  plate_face = 2,  // a = 0: top face, 1: bottom face (one plane each)
  plate_wall = 3,  // a = side 0..3 (+x, -x, +y, -y wall of the hole), (i, j) = hole
  bead = 4,        // a = chain axis, i = chain index, j = bead index along the chain
  floor = 5,
};

inline constexpr std::uint64_t mesh_feature_id(MeshFeatureType type, int a, int i, int j) {
  constexpr std::int64_t kOffset = std::int64_t{1} << 23;
  const auto field = [](int v) { return static_cast<std::uint64_t>(v + kOffset) & 0xFFFFFFu; };
  return (static_cast<std::uint64_t>(type) << 56) | (static_cast<std::uint64_t>(a & 0xFF) << 48) |
         (field(i) << 24) | field(j);
}

// A fixed-capacity list of contacts written straight into the caller's array. When more than
// kMaxMeshContacts features touch (only a sphere much larger than the aperture can do that),
// the shallowest contact gives way to a deeper one, so the list keeps the kMaxMeshContacts
// deepest — the ones carrying the load.
class MeshContactList {
 public:
  explicit MeshContactList(MeshContact* out) : out_(out) {}
  void add(const MeshContact& c) {
    if (count_ < kMaxMeshContacts) {
      out_[count_++] = c;
      return;
    }
    int shallowest = 0;
    for (int k = 1; k < kMaxMeshContacts; ++k)
      if (out_[k].overlap_m < out_[shallowest].overlap_m) shallowest = k;
    if (c.overlap_m > out_[shallowest].overlap_m) out_[shallowest] = c;
  }
  int count() const { return count_; }

 private:
  MeshContact* out_;
  int count_ = 0;
};

// Per-kind kernels (one file each); mesh_contacts dispatches on the kind.
void woven_contacts(const MeshGeometry& g, const Vec3& c, double r, MeshContactList& list);
void plate_contacts(const MeshGeometry& g, const Vec3& c, double r, MeshContactList& list);
void bead_contacts(const MeshGeometry& g, const Vec3& c, double r, MeshContactList& list);

}  // namespace sievelab
