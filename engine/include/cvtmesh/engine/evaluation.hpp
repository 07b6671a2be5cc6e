// One evaluation of f_CVT over a restricted diagram: every cell computed and
// integrated independently in parallel, results summed in seed order (so the
// value is the same for any thread count).
#pragma once
#include <cstdint>
#include <vector>

#include "cvtmesh/engine/cell_energy.hpp"
#include "cvtmesh/engine/region.hpp"

namespace cvtmesh {

struct Evaluation {
  double energy = 0;
  std::vector<Vec3> gradient;      ///< N, dE/dx_i
  std::vector<CellIntegrals> cell; ///< N
  std::uint64_t topology = 0;      ///< hash of the cells' adjacency
  /// Cells built from their nearest seeds that rounding made the fast cut
  /// give up on, cut as ConvexCells instead (RestrictedDiagram::fallbacks).
  int fallback_cells = 0;
};

class RestrictedDiagram;

/// What integrate_cells leaves of the cells besides their integrals: each
/// cell's dE_i/dx_k, by neighbour k.
struct CellTerms {
  struct Block {
    std::vector<int> cell, offset, neighbour;  // cell[c]'s are neighbour[offset[c], offset[c+1])
    std::vector<Vec3> cross;                   // dE_i/dx_k, beside neighbour
  };
  std::vector<Block> block;
  std::uint64_t topology = 0;  ///< hash of every cell's neighbours
  /// f(i, k, dE_i/dx_k) for every cell i and neighbour k, in the cells' order.
  template <class F>
  void gather(F&& f) const {
    for (const Block& b : block)
      for (std::size_t c = 0; c < b.cell.size(); ++c)
        for (int s = b.offset[c]; s < b.offset[c + 1]; ++s) f(b.cell[c], b.neighbour[s], b.cross[s]);
  }
};

/// Integrates the cells `cells` of a diagram (each independently, in
/// parallel) into integrals[i]; a cell's neighbours are the seeds its
/// pieces' faces name.
CellTerms integrate_cells(const RestrictedDiagram& rvd, const CellEnergy& energy, const std::vector<Vec3>& seeds,
                          const std::vector<int>& cells, std::vector<CellIntegrals>& integrals);

/// Where the cells of a Voronoi diagram come from: each built from its
/// nearest seeds (rvd.hpp, FromNearestSeeds), or read off the Delaunay
/// triangulation of all seeds (the reference the first is tested against).
/// A power diagram's cells always come from its regular triangulation.
enum class CellSource { NearestSeeds, Triangulation };

/// seeds: N points. Evaluates the energy, gradient and per-cell integrals,
/// over cells cut as the energy asks (CellEnergy::cutting).
Evaluation evaluate(const Region& region, const CellEnergy& energy, const std::vector<Vec3>& seeds,
                    CellSource source = CellSource::NearestSeeds);

}  // namespace cvtmesh
