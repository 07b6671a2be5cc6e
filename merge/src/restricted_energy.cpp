#include "cvtmesh/merge/restricted_energy.hpp"

#include <optional>

#include "cvtmesh/engine/evaluation.hpp"
#include "cvtmesh/engine/rvd.hpp"

namespace cvtmesh {

RestrictedEnergy::RestrictedEnergy(const Box& parent, const CellEnergy& energy, const std::vector<Vec3>& seeds,
                                   const Junction& junction, double kappa, double h)
    : parent_(parent), energy_(energy), radius_(junction.ball_radius),
      moving_(static_cast<int>(junction.moving.size())),
      summed_(static_cast<int>(junction.moving.size() + junction.ring1.size())), kappa_(kappa), h_(h) {
  for (int i : junction.moving) local_.push_back(seeds[i]);
  for (int i : junction.ring1) local_.push_back(seeds[i]);
  for (int i : junction.ring2) local_.push_back(seeds[i]);
  origin_.assign(local_.begin(), local_.begin() + moving_);
}

std::vector<Vec3> RestrictedEnergy::initial() const { return origin_; }

double RestrictedEnergy::penalty(int m, const Vec3& x) const {
  const double out = std::max(0.0, (x - origin_[m]).norm() - radius_[m]) / h_;
  return 1.0 + kappa_ * out * out;
}

Evaluation RestrictedEnergy::operator()(const std::vector<Vec3>& moving) const {
  std::vector<Vec3> seeds = local_;
  std::copy(moving.begin(), moving.end(), seeds.begin());
  // Vbar u V1: energies and derivatives (V1's energies move with Vbar's
  // seeds); Voronoi cells from their nearest seeds, power cells from their
  // regular triangulation.
  std::optional<PowerSites> power = energy_.power_sites(seeds);
  const RestrictedDiagram rvd = power ? RestrictedDiagram(Region::of_box(parent_), seeds, std::move(power))
                                      : RestrictedDiagram(Region::of_box(parent_), seeds, FromNearestSeeds{});
  std::vector<int> summed(summed_);
  for (int i = 0; i < summed_; ++i) summed[i] = i;
  std::vector<CellIntegrals> cell(seeds.size());
  const CellTerms terms = integrate_cells(rvd, energy_, seeds, summed, cell);
  std::vector<double> weight(summed_);  // p_i on Vbar, 1 on V1
  for (int i = 0; i < summed_; ++i) weight[i] = i < moving_ ? penalty(i, seeds[i]) : 1.0;

  Evaluation ev;
  ev.gradient.resize(moving_);
  ev.cell.resize(moving_);
  for (int i = 0; i < summed_; ++i) ev.energy += weight[i] * cell[i].energy;  // eq. (9)
  for (int j = 0; j < moving_; ++j) {
    Vec3 g = weight[j] * cell[j].gradient;
    const Vec3 d = seeds[j] - origin_[j];
    const double dist = d.norm(), out = dist - radius_[j];
    if (out > 0 && dist > 0) g += cell[j].energy * (2 * kappa_ * out / (h_ * h_)) * (d / dist);
    ev.gradient[j] = g;
    ev.cell[j] = cell[j];
    ev.cell[j].hessian *= weight[j];
  }
  terms.gather([&](int i, int k, const Vec3& cross) {
    if (k < moving_) ev.gradient[k] += weight[i] * cross;
  });
  ev.topology = terms.topology;
  return ev;
}

}  // namespace cvtmesh
