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
// Given power sites (an energy whose cells are a power diagram, ovt.hpp), the
// cells are those of the sites' power diagram, restricted in the same way;
// seed i still names cell i (and must lie in it: probes of the VOI use it).
#pragma once
#include <optional>
#include <vector>

#include "cvtmesh/engine/cell_energy.hpp"
#include "cvtmesh/engine/convex_cell.hpp"
#include "cvtmesh/engine/delaunay.hpp"
#include "cvtmesh/engine/region.hpp"

namespace cvtmesh {

class RestrictedDiagram {
 public:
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
  int visit(std::size_t k) const { return dual_.order.empty() ? static_cast<int>(k) : dual_.order[k]; }

  /// The pieces of seed i's restricted cell; empty where the cell vanished.
  /// Thread-safe: cells are independent.
  void cell(int i, std::vector<ConvexCell>& pieces) const;

 private:
  ConvexCell voronoi_cell(int i, const ConvexCell& start) const;
  bool read_cell(int i, ConvexCell& cell) const;
  ConvexCell power_cell(int i, const ConvexCell& start) const;
  bool touches_boundary(const ConvexCell& cell) const;
  void split_by_tetrahedra(const ConvexCell& cell, std::vector<ConvexCell>& pieces) const;

  Region region_;
  const std::vector<Vec3>& seeds_;
  std::optional<PowerSites> power_;
  Neighbours neighbours_;
  VoronoiVertices dual_;  // empty for a power diagram or given neighbours only
  Cutting cutting_;
  ConvexCell start_;  // the polytope every cell is cut from
  double start_diagonal_ = 0;
};

}  // namespace cvtmesh
