#include "cvtmesh/postprocess/build_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <limits>
#include <numeric>
#include <optional>
#include <unordered_map>

#include "cvtmesh/engine/error.hpp"
#include "cvtmesh/engine/parallel.hpp"
#include "cvtmesh/engine/rvd.hpp"
#include "cvtmesh/engine/spatial_order.hpp"
#include "cvtmesh/postprocess/boundary_facets.hpp"
#include "cell_polygons.hpp"
#include "interface_faces.hpp"
#include "vertex_name.hpp"

namespace cvtmesh {

namespace {

// Removes the faces not kept, and the points only they used.
void remove_faces(PolyMesh& mesh, const std::vector<char>& keep) {
  PolyMesh out;
  std::vector<int> point_id(mesh.points.size(), -1);
  for (int f = 0; f < mesh.face_count(); ++f) {
    if (!keep[f]) continue;
    for (int k = 0; k < mesh.face_size(f); ++k) {
      int& id = point_id[mesh.face_begin(f)[k]];
      if (id < 0) id = static_cast<int>(out.points.size()), out.points.push_back(mesh.points[mesh.face_begin(f)[k]]);
      out.face_points.push_back(id);
    }
    out.face_offset.push_back(static_cast<int>(out.face_points.size()));
    out.owner.push_back(mesh.owner[f]);
    out.neighbour.push_back(mesh.neighbour[f]);
    out.face_plane.push_back(mesh.face_plane[f]);
    out.face_label.push_back(mesh.face_label[f]);
  }
  mesh.points = std::move(out.points);
  mesh.face_points = std::move(out.face_points);
  mesh.face_offset = std::move(out.face_offset);
  mesh.owner = std::move(out.owner);
  mesh.neighbour = std::move(out.neighbour);
  mesh.face_plane = std::move(out.face_plane);
  mesh.face_label = std::move(out.face_label);
}

// Cells of one or more restricted diagrams welded into one PolyMesh by the
// names of their vertices. Cells are built in parallel a block at a time, so
// that only one block's polygons are held, and welded in a fixed order (seed
// order, or along a Hilbert curve through the seeds: deterministic either
// way). Each interior face is emitted by the cell welded first, the neighbour
// recorded as a seed id until every cell is numbered.
//
// Cells are numbered in welding order. Along the curve, a name whose seeds'
// cells are all welded is never looked up again (a cell looks up only names
// that contain its seed), so it is forgotten: the table holds the sweep's
// front instead of every point (six or seven per cell, about 100 bytes each).
// Names without a seed (points of the VOI) or with atoms cut off (kMaxAtoms)
// are kept.
class MeshAssembly {
 public:
  explicit MeshAssembly(int seeds) : cell_of_(seeds, -1), centroid_(seeds, Vec3::Zero()) {}

  /// The cells of `seeds` (ids `global`, or 0..n-1 when null) in `region`;
  /// `sweep`: welded along a Hilbert curve, forgetting finished names (not
  /// where interface pieces are joined afterwards by their names).
  void add(const Region& region, const SubDomain* part, const std::vector<Vec3>& seeds, const std::vector<int>* global,
           const BoundaryMerge& merge, std::optional<PowerSites> power, bool sweep) {
    const RestrictedDiagram rvd(region, seeds, std::move(power));
    std::optional<BoundaryFacets> facets;
    if (region.domain) facets.emplace(*region.domain);
    const VoiTopology voi{region.domain, facets ? &*facets : nullptr, part};
    const int n = rvd.size();
    if (region.domain && mesh_.label_name.empty()) mesh_.label_name = region.domain->label_names();
    std::vector<int> order(n);
    if (sweep) {
      order = hilbert_order(seeds);
      rank_.assign(n, 0);
      for (int k = 0; k < n; ++k) rank_[order[k]] = k;
    } else {
      std::iota(order.begin(), order.end(), 0);
    }
    constexpr int kBlock = 1 << 12;
    std::vector<CellPolygons> cells;
    for (int first = 0; first < n; first += kBlock) {
      const int count = std::min(kBlock, n - first);
      cells.assign(count, CellPolygons{});
      parallel_for(count, [&](std::size_t k) {
        thread_local std::vector<ConvexCell> pieces;
        const int i = order[first + k];
        rvd.cell(i, pieces);
        cells[k] = cell_polygons(i, pieces, voi, rvd, seeds, global, merge);
      });
      // PolyMesh indexes with int; a block adds far fewer than 2^26 face points.
      constexpr std::size_t kRoom = std::numeric_limits<int>::max() - (std::size_t{1} << 26);
      if (mesh_.face_points.size() > kRoom || mesh_.points.size() > kRoom)
        throw InputError("the mesh of " + std::to_string(cell_of_.size()) + " cells outgrows PolyMesh's 32-bit indices (" +
                         std::to_string(mesh_.face_points.size()) + " face points after " +
                         std::to_string(mesh_.cell_count()) + " cells)");
      for (int k = 0; k < count; ++k) weld(cells[k], order[first + k], region, part, seeds, global, voi);
      if (sweep) forget_finished(first + count);
    }
    rank_.clear();
  }

  /// The common refinement of the interface pieces, and the points it adds
  /// inserted where other faces run along them.
  void join_interfaces(const BoundaryMerge& merge) {
    std::vector<int> interface_faces;
    std::vector<InterfaceFace> refined = refine_interfaces(std::move(pieces_));
    mesh_.merged_interface_faces = merge_interface_faces(refined, centroid_, merge);
    for (InterfaceFace& f : refined) {
      const int a = cell_of_[f.owner_seed], b = cell_of_[f.neighbour_seed];
      if (a < 0 || b < 0) continue;
      if (emit(f.key, f.position, a, -1, -1)) interface_faces.push_back(mesh_.face_count() - 1), mesh_.neighbour.back() = b;
    }
    pieces_.clear();
    if (!interface_faces.empty()) insert_interface_points(mesh_, interface_faces);
    // Points of the pieces that no face kept: a VOI point inside a flat
    // interface, where two cells' pieces were joined around it.
    compact_ = true;
  }

  /// The mesh, with the neighbours of faces renumbered from seeds to cells.
  PolyMesh finish(std::size_t first_unmapped) {
    std::vector<char> keep(mesh_.face_count(), 1);
    bool dropped = false;
    for (std::size_t f = 0; f < first_unmapped; ++f) {
      int& nb = mesh_.neighbour[f];
      if (nb < 0) continue;
      nb = cell_of_[nb];
      if (nb < 0) keep[f] = 0, dropped = true;  // the neighbour's cell vanished (rounding): it never emits this face
    }
    if (dropped || compact_) remove_faces(mesh_, keep);
    return std::move(mesh_);
  }
  std::size_t face_count() const { return mesh_.owner.size(); }

 private:
  // The mesh point of a vertex name, added at `position` if new.
  int name(const Key& key, const Vec3& position) {
    const auto [it, fresh] = point_of_.try_emplace(key);
    if (fresh) {
      it->second = {static_cast<int>(mesh_.points.size()), last_use(key)};
      mesh_.points.push_back(position);
    }
    return it->second.point;
  }

  // The place in the sweep of the last cell that can look the name up: the
  // last of its seeds (never, for names kept to the end).
  int last_use(const Key& key) const {
    constexpr int kept = std::numeric_limits<int>::max();
    if (rank_.empty() || key.back() != kNone) return kept;
    int last = -1;
    for (std::int64_t a : key)
      if (a != kNone && atom_kind(a) == kSeed) last = std::max(last, rank_[atom_id(a)]);
    return last < 0 ? kept : last;
  }

  // Forgets the names whose cells are all welded (those before `welded` in the sweep).
  void forget_finished(int welded) {
    for (auto it = point_of_.begin(); it != point_of_.end();)
      it = it->second.last_use < welded ? point_of_.erase(it) : std::next(it);
  }

  // Appends a face of the given points (named), unless fewer than three are left.
  bool emit(const std::vector<Key>& key, const std::vector<Vec3>& position, int owner, int plane, int label,
            const std::vector<int>* order = nullptr) {
    // Vertices that got one name (where more than four cells meet) appear
    // once; a face left with fewer than three is a point or an edge.
    const std::size_t start = mesh_.face_points.size();
    const std::size_t n = order ? order->size() : key.size();
    for (std::size_t k = 0; k < n; ++k) {
      const int v = order ? (*order)[k] : static_cast<int>(k);
      const int point = name(key[v], position[v]);
      if (mesh_.face_points.size() == start || mesh_.face_points.back() != point) mesh_.face_points.push_back(point);
    }
    if (mesh_.face_points.size() > start + 1 && mesh_.face_points.back() == mesh_.face_points[start])
      mesh_.face_points.pop_back();
    if (mesh_.face_points.size() < start + 3) {
      mesh_.face_points.resize(start);
      return false;
    }
    mesh_.face_offset.push_back(static_cast<int>(mesh_.face_points.size()));
    mesh_.owner.push_back(owner);
    mesh_.neighbour.push_back(-1);
    mesh_.face_plane.push_back(plane);
    mesh_.face_label.push_back(label);
    return true;
  }

  void weld(const CellPolygons& cp, int local, const Region& region, const SubDomain* part,
            const std::vector<Vec3>& seeds, const std::vector<int>* global, const VoiTopology& voi) {
    if (cp.polygon.empty()) return;
    const int i = global ? (*global)[local] : local;
    const int c = cell_of_[i] = mesh_.cell_count();
    mesh_.merged_boundary_faces += cp.merged_faces;
    mesh_.merge_volume += cp.merge_volume;
    mesh_.cell_seed.push_back(i);
    int reg = 0;
    if (part) {
      reg = part->region;
    } else if (region.domain) {
      const int t = region.domain->locate(seeds[local]);
      if (t >= 0) reg = region.domain->tet_region()[t];
    }
    mesh_.cell_region.push_back(reg);
    for (const Polygon& poly : cp.polygon) {
      int nb = -1, plane = -1, label = -1;
      if (poly.tag.kind() == PlaneKind::Bisector) {
        nb = static_cast<int>(poly.tag.id());
        if (global) nb = (*global)[nb];
        // Emitted by the neighbour if it was welded first (or it vanished), so
        // that the owner's cell number is below the neighbour's.
        if (rank_.empty() ? nb < i : rank_[nb] < rank_[i]) continue;
      } else {
        plane = static_cast<int>(poly.tag.id());
        label = !region.domain ? 0
                : poly.tag.kind() == PlaneKind::Wall ? region.domain->wall_label(plane)
                                                     : voi.facets->label(plane);
      }
      if (emit(cp.key, cp.position, c, plane, label, &poly.vertex)) mesh_.neighbour.back() = nb;
    }
    // Interface pieces, their points welded now so that both sides' pieces
    // see one position for a shared point.
    if (!cp.interface.empty()) centroid_[i] = cell_centroid(cp);  // for merge_interface_faces
    for (const Polygon& poly : cp.interface) {
      InterfacePiece piece{part->face[static_cast<int>(poly.tag.id())], part->region, i, {}, {}};
      for (int v : poly.vertex) {
        piece.key.push_back(cp.key[v]);
        piece.position.push_back(mesh_.points[name(cp.key[v], cp.position[v])]);
      }
      pieces_.push_back(std::move(piece));
    }
  }

  PolyMesh mesh_;
  std::vector<int> cell_of_;  // by seed
  std::vector<Vec3> centroid_;  // by seed, of the cells with interface pieces
  struct Named {
    int point, last_use;
  };
  std::unordered_map<Key, Named, KeyHash> point_of_;
  std::vector<int> rank_;  // by seed: its cell's place in the sweep (empty: no sweep)
  std::vector<InterfacePiece> pieces_;
  bool compact_ = false;  // drop the points no face uses
};

}  // namespace

void BoundaryMerge::validate() const {
  if (!(max_skewness >= 0) || std::isinf(max_skewness))
    throw InputError("the boundary skewness limit must be >= 0 (got " + std::to_string(max_skewness) + ")");
  if (!(feature_angle >= 0 && feature_angle < 90))
    throw InputError("the feature angle must be in [0, 90) degrees (got " + std::to_string(feature_angle) + ")");
}

PolyMesh build_mesh(const Region& region, const std::vector<Vec3>& seeds, const BoundaryMerge& merge,
                    std::optional<PowerSites> power) {
  merge.validate();
  MeshAssembly assembly(static_cast<int>(seeds.size()));
  assembly.add(region, nullptr, seeds, nullptr, merge, std::move(power), true);
  return assembly.finish(assembly.face_count());
}

PolyMesh build_mesh_by_region(const std::vector<SubDomain>& parts, const std::vector<Vec3>& seeds,
                              const std::vector<int>& seed_part, const BoundaryMerge& merge) {
  merge.validate();
  MeshAssembly assembly(static_cast<int>(seeds.size()));
  for (std::size_t r = 0; r < parts.size(); ++r) {
    std::vector<int> global;
    std::vector<Vec3> local;
    for (std::size_t i = 0; i < seeds.size(); ++i)
      if (seed_part[i] == static_cast<int>(r)) global.push_back(static_cast<int>(i)), local.push_back(seeds[i]);
    assembly.add(Region::voi(parts[r].domain), &parts[r], local, &global, merge, std::nullopt, false);
  }
  const std::size_t welded = assembly.face_count();
  assembly.join_interfaces(merge);
  return assembly.finish(welded);
}

}  // namespace cvtmesh
