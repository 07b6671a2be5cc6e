// The restricted Voronoi diagram: each seed's cell intersected with a Region,
// computed cell by cell (each an independent job) as convex pieces.
//
// A seed's Voronoi cell is read off its Delaunay star where it can be (then
// cut by the region's planes), else cut from the region by its neighbours'
// bisectors (read_cell says when).
// - Box region, or convex VOI: the Voronoi cell within the region polytope
//   (one piece).
// - General VOI: the Voronoi cell is computed in an enlarged bounding box; if
//   no boundary triangle touches it, it lies wholly inside (one piece) or
//   outside (no piece); otherwise its pieces are the VOI tetrahedra it meets,
//   each cut by its bisectors (faces on inner tetrahedron faces join pieces of
//   the same cell).
// - Cutting::Tetrahedra (an energy piecewise constant per VOI tetrahedron):
//   every cell is cut into the VOI tetrahedra it meets, as boundary cells are.
//
// Built from the nearest seeds (FromNearestSeeds), no triangulation is made:
// each cell is cut from the region by the bisectors of the seeds nearest to
// its own, in order of distance, until the security radius proves it
// complete (Ray et al. 2018): a seed farther than twice the distance from x_i
// to the cell's farthest vertex can't cut it. neighbours() is then empty; a
// cell's neighbours are the seeds that its faces name.
//
// Given power sites (an energy whose cells are a power diagram, ovt.hpp), the
// cells are those of the sites' power diagram, restricted in the same way;
// seed i still names cell i (and must lie in it: probes of the VOI use it).
#pragma once
#include <atomic>
#include <memory>
#include <optional>
#include <vector>

#include "cvtmesh/engine/cell_energy.hpp"
#include "cvtmesh/engine/convex_cell.hpp"
#include "cvtmesh/engine/delaunay.hpp"
#include "cvtmesh/engine/region.hpp"

namespace cvtmesh {

class DualCell;
class SeedIndex;

/// Tag of the diagram whose cells are built from their nearest seeds.
struct FromNearestSeeds {};

class RestrictedDiagram {
 public:
  /// The Voronoi diagram of seeds, each cell built from its nearest seeds.
  RestrictedDiagram(const Region& region, const std::vector<Vec3>& seeds, FromNearestSeeds,
                    Cutting cutting = Cutting::Boundary);
  /// seeds: N points (kept by reference: they must outlive the diagram).
  /// Cutting::Tetrahedra needs a VOI region (InputError otherwise).
  RestrictedDiagram(const Region& region, const std::vector<Vec3>& seeds, Cutting cutting = Cutting::Boundary);
  /// With the diagram's neighbours already computed: the seeds' Delaunay
  /// neighbours, or the regular neighbours of `power`.
  RestrictedDiagram(const Region& region, const std::vector<Vec3>& seeds, Neighbours neighbours,
                    Cutting cutting = Cutting::Boundary, std::optional<PowerSites> power = std::nullopt);
  /// With the seeds' Voronoi diagram already computed (its cells are read off
  /// the triangulation where they can be).
  RestrictedDiagram(const Region& region, const std::vector<Vec3>& seeds, VoronoiDiagram diagram,
                    Cutting cutting = Cutting::Boundary, std::optional<PowerSites> power = std::nullopt);
  /// The power diagram of `power` (one site per seed) if given, else the seeds' Voronoi diagram.
  RestrictedDiagram(const Region& region, const std::vector<Vec3>& seeds, std::optional<PowerSites> power,
                    Cutting cutting = Cutting::Boundary);
  /// The diagram an energy integrates over (CellEnergy::power_sites and cutting).
  RestrictedDiagram(const Region& region, const std::vector<Vec3>& seeds, const CellEnergy& energy);

  const Neighbours& neighbours() const { return neighbours_; }
  const Region& region() const { return region_; }
  int size() const { return static_cast<int>(seeds_.size()); }

  /// The half-space of cell i against cell k: their bisector, or power bisector.
  Plane plane(int i, int k) const {
    return power_ ? power_bisector(*power_, i, k) : bisector(seeds_[i], seeds_[k]);
  }
  const std::optional<PowerSites>& power_sites() const { return power_; }

  /// The k-th seed in an order that visits neighbouring cells together
  /// (faster, same cells): loops over every cell go k = 0..size()-1.
  int visit(std::size_t k) const {
    return !order_.empty() ? order_[k] : dual_.order.empty() ? static_cast<int>(k) : dual_.order[k];
  }

  /// The pieces of seed i's restricted cell; empty where the cell vanished.
  /// Thread-safe: cells are independent.
  void cell(int i, std::vector<ConvexCell>& pieces) const;
  /// Cells built from their nearest seeds that rounding made the fast cut
  /// give up on (DualCell::failed), cut as ConvexCells instead, so far.
  int fallbacks() const { return fallbacks_->load(); }

 private:
  ConvexCell voronoi_cell(int i, const ConvexCell& start) const;
  enum class NearestCut { Complete, Duplicate, Failed };
  ConvexCell nearest_cell(int i) const;
  template <class Cell>
  NearestCut cut_by_nearest(int i, Cell& cell) const;
  void set_start();
  bool read_cell(int i, ConvexCell& cell) const;
  ConvexCell power_cell(int i, const ConvexCell& start) const;
  bool touches_boundary(const ConvexCell& cell) const;
  void split_by_tetrahedra(const ConvexCell& cell, std::vector<ConvexCell>& pieces) const;

  Region region_;
  const std::vector<Vec3>& seeds_;
  std::optional<PowerSites> power_;
  Neighbours neighbours_;
  VoronoiVertices dual_;  // empty for a power diagram or given neighbours only
  std::shared_ptr<const SeedIndex> nearest_;  // set for cells built from their nearest seeds
  std::vector<int> order_;  // the visiting order of cells built from their nearest seeds
  std::shared_ptr<const DualCell> start_dual_;  // the start as a DualCell, where it is one
  std::shared_ptr<std::atomic<int>> fallbacks_ = std::make_shared<std::atomic<int>>(0);
  Cutting cutting_;
  ConvexCell start_;  // the polytope every cell is cut from
  double start_diagonal_ = 0;
};

}  // namespace cvtmesh
