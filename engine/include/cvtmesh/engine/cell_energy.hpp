// The engine's energy interface: what each restricted cell integrates.
//
// Every optimisation of cvtmesh (the exact method, a leaf of the hierarchy,
// a merge's restricted energy) minimises a sum over restricted cells,
//
//   E(x) = sum_i E_i(x),
//
// and needs from each cell its energy E_i, the derivatives dE_i/dx_i and
// dE_i/dx_k (the neighbours whose bisectors bound it), and a 3x3 block that
// approximates the Hessian (eq. 6) to precondition the descent. A CellEnergy
// computes them for one stage of a solve; an EnergyModel gives the energy of
// every stage of the progressive solve (p = 2, 4, ...) and of Lloyd's warm
// start. The continuous Lp-CVT energy (energy.hpp) and the piecewise constant
// one of Levy and Liu (levy_liu.hpp) are two models; the solver, the
// hierarchy and the command line do not know which one they run.
#pragma once
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cvtmesh/engine/convex_cell.hpp"
#include "cvtmesh/engine/delaunay.hpp"
#include "cvtmesh/engine/region.hpp"

namespace cvtmesh {

/// Integrals over one restricted cell.
struct CellIntegrals {
  double energy = 0;
  Vec3 gradient = Vec3::Zero();  ///< dE_i/dx_i (dE_i/dx_k go to the neighbours' slots)
  Mat3 hessian = Mat3::Zero();  ///< eq. (6)
  double volume = 0;
  double mass = 0;              ///< int rho
  Vec3 moment = Vec3::Zero();   ///< int rho y (Lloyd: centroid = moment / mass)
  Vec3 centroid = Vec3::Zero(); ///< geometric centroid
  Mat3 covariance = Mat3::Zero(); ///< int (y-c)(y-c)^T / volume (shape ratio), with Moments::Second
};

/// What integrate computes: everything; or the gradient of the total energy
/// only, where integrate may fold dE_i/dx_k into dE_i/dx_i when their sum over
/// the cells is unchanged (an isotropic uniform field at p = 2, whose facet
/// terms cancel); or (Lloyd) the energy and moments alone.
enum class Derivatives { Gradient, Total, None };
/// Moments about the seed: the first (centroid), or also the second (covariance).
enum class Moments { First, Second };

/// How the restricted diagram cuts a cell into the pieces it integrates.
enum class Cutting {
  /// Only where the VOI's boundary cuts it (see rvd.hpp): one piece inside.
  Boundary,
  /// By every VOI tetrahedron it meets, interior cells included; each piece
  /// knows its tetrahedron (ConvexCell::source).
  Tetrahedra,
};

class CellEnergy {
 public:
  virtual ~CellEnergy() = default;
  virtual Cutting cutting() const { return Cutting::Boundary; }
  /// The weighted sites whose power diagram gives the cells at these seeds
  /// (OVT, ovt.hpp); nullopt: the seeds' Voronoi diagram.
  virtual std::optional<PowerSites> power_sites(const std::vector<Vec3>& seeds) const {
    (void)seeds;
    return std::nullopt;
  }
  /// seeds: all N seeds; pieces: seed i's restricted cell; neighbours: seed
  /// i's neighbours, among them every seed whose bisector bounds a piece.
  /// cross: neighbours.count() slots in their order, set to dE_i/dx_k (zero
  /// where k does not bound the cell); may be null with Derivatives::None.
  /// Thread-safe.
  virtual CellIntegrals integrate(int i, const std::vector<Vec3>& seeds, const std::vector<ConvexCell>& pieces,
                                  NeighbourList neighbours, Vec3* cross) const = 0;
};

class EnergyModel {
 public:
  virtual ~EnergyModel() = default;
  /// As the report and the command line name it.
  virtual std::string name() const = 0;
  /// The energy minimised at power p (even, >= 2).
  std::unique_ptr<CellEnergy> at(int p, Derivatives derivatives, Moments moments = Moments::First) const {
    return make(p, derivatives, moments);
  }
  /// Lloyd's warm start: the cells' masses and moments of the density
  /// (p = 2, M = sqrt(rho) I, eq. 4), Derivatives::None.
  virtual std::unique_ptr<CellEnergy> lloyd() const = 0;
  /// The metric L^T L whose Voronoi cells Lloyd iterates on over `region`, as
  /// its root L (metric_lloyd.hpp); nullopt for the Euclidean cells. Lloyd
  /// then integrates lloyd()'s density over the mapped region, so a model
  /// returns a metric only where that density does not change under the map
  /// (uniform, or constant per VOI tetrahedron).
  virtual std::optional<Mat3> lloyd_metric(const Region& region) const {
    (void)region;
    return std::nullopt;
  }
  /// The weighted sites of the model's power diagram at these seeds (as its
  /// energies' CellEnergy::power_sites); nullopt: the seeds' Voronoi diagram.
  virtual std::optional<PowerSites> power_sites(const std::vector<Vec3>& seeds) const {
    (void)seeds;
    return std::nullopt;
  }
  /// Throws InputError when this energy cannot be integrated over `region`.
  virtual void check(const Region& region) const { (void)region; }

 protected:
  virtual std::unique_ptr<CellEnergy> make(int p, Derivatives derivatives, Moments moments) const = 0;
};

}  // namespace cvtmesh
