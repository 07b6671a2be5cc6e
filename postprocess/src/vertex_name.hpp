// A vertex's name: the sorted atoms of the planes it lies on (seeds, walls,
// VOI faces, edges and points). Two cells that share a vertex compute the
// same name, so faces glue exactly, with no tolerance.
#pragma once
#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>

namespace cvtmesh {

// Atom kinds (low 3 bits): seed, wall, VOI face, VOI edge, VOI point.
enum Atom : std::int64_t { kSeed = 0, kWall = 1, kFace = 2, kEdge = 3, kPoint = 4 };
constexpr int kMaxAtoms = 8;
using Key = std::array<std::int64_t, kMaxAtoms>;
constexpr std::int64_t kNone = std::numeric_limits<std::int64_t>::max();

inline std::int64_t atom(Atom kind, std::int64_t id) { return id * 8 + kind; }
inline Atom atom_kind(std::int64_t a) { return static_cast<Atom>(a & 7); }
inline std::int64_t atom_id(std::int64_t a) { return a >> 3; }
inline std::int64_t edge_id(int a, int b) {
  return (static_cast<std::int64_t>(std::min(a, b)) << 30) | std::max(a, b);
}

/// The key of a set of atoms: sorted, without repeats, the first kMaxAtoms.
template <class Atoms>
Key make_key(Atoms atoms) {
  std::sort(atoms.begin(), atoms.end());
  atoms.erase(std::unique(atoms.begin(), atoms.end()), atoms.end());
  Key key;
  key.fill(kNone);
  for (std::size_t k = 0; k < atoms.size() && k < kMaxAtoms; ++k) key[k] = atoms[k];
  return key;
}

struct KeyHash {
  std::size_t operator()(const Key& k) const {
    std::uint64_t h = 1469598103934665603ull;
    for (std::int64_t a : k) {
      if (a == kNone) break;
      h ^= static_cast<std::uint64_t>(a);
      h *= 1099511628211ull;
    }
    return h;
  }
};

}  // namespace cvtmesh
