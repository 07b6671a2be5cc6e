// Density and anisotropy fields.
//
// eq. (10): M(y) = rho(y)^(1/p) D(y) P(y) / ||D(y) P(y)||_p, D = diag(mu_1, mu_2, mu_3),
// P an orthogonal frame whose rows are the cell axes. By default the
// normalisation is ||D P|| := max_k mu_k (Normalisation::MaxMagnitude), which
// is the induced p-norm exactly for p = 2 and for axis-aligned frames.
// Normalisation::InducedNorm takes the induced p-norm as the paper writes it
// (induced_norm.hpp): for p > 2 it depends on the frame's orientation, so that
// it modulates the density the user gave (a rotated frame's norm exceeds 1),
// costs an iterative solve at every sample, and has kinks where two
// directions attain it. Any scalar normalisation only rescales the density.
#pragma once
#include <array>
#include <cstddef>
#include <functional>
#include <memory>
#include <string>

#include "cvtmesh/engine/domain.hpp"
#include "cvtmesh/engine/geometry.hpp"

namespace cvtmesh {

/// The ||D P||_p of eq. (10).
enum class Normalisation { MaxMagnitude, InducedNorm };

/// Where the Lp energy samples a varying field (energy.hpp): at the cubature
/// points of each fan tetrahedron of a cell; once per fan tetrahedron, which
/// is then integrated in closed form; or the frame and magnitudes once per fan
/// tetrahedron and the density at every cubature point. Automatic takes the
/// tetrahedron where the density is uniform and only the anisotropy varies,
/// the frame where both vary and the field is framed (the error is then that
/// of the frame's variation across a tetrahedron), cubature elsewhere.
enum class FieldSampling { Automatic, Cubature, Tetrahedron, Frame };

/// The field at a point for a given power p.
struct FieldSample {
  double rho = 1;           ///< density
  Mat3 M = Mat3::Identity();  ///< anisotropy matrix of eq. (5)
};

/// The density and its gradient at a point.
struct DensityJet {
  double rho = 1;
  Vec3 gradient = Vec3::Zero();
};

/// The field and its first derivatives in y at a point (the gradient of the
/// discrete energy moves the cubature points, see energy.hpp).
struct FieldJet {
  FieldSample value;
  std::array<Mat3, 3> dM{Mat3::Zero(), Mat3::Zero(), Mat3::Zero()};  ///< dM[m] = dM/dy_m
};

class Field {
 public:
  using Scalar = std::function<double(const Vec3&)>;
  using Gradient = std::function<Vec3(const Vec3&)>;
  using Frame = std::function<Mat3(const Vec3&)>;
  using Magnitudes = std::function<Vec3(const Vec3&)>;
  using Matrix = std::function<Mat3(const Vec3&, int p)>;
  /// A frame P(y) and its derivatives dP[m] = dP/dy_m.
  struct FrameJet {
    Mat3 P;
    std::array<Mat3, 3> dP;
  };
  using FrameWithDerivatives = std::function<FrameJet(const Vec3&)>;
  /// Magnitudes mu(y) and their derivatives dmu[m] = dmu/dy_m.
  struct MagnitudesJet {
    Vec3 mu = Vec3::Ones();
    std::array<Vec3, 3> dmu{Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
  };
  using MagnitudesWithDerivatives = std::function<MagnitudesJet(const Vec3&)>;
  /// rho and its gradient in one call, for densities whose value and
  /// derivatives share their costly parts (a sine and its cosine).
  using DensityWithGradient = std::function<DensityJet(const Vec3&)>;
  /// rho and its gradient at n points at once (out[k] at y[k]), for densities
  /// whose evaluation vectorises across points (sines of a whole tetrahedron's
  /// cubature points in one call).
  using DensityBatch = std::function<void(const Vec3* y, std::size_t n, DensityJet* out)>;
  /// The frame and its derivatives at n points at once (out[k] at y[k]):
  /// one call per tetrahedron's cubature points instead of one per point.
  using FrameBatch = std::function<void(const Vec3* y, std::size_t n, FrameJet* out)>;

  /// eq. (10) from a density, a frame (rows: orthonormal axes) and magnitudes.
  Field(std::string name, Scalar rho, Frame frame, Magnitudes mu);
  /// eq. (10) with constant magnitudes mu and analytic derivatives: rho's
  /// gradient and the frame's, so that jet() takes no differences.
  static Field framed(std::string name, Scalar rho, Gradient grad_rho, FrameWithDerivatives frame, const Vec3& mu);
  /// The same with rho's value and gradient from one call (`rho` alone serves samples without derivatives).
  static Field framed(std::string name, Scalar rho, DensityWithGradient density, FrameWithDerivatives frame,
                      const Vec3& mu);
  /// The same with magnitudes that vary, given with their derivatives.
  static Field framed(std::string name, Scalar rho, DensityWithGradient density, FrameWithDerivatives frame,
                      MagnitudesWithDerivatives mu);
  /// The same with rho = 1: only the anisotropy varies.
  static Field framed(std::string name, FrameWithDerivatives frame, const Vec3& mu);
  /// A user matrix field M(y, p) directly, with the density used for sampling and Lloyd.
  Field(std::string name, Scalar rho, Matrix M);
  /// rho = 1 and a constant M everywhere.
  static Field uniform(std::string name, const Mat3& M);
  /// eq. (10) with the identity frame and equal magnitudes: M = rho^(1/p) I.
  /// grad_rho, if given, is rho's gradient; otherwise it is taken by central differences.
  static Field isotropic(std::string name, Scalar rho, Gradient grad_rho = {});
  /// The same with rho's value and gradient from one call.
  static Field isotropic(std::string name, Scalar rho, DensityWithGradient density);
  /// rho and its gradient at many points by one call of `batch` (it must
  /// agree with the density's value and gradient): the cubature's points of
  /// a tetrahedron go through it, where the density is needed with its gradient.
  void set_density_batch(DensityBatch batch) { density_batch_ = std::move(batch); }
  /// The frame's jets at many points by one call of `batch` (it must agree
  /// with the frame a framed field was given); InputError for other fields.
  void set_frame_batch(FrameBatch batch);
  /// The isotropic field of this one's density, M = rho^(1/p) I (what Lloyd
  /// minimises), with the same density evaluators and length scale.
  Field density_field(std::string name) const;

  /// Throws InputError naming y if the density is not positive and finite
  /// there or M is not finite: every point the solver samples is checked.
  FieldSample sample(const Vec3& y, int p) const;
  /// The sample and dM/dy (checked as well): zero for a uniform field; M grad(rho) / (p rho) for an
  /// isotropic one; from the derivatives a framed field was given; otherwise central differences of M with a step of 1e-7 of
  /// the length scale (truncation and rounding both below 1e-8 relative for a
  /// field smooth on that scale; wrong within a step of a kink of M).
  FieldJet jet(const Vec3& y, int p) const;
  /// jet at n points (out[k] at y[k]): the density by one batch call where it has one.
  void jets(const Vec3* y, std::size_t n, int p, FieldJet* out) const;
  /// The anisotropy without the density, A = M / rho^(1/p) (eq. 10's D P / ||D P||),
  /// and dA/dy at n points, as FieldJets (value.rho = 1): the frame's batch where it has one.
  void anisotropy_jets(const Vec3* y, std::size_t n, int p, FieldJet* out) const;
  /// Whether M depends on y at all (a uniform field is never sampled by the energy).
  bool varies() const { return !uniform_; }
  /// Whether M = rho^(1/p) I (built by isotropic()).
  bool isotropic() const { return isotropic_; }
  /// Whether rho = 1 everywhere (uniform fields, and framed ones built without a density).
  bool density_uniform() const { return uniform_ || unit_density_; }
  /// rho(y), checked as sample's.
  double density(const Vec3& y) const;
  /// rho(y) and its gradient, checked (the gradient by central differences
  /// with jet's step where the field was given none).
  DensityJet density_jet(const Vec3& y) const;
  /// rho at n points, and its gradient where `gradient` (else out[k].gradient
  /// is unspecified), checked as density_jet: one batch call where the field has one.
  void density_jets(const Vec3* y, std::size_t n, DensityJet* out, bool gradient) const;
  const std::string& name() const { return name_; }
  /// eq. (10)'s normalisation for fields given by a frame and magnitudes
  /// (uniform and matrix fields are used as given).
  void set_normalisation(Normalisation n) { normalisation_ = n; }
  Normalisation normalisation() const { return normalisation_; }
  /// Where the Lp energy samples this field (see FieldSampling).
  void set_sampling(FieldSampling s) { sampling_ = s; }
  FieldSampling sampling() const { return sampling_; }
  /// sampling() with Automatic resolved: Tetrahedron or Cubature.
  FieldSampling resolved_sampling() const;
  /// The length over which the field varies (the step of jet's differences); make_field
  /// sets the domain's diagonal, and a field built by hand should be given one.
  double length_scale() const { return length_scale_; }
  void set_length_scale(double length);

 private:
  std::string name_;
  Scalar rho_;
  Frame frame_;
  Magnitudes mu_;
  Matrix matrix_;
  DensityWithGradient density_jet_;
  DensityBatch density_batch_;
  FrameWithDerivatives frame_jet_;
  FrameBatch frame_batch_;
  MagnitudesWithDerivatives mu_jet_;  // a framed field's varying magnitudes, else constant_mu_
  Vec3 constant_mu_ = Vec3::Ones();
  bool uniform_ = false;
  bool isotropic_ = false;
  bool unit_density_ = false;
  FieldSample constant_;
  double length_scale_ = 1;
  Normalisation normalisation_ = Normalisation::MaxMagnitude;
  FieldSampling sampling_ = FieldSampling::Automatic;
  FieldSample evaluate(const Vec3& y, int p) const;
  FieldJet framed_jet(const Vec3& y, const DensityJet& d, const FrameJet& f, int p) const;
  double difference_step(const Vec3& y) const;
  [[noreturn]] void reject(const Vec3& y, const std::string& what) const;
  void check(const FieldSample& s, const Vec3& y) const;
};

/// The frame whose first row is the direction of d (radial about d = 0),
/// whose second is orthogonal to z, and its derivatives where d moves by
/// dd[m] as y_m does.
Field::FrameJet radial_frame_jet(const Vec3& d, const std::array<Vec3, 3>& dd);
/// The same for dd the axes (d = y - c): radial_frame_jet(y - c, {x, y, z}) to the bit.
Field::FrameJet radial_frame_jet(const Vec3& d);

/// A built-in field by spec: iso, constant, radial[:cx,cy,cz], levy, cylinder,
/// periodic, periodic-radial. `domain` supplies the default centre (its bounding-box centre).
Field make_field(const std::string& spec, const Domain& domain);

/// "max" or "pnorm" (InputError otherwise).
Normalisation parse_normalisation(const std::string& name);
const char* to_string(Normalisation n);
/// "auto", "cubature" or "tetrahedron" (InputError otherwise).
FieldSampling parse_field_sampling(const std::string& name);
const char* to_string(FieldSampling s);

/// The density of seeds at the optimum of the Lp energy, up to a constant:
/// a cell of volume v at y costs about |det M(y)|^(p/3) v^(1+p/3), and
/// minimising the sum at a fixed number of cells gives seeds per volume
/// proportional to |det M(y)|^(p/(p+3)) (rho^(3/(p+3)) for M = rho^(1/p) I).
/// The hierarchical method shares seeds between boxes by its integral.
double seed_density(const Field& field, const Vec3& y, int p);

/// int over the VOI of seed_density (cubature of degree 3 per tetrahedron).
double integrate_seed_density(const Field& field, const Domain& domain, int p);

/// Throws InputError when rho <= 0 or M is non-finite or singular at any of
/// the domain's points and tetrahedron centroids.
void validate_field(const Field& field, const Domain& domain, int p);

}  // namespace cvtmesh
