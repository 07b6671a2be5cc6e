// Central differences of an energy against the gradient it returns.
#pragma once
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <string>
#include <vector>

#include "cvtmesh/engine/cell_energy.hpp"
#include "cvtmesh/engine/evaluation.hpp"
#include "cvtmesh/engine/rvd.hpp"

namespace cvtmesh::test {

// The energy of seed i's cell and its neighbours' in the energy's diagram
// (the only cells that move with x_i), so that rounding in the other cells does not swamp the difference.
inline double local_energy(const Region& region, const CellEnergy& e, const std::vector<Vec3>& seeds, int i,
                    const Neighbours& nb) {
  const RestrictedDiagram rvd(region, seeds, e);
  std::vector<ConvexCell> pieces;
  std::vector<Vec3> cross(rvd.neighbours().index.size());
  double sum = 0;
  auto add = [&](int c) {
    rvd.cell(c, pieces);
    sum += e.integrate(c, seeds, pieces, rvd.neighbours().of(c), cross.data() + rvd.neighbours().offset[c]).energy;
  };
  add(i);
  for (const int* k = nb.begin(i); k != nb.end(i); ++k) add(*k);
  return sum;
}

// Central differences of the local energy. The cubature energy is smooth
// while each cell keeps its combinatorics; a step of 1e-6 of the cell size
// stays within that (larger steps may cross a bisector sweeping over a VOI
// vertex, where the fan of the piece changes).
inline double local_difference(const Region& region, const CellEnergy& e, std::vector<Vec3> seeds, int i, int j, double h,
                        const Neighbours& nb) {
  const double x = seeds[i][j];
  seeds[i][j] = x + h;
  const double fp = local_energy(region, e, seeds, i, nb);
  seeds[i][j] = x - h;
  const double fm = local_energy(region, e, seeds, i, nb);
  return (fp - fm) / (2 * h);
}

// The gradient at the seeds, the diagram's neighbours, the largest component
// (the floor's scale) and the differences' step, `step` times the cell size.
struct GradientAt {
  GradientAt(const Region& region, const CellEnergy& e, const std::vector<Vec3>& seeds, double step)
      : ev(evaluate(region, e, seeds)),
        nb(RestrictedDiagram(region, seeds, e).neighbours()),
        h(step * std::cbrt(region.volume() / seeds.size())) {
    for (const Vec3& g : ev.gradient) scale = std::max(scale, g.cwiseAbs().maxCoeff());
  }
  Evaluation ev;
  Neighbours nb;
  double h;
  double scale = 0;
};

// |fd - g| <= tolerance max(|g|, 1e-3 max |g|) for every coordinate of every
// `stride`-th seed: the gradient is that of the energy that is computed.
// step: of the differences, relative to the cell size (see local_difference;
// an energy integrated exactly whatever the fan, as OVT's of a polynomial, is
// smooth over larger steps, which keep rounding out of the difference).
inline void check_gradient_of(const Region& region, const CellEnergy& e, const std::vector<Vec3>& seeds, int stride,
                              const std::string& label, double tolerance = 1e-5, double step = 1e-6) {
  const GradientAt at(region, e, seeds, step);
  const Evaluation& ev = at.ev;
  const Neighbours& nb = at.nb;
  const double scale = at.scale, h = at.h;
  for (int i = 0; i < static_cast<int>(seeds.size()); i += stride)
    for (int j = 0; j < 3; ++j) {
      const double fd = local_difference(region, e, seeds, i, j, h, nb);
      INFO(label << ", seed " << i << ", coordinate " << j << ": fd "
                    << std::setprecision(12) << fd << ", gradient " << ev.gradient[i][j] << ", scale " << scale);
      CHECK(std::abs(fd - ev.gradient[i][j]) <= tolerance * std::max(std::abs(ev.gradient[i][j]), 1e-3 * scale));
    }
}

// Where the cubature energy has a kink (seeds on a lattice, where more than
// four cells meet at a point and the fans change with any step), its one-sided
// derivatives differ: each coordinate of the gradient must lie between the
// forward and the backward difference, within tolerance of the same floor.
inline void check_one_sided_of(const Region& region, const CellEnergy& e, const std::vector<Vec3>& seeds, int stride,
                               const std::string& label, double tolerance = 1e-5, double step = 1e-6) {
  const GradientAt at(region, e, seeds, step);
  const Evaluation& ev = at.ev;
  const Neighbours& nb = at.nb;
  const double scale = at.scale, h = at.h;
  for (int i = 0; i < static_cast<int>(seeds.size()); i += stride) {
    const double e0 = local_energy(region, e, seeds, i, nb);
    for (int j = 0; j < 3; ++j) {
      std::vector<Vec3> moved = seeds;
      moved[i][j] = seeds[i][j] + h;
      const double forward = (local_energy(region, e, moved, i, nb) - e0) / h;
      moved[i][j] = seeds[i][j] - h;
      const double backward = (e0 - local_energy(region, e, moved, i, nb)) / h;
      const double g = ev.gradient[i][j], slack = tolerance * std::max(std::abs(g), 1e-3 * scale);
      INFO(label << ", seed " << i << ", coordinate " << j << ": forward " << std::setprecision(12) << forward
                 << ", backward " << backward << ", gradient " << g << ", scale " << scale);
      CHECK(g >= std::min(forward, backward) - slack);
      CHECK(g <= std::max(forward, backward) + slack);
    }
  }
}

}  // namespace cvtmesh::test
