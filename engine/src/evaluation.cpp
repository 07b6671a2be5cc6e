#include "cvtmesh/engine/evaluation.hpp"

#include <algorithm>
#include <optional>

#include "cvtmesh/engine/parallel.hpp"
#include "cvtmesh/engine/rvd.hpp"

namespace cvtmesh {

namespace {

// The seeds whose bisectors bound a cell's pieces, in increasing order.
void bounding_seeds(const std::vector<ConvexCell>& pieces, std::vector<int>& out) {
  out.clear();
  for (const ConvexCell& piece : pieces)
    for (int f = 0; f < piece.face_count(); ++f)
      if (piece.face_tag(f).kind() == PlaneKind::Bisector) out.push_back(static_cast<int>(piece.face_tag(f).id()));
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
}

std::uint64_t mix(std::uint64_t h, std::uint64_t v) { return (h ^ v) * 1099511628211ull; }  // FNV-1a

// The cells read off (or cut by the neighbours of) the Delaunay or the
// regular triangulation, each cell's dE_i/dx_k laid out as its adjacency.
Evaluation evaluate_on_triangulation(const Region& region, const CellEnergy& energy, const std::vector<Vec3>& seeds,
                                     std::optional<PowerSites> power) {
  const RestrictedDiagram rvd(region, seeds, std::move(power), energy.cutting());
  const Neighbours& nb = rvd.neighbours();
  Evaluation ev;
  const int n = rvd.size();
  ev.cell.resize(n);
  ev.gradient.resize(n);
  std::vector<Vec3> cross(nb.index.size());  // dE_i/dx_k, laid out as the adjacency
  parallel_for(n, [&](std::size_t k) {
    thread_local std::vector<ConvexCell> pieces;
    const int i = rvd.visit(k);
    rvd.cell(i, pieces);
    ev.cell[i] = energy.integrate(i, seeds, pieces, nb.of(i), cross.data() + nb.offset[i]);
  });
  for (int i = 0; i < n; ++i) {
    ev.energy += ev.cell[i].energy;
    ev.gradient[i] = ev.cell[i].gradient;
  }
  // Each seed's gradient gathers dE_i/dx_k from its neighbours' cells, in a
  // fixed order (the same sum for any thread count).
  for (int i = 0; i < n; ++i)
    for (int s = nb.offset[i]; s < nb.offset[i + 1]; ++s) ev.gradient[nb.index[s]] += cross[s];
  ev.topology = nb.hash();
  return ev;
}

// The cells of a Voronoi diagram, each built from its nearest seeds.
Evaluation evaluate_from_nearest_seeds(const Region& region, const CellEnergy& energy,
                                       const std::vector<Vec3>& seeds) {
  const RestrictedDiagram rvd(region, seeds, FromNearestSeeds{}, energy.cutting());
  const int n = rvd.size();
  std::vector<int> cells(n);
  for (int k = 0; k < n; ++k) cells[k] = rvd.visit(k);
  Evaluation ev;
  ev.cell.resize(n);
  ev.gradient.resize(n);
  const CellTerms terms = integrate_cells(rvd, energy, seeds, cells, ev.cell);
  for (int i = 0; i < n; ++i) {
    ev.energy += ev.cell[i].energy;
    ev.gradient[i] = ev.cell[i].gradient;
  }
  terms.gather([&](int, int k, const Vec3& d) { ev.gradient[k] += d; });
  ev.topology = terms.topology;
  ev.fallback_cells = rvd.fallbacks();
  return ev;
}

}  // namespace

// A block of cells (in the order given) keeps its cells' neighbours and their
// dE_i/dx_k, handed over block after block: the same sums for any thread
// count, and nothing of a cell kept but its integrals and those.
CellTerms integrate_cells(const RestrictedDiagram& rvd, const CellEnergy& energy, const std::vector<Vec3>& seeds,
                          const std::vector<int>& cells, std::vector<CellIntegrals>& integrals) {
  const int n = static_cast<int>(cells.size());
  CellTerms out;
  // (blocks of at most 256 cells, and at least 16 blocks where there are as
  // many cells: a small diagram is shared between threads too)
  const int per_block = std::clamp(n / 16, 1, 256);
  out.block.resize((n + per_block - 1) / per_block);
  parallel_for(
      out.block.size(),
      [&](std::size_t b) {
        thread_local std::vector<ConvexCell> pieces;
        thread_local std::vector<int> near;
        CellTerms::Block& block = out.block[b];
        const int first = static_cast<int>(b) * per_block, last = std::min(n, first + per_block);
        block.offset.assign(1, 0);
        for (int k = first; k < last; ++k) {
          const int i = cells[k];
          rvd.cell(i, pieces);
          bounding_seeds(pieces, near);
          block.cell.push_back(i);
          block.neighbour.insert(block.neighbour.end(), near.begin(), near.end());
          block.cross.resize(block.neighbour.size());
          const NeighbourList list{near.data(), near.data() + near.size()};
          integrals[i] = energy.integrate(i, seeds, pieces, list, block.cross.data() + block.offset.back());
          block.offset.push_back(static_cast<int>(block.neighbour.size()));
        }
      },
      1);
  std::uint64_t h = 1469598103934665603ull;
  out.gather([&](int i, int k, const Vec3&) { h = mix(mix(h, static_cast<std::uint64_t>(i)), static_cast<std::uint64_t>(k)); });
  out.topology = h;
  return out;
}

Evaluation evaluate(const Region& region, const CellEnergy& energy, const std::vector<Vec3>& seeds,
                    CellSource source) {
  std::optional<PowerSites> power = energy.power_sites(seeds);
  if (!power && source == CellSource::NearestSeeds) return evaluate_from_nearest_seeds(region, energy, seeds);
  return evaluate_on_triangulation(region, energy, seeds, std::move(power));
}

}  // namespace cvtmesh
