#include "cvtmesh/engine/levy_liu.hpp"
#include "cvtmesh/engine/metric_lloyd.hpp"

#include <cmath>
#include <stdexcept>

#include "cvtmesh/engine/energy.hpp"
#include "cvtmesh/engine/error.hpp"

namespace cvtmesh {

namespace {

// E_i with piece k's M and rho those of its VOI tetrahedron.
class PiecewiseEnergy : public CellEnergy {
 public:
  PiecewiseEnergy(std::vector<FieldSample> by_tet, int p, Derivatives derivatives, Moments moments)
      : by_tet_(std::move(by_tet)), p_(p), derivatives_(derivatives), moments_(moments) {}
  Cutting cutting() const override { return Cutting::Tetrahedra; }
  CellIntegrals integrate(int i, const std::vector<Vec3>& seeds, const std::vector<ConvexCell>& pieces,
                          NeighbourList neighbours, Vec3* cross) const override {
    thread_local std::vector<FieldSample> sample;
    sample.clear();
    for (const ConvexCell& piece : pieces) {
      if (piece.source() < 0) throw std::logic_error("a Levy-Liu piece without its VOI tetrahedron");
      sample.push_back(by_tet_[piece.source()]);
    }
    return integrate_piecewise_uniform(i, seeds, pieces, sample.data(), p_, derivatives_, moments_, neighbours,
                                       cross);
  }

 private:
  std::vector<FieldSample> by_tet_;
  int p_;
  Derivatives derivatives_;
  Moments moments_;
};

}  // namespace

LevyLiuModel::LevyLiuModel(const Field& field, const Domain& domain) : field_(field), domain_(domain) {
  centroid_.reserve(domain.tets().size());
  for (std::size_t t = 0; t < domain.tets().size(); ++t) {
    const auto c = domain.tet_corners(static_cast<int>(t));
    centroid_.push_back(0.25 * (c[0] + c[1] + c[2] + c[3]));
  }
}

std::unique_ptr<CellEnergy> LevyLiuModel::make(int p, Derivatives derivatives, Moments moments) const {
  if (p < 2 || p % 2) throw InputError("the power p must be even and >= 2");
  std::vector<FieldSample> by_tet;
  by_tet.reserve(centroid_.size());
  for (const Vec3& c : centroid_) by_tet.push_back(field_.sample(c, p));
  return std::make_unique<PiecewiseEnergy>(std::move(by_tet), p, derivatives, moments);
}

std::unique_ptr<CellEnergy> LevyLiuModel::lloyd() const {
  std::vector<FieldSample> by_tet;
  by_tet.reserve(centroid_.size());
  for (const Vec3& c : centroid_) {
    const double rho = field_.density(c);
    by_tet.push_back({rho, std::sqrt(rho) * Mat3::Identity()});
  }
  return std::make_unique<PiecewiseEnergy>(std::move(by_tet), 2, Derivatives::None, Moments::First);
}

std::optional<Mat3> LevyLiuModel::lloyd_metric(const Region&) const { return uniform_metric(field_); }

void LevyLiuModel::check(const Region& region) const {
  if (region.domain != &domain_)
    throw InputError("the levy-liu energy is defined on the tetrahedra of its VOI: it cannot run on " +
                     std::string(region.is_box() ? "a box region (hierarchical leaves and merges)" : "another VOI"));
}

}  // namespace cvtmesh
