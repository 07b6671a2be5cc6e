#include "cvtmesh/merge/restricted_energy.hpp"

#include "cvtmesh/engine/parallel.hpp"
#include "cvtmesh/engine/rvd.hpp"

namespace cvtmesh {

RestrictedEnergy::RestrictedEnergy(const Box& parent, const LpEnergy& energy, const std::vector<Vec3>& seeds,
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
  const RestrictedDiagram rvd(Region::of_box(parent_), seeds);
  // Vbar: energies, gradients and both halves of every facet term; V1: the
  // energies alone, since Vbar's facets carry all of eq. (29).
  std::vector<CellIntegrals> cell(summed_);
  std::vector<std::vector<FacetTerm>> facets(moving_);
  parallel_for(summed_, [&](std::size_t i) {
    thread_local std::vector<ConvexCell> pieces;
    const int c = static_cast<int>(i);
    rvd.cell(c, pieces);
    if (c < moving_) cell[i] = energy_.integrate(c, seeds, pieces, &facets[i]);
    else cell[i].energy = energy_.energy(c, seeds, pieces);
  });
  std::vector<double> weight(seeds.size(), 0.0);  // p_i on Vbar u V1, 0 on V2
  for (int i = 0; i < summed_; ++i) weight[i] = i < moving_ ? penalty(i, seeds[i]) : 1.0;

  Evaluation ev;
  ev.gradient.resize(moving_);
  ev.cell.resize(moving_);
  for (int i = 0; i < summed_; ++i) ev.energy += weight[i] * cell[i].energy;  // eq. (9)
  for (int j = 0; j < moving_; ++j) {
    Vec3 volume_term = cell[j].gradient;
    Vec3 g = Vec3::Zero();
    for (const FacetTerm& t : facets[j]) {
      volume_term -= t.own - t.other;
      g += weight[j] * t.own - weight[t.neighbour] * t.other;  // eqs. (27)-(29)
    }
    g += weight[j] * volume_term;
    const Vec3 d = seeds[j] - origin_[j];
    const double dist = d.norm(), out = dist - radius_[j];
    if (out > 0 && dist > 0) g += cell[j].energy * (2 * kappa_ * out / (h_ * h_)) * (d / dist);
    ev.gradient[j] = g;
    ev.cell[j] = cell[j];
    ev.cell[j].hessian *= weight[j];
  }
  ev.topology = rvd.neighbours().hash();
  return ev;
}

}  // namespace cvtmesh
