// The baseline of the paper's comparisons (V-A): the Lp-CVT of Levy and Liu,
// whose anisotropy is piecewise constant, equal in each VOI tetrahedron to
// the continuous field at the tetrahedron's centroid.
//
// Every restricted cell, interior ones included, is cut into the VOI
// tetrahedra it meets, so that M is constant on each piece; the energy, its
// derivatives and the eq. (6) blocks are then exact sums over the pieces
// (the integrands are polynomials; Proposition 3 gives their derivative as
// the continuous limit of the vertex terms of energy.hpp).
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "cvtmesh/engine/cell_energy.hpp"
#include "cvtmesh/engine/field.hpp"

namespace cvtmesh {

class LevyLiuModel : public EnergyModel {
 public:
  /// Keeps references to field and domain, which must outlive the model.
  LevyLiuModel(const Field& field, const Domain& domain);
  std::string name() const override { return "levy-liu"; }
  /// Density per VOI tetrahedron, which a mapped VOI keeps.
  std::unique_ptr<CellEnergy> lloyd() const override;
  std::optional<Mat3> lloyd_metric(const Region& region) const override;
  /// Only the VOI the model was built on: its tetrahedra carry M.
  void check(const Region& region) const override;

 protected:
  std::unique_ptr<CellEnergy> make(int p, Derivatives derivatives, Moments moments) const override;

 private:
  const Field& field_;
  const Domain& domain_;
  std::vector<Vec3> centroid_;  // by VOI tetrahedron
};

}  // namespace cvtmesh
