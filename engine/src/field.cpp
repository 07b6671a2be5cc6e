#include "cvtmesh/engine/field.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include "cvtmesh/engine/cubature.hpp"
#include "cvtmesh/engine/error.hpp"
#include "cvtmesh/engine/induced_norm.hpp"

namespace cvtmesh {

Field::Field(std::string name, Scalar rho, Frame frame, Magnitudes mu)
    : name_(std::move(name)), rho_(std::move(rho)), frame_(std::move(frame)), mu_(std::move(mu)) {}

Field::Field(std::string name, Scalar rho, Matrix M)
    : name_(std::move(name)), rho_(std::move(rho)), matrix_(std::move(M)) {}

namespace {
// rho^(1/p) by square and cube roots for the usual p (under half the time of
// std::pow, which dominated the field's cost at every cubature point).
double root(double rho, int p) {
  switch (p) {
    case 2: return std::sqrt(rho);
    case 4: return std::sqrt(std::sqrt(rho));
    case 6: return std::cbrt(std::sqrt(rho));
    case 8: return std::sqrt(std::sqrt(std::sqrt(rho)));
    default: return std::pow(rho, 1.0 / p);
  }
}
}  // namespace

Field Field::uniform(std::string name, const Mat3& M) {
  Field f(std::move(name), [](const Vec3&) { return 1.0; }, [M](const Vec3&, int) { return M; });
  f.uniform_ = true;
  f.constant_.M = M;
  return f;
}

namespace {
Field::DensityWithGradient paired(const Field::Scalar& rho, const Field::Gradient& grad_rho) {
  if (!grad_rho) return {};
  return [rho, grad_rho](const Vec3& y) { return DensityJet{rho(y), grad_rho(y)}; };
}
}  // namespace

Field Field::isotropic(std::string name, Scalar rho, Gradient grad_rho) {
  DensityWithGradient density = paired(rho, grad_rho);
  return isotropic(std::move(name), std::move(rho), std::move(density));
}

Field Field::isotropic(std::string name, Scalar rho, DensityWithGradient density) {
  Field f(std::move(name), std::move(rho), [](const Vec3&) -> Mat3 { return Mat3::Identity(); },
          [](const Vec3&) -> Vec3 { return Vec3::Ones(); });
  f.isotropic_ = true;
  f.density_jet_ = std::move(density);
  return f;
}

Field Field::density_field(std::string name) const {
  if (density_uniform()) return uniform(std::move(name), Mat3::Identity());
  Field f = isotropic(std::move(name), rho_, density_jet_);
  f.density_batch_ = density_batch_;
  f.length_scale_ = length_scale_;
  return f;
}

Field Field::framed(std::string name, Scalar rho, Gradient grad_rho, FrameWithDerivatives frame, const Vec3& mu) {
  DensityWithGradient density = paired(rho, grad_rho);
  return framed(std::move(name), std::move(rho), std::move(density), std::move(frame), mu);
}

Field Field::framed(std::string name, Scalar rho, DensityWithGradient density, FrameWithDerivatives frame,
                    const Vec3& mu) {
  if (!density) throw InputError("field '" + name + "': a framed field needs its density's gradient");
  Field f(std::move(name), std::move(rho), [frame](const Vec3& y) { return frame(y).P; },
          [mu](const Vec3&) { return mu; });
  f.density_jet_ = std::move(density);
  f.frame_jet_ = std::move(frame);
  f.constant_mu_ = mu;
  return f;
}

Field Field::framed(std::string name, Scalar rho, DensityWithGradient density, FrameWithDerivatives frame,
                    MagnitudesWithDerivatives mu) {
  Field f = framed(std::move(name), std::move(rho), std::move(density), std::move(frame), Vec3::Ones());
  f.mu_ = [mu](const Vec3& y) { return mu(y).mu; };
  f.mu_jet_ = std::move(mu);
  return f;
}

void Field::set_length_scale(double length) {
  if (!(length > 0) || !std::isfinite(length))
    throw InputError("field '" + name_ + "': the length scale must be positive and finite");
  length_scale_ = length;
}

void Field::reject(const Vec3& y, const std::string& what) const {
  std::ostringstream at;
  at.precision(17);
  at << "(" << y.x() << ", " << y.y() << ", " << y.z() << ")";
  throw InputError("field '" + name_ + "': " + what + " at " + at.str());
}

FieldSample Field::sample(const Vec3& y, int p) const {
  if (uniform_) return constant_;
  const FieldSample s = evaluate(y, p);
  check(s, y);
  return s;
}

void Field::check(const FieldSample& s, const Vec3& y) const {
  if (!(s.rho > 0) || !std::isfinite(s.rho)) reject(y, "density " + std::to_string(s.rho) + " is not positive and finite");
  if (!s.M.allFinite()) reject(y, "M is not finite");
}

double Field::density(const Vec3& y) const {
  if (uniform_) return constant_.rho;
  const double rho = rho_(y);
  if (!(rho > 0) || !std::isfinite(rho)) reject(y, "density " + std::to_string(rho) + " is not positive and finite");
  return rho;
}

double Field::difference_step(const Vec3& y) const {
  // 1e-7 of the field's length (small, so that few points straddle a kink
  // such as the cylinder field's clamp), and enough ulps of y to be resolved.
  return std::max(1e-7 * length_scale_, 1e-9 * y.cwiseAbs().maxCoeff());
}

DensityJet Field::density_jet(const Vec3& y) const {
  if (uniform_) return DensityJet{constant_.rho, Vec3::Zero()};
  DensityJet d;
  if (density_jet_) {
    d = density_jet_(y);
    if (!(d.rho > 0) || !std::isfinite(d.rho))
      reject(y, "density " + std::to_string(d.rho) + " is not positive and finite");
  } else {
    d.rho = density(y);
    const double h = difference_step(y);
    for (int m = 0; m < 3; ++m) {
      Vec3 a = y, b = y;
      a[m] += h;
      b[m] -= h;
      d.gradient[m] = (rho_(a) - rho_(b)) / (a[m] - b[m]);
    }
  }
  if (!d.gradient.allFinite()) reject(y, "the density's gradient is not finite");
  return d;
}

void Field::density_jets(const Vec3* y, std::size_t n, DensityJet* out, bool gradient) const {
  if (!density_batch_) {
    for (std::size_t k = 0; k < n; ++k) out[k] = gradient ? density_jet(y[k]) : DensityJet{density(y[k]), Vec3::Zero()};
    return;
  }
  density_batch_(y, n, out);
  for (std::size_t k = 0; k < n; ++k) {
    if (!(out[k].rho > 0) || !std::isfinite(out[k].rho))
      reject(y[k], "density " + std::to_string(out[k].rho) + " is not positive and finite");
    if (gradient && !out[k].gradient.allFinite()) reject(y[k], "the density's gradient is not finite");
  }
}

FieldSample Field::evaluate(const Vec3& y, int p) const {
  FieldSample s;
  s.rho = rho_(y);
  if (matrix_) {
    s.M = matrix_(y, p);
    return s;
  }
  if (isotropic_) {
    s.M = Mat3::Identity() * root(s.rho, p);  // eq. (10) with D P = I
    return s;
  }
  const Vec3 mu = mu_(y);
  const Mat3 DP = mu.asDiagonal() * frame_(y);
  const double norm = normalisation_ == Normalisation::InducedNorm ? induced_norm(DP, p).value : mu.maxCoeff();
  s.M = ((s.rho == 1.0 ? 1.0 : root(s.rho, p)) / norm) * DP;  // eq. (10)
  return s;
}

Field Field::framed(std::string name, FrameWithDerivatives frame, const Vec3& mu) {
  Field f = framed(
      std::move(name), [](const Vec3&) { return 1.0; }, [](const Vec3&) { return DensityJet{}; }, std::move(frame), mu);
  f.density_batch_ = [](const Vec3*, std::size_t n, DensityJet* out) { std::fill(out, out + n, DensityJet{}); };
  f.unit_density_ = true;
  return f;
}

FieldSampling Field::resolved_sampling() const {
  if (sampling_ != FieldSampling::Automatic) return sampling_;
  if (density_uniform()) return FieldSampling::Tetrahedron;
  return frame_jet_ ? FieldSampling::Frame : FieldSampling::Cubature;
}

void Field::set_frame_batch(FrameBatch batch) {
  if (!frame_jet_) throw InputError("field '" + name_ + "': only a framed field takes a frame batch");
  frame_batch_ = std::move(batch);
}

FieldJet Field::framed_jet(const Vec3& y, const DensityJet& d, const FrameJet& f, int p) const {
  // M = s D P / N, s = rho^(1/p), N = ||D P||: dM = (ds D P + s d(D P)) / N - M dN / N,
  // ds = s grad(rho) / (p rho), d(D P) = dD P + D dP; dN = dmu of the largest
  // magnitude for max mu, else the induced norm's envelope derivative.
  FieldJet j;
  j.value.rho = d.rho;
  MagnitudesJet mu;  // dmu = 0 unless the magnitudes vary
  if (mu_jet_) mu = mu_jet_(y);
  else mu.mu = constant_mu_;
  const Mat3 DP = mu.mu.asDiagonal() * f.P;
  std::array<Mat3, 3> dDP;
  for (int m = 0; m < 3; ++m) dDP[m] = mu.mu.asDiagonal() * f.dP[m] + mu.dmu[m].asDiagonal() * f.P;
  int largest = 0;
  double norm = mu.mu.maxCoeff(&largest);
  std::array<double, 3> dnorm{mu.dmu[0][largest], mu.dmu[1][largest], mu.dmu[2][largest]};
  if (normalisation_ == Normalisation::InducedNorm) {
    const InducedNorm n = induced_norm(DP, p);
    norm = n.value;
    for (int m = 0; m < 3; ++m) dnorm[m] = induced_norm_derivative(DP, n, dDP[m], p);
  }
  const double scale = root(j.value.rho, p) / norm;
  j.value.M = scale * DP;
  check(j.value, y);
  for (int m = 0; m < 3; ++m)
    j.dM[m] = scale * dDP[m] + j.value.M * (d.gradient[m] / (p * j.value.rho) - dnorm[m] / norm);
  return j;
}

void Field::jets(const Vec3* y, std::size_t n, int p, FieldJet* out) const {
  if (!frame_jet_ || (!density_batch_ && !frame_batch_)) {
    for (std::size_t k = 0; k < n; ++k) out[k] = jet(y[k], p);
    return;
  }
  thread_local std::vector<DensityJet> density;
  thread_local std::vector<FrameJet> frame;
  density.resize(n);
  frame.resize(n);
  density_jets(y, n, density.data(), true);
  if (frame_batch_) frame_batch_(y, n, frame.data());
  else
    for (std::size_t k = 0; k < n; ++k) frame[k] = frame_jet_(y[k]);
  for (std::size_t k = 0; k < n; ++k) out[k] = framed_jet(y[k], density[k], frame[k], p);
}

void Field::anisotropy_jets(const Vec3* y, std::size_t n, int p, FieldJet* out) const {
  if (frame_jet_) {
    thread_local std::vector<FrameJet> frame;
    frame.resize(n);
    if (frame_batch_) frame_batch_(y, n, frame.data());
    else
      for (std::size_t k = 0; k < n; ++k) frame[k] = frame_jet_(y[k]);
    for (std::size_t k = 0; k < n; ++k) out[k] = framed_jet(y[k], DensityJet{}, frame[k], p);
    return;
  }
  for (std::size_t k = 0; k < n; ++k) {
    // A = M / s, s = rho^(1/p): dA = (dM - A ds) / s with ds / s = grad(rho) / (p rho).
    const FieldJet j = jet(y[k], p);
    const DensityJet d = density_jet(y[k]);
    const double s = root(d.rho, p);
    out[k] = FieldJet{};
    out[k].value.M = j.value.M / s;
    for (int m = 0; m < 3; ++m) out[k].dM[m] = (j.dM[m] - j.value.M * (d.gradient[m] / (p * d.rho))) / s;
  }
}

FieldJet Field::jet(const Vec3& y, int p) const {
  if (frame_jet_) return framed_jet(y, density_jet(y), frame_jet_(y), p);
  FieldJet j;
  if (uniform_) {
    j.value = constant_;
    return j;
  }
  if (isotropic_) {
    // M = rho^(1/p) I: dM/dy_m = M (d rho/dy_m) / (p rho).
    const DensityJet d = density_jet(y);
    j.value.rho = d.rho;
    j.value.M = Mat3::Identity() * root(d.rho, p);
    for (int m = 0; m < 3; ++m) j.dM[m] = j.value.M * (d.gradient[m] / (p * d.rho));
    return j;
  }
  j.value = sample(y, p);
  const double h = difference_step(y);
  if (frame_ && normalisation_ == Normalisation::InducedNorm) {
    // M = s A / N(A), A = D P, s = rho^(1/p): A and s differenced, and N's
    // derivative by the envelope theorem, so that the norm is solved once.
    const Mat3 A = mu_(y).asDiagonal() * frame_(y);
    const InducedNorm n = induced_norm(A, p);
    const double s = root(j.value.rho, p);
    for (int m = 0; m < 3; ++m) {
      Vec3 a = y, b = y;
      a[m] += h;
      b[m] -= h;
      const Mat3 dA = (mu_(a).asDiagonal() * frame_(a) - mu_(b).asDiagonal() * frame_(b)) / (a[m] - b[m]);
      const double ds = (root(density(a), p) - root(density(b), p)) / (a[m] - b[m]);
      j.dM[m] = (ds * A + s * dA) / n.value - j.value.M * (induced_norm_derivative(A, n, dA, p) / n.value);
    }
    return j;
  }
  for (int m = 0; m < 3; ++m) {
    Vec3 a = y, b = y;
    a[m] += h;
    b[m] -= h;
    j.dM[m] = (sample(a, p).M - sample(b, p).M) / (a[m] - b[m]);
  }
  return j;
}

Normalisation parse_normalisation(const std::string& name) {
  if (name == "max") return Normalisation::MaxMagnitude;
  if (name == "pnorm") return Normalisation::InducedNorm;
  throw InputError("unknown normalisation '" + name + "' (expected max or pnorm)");
}

const char* to_string(Normalisation n) { return n == Normalisation::InducedNorm ? "pnorm" : "max"; }

FieldSampling parse_field_sampling(const std::string& name) {
  if (name == "auto") return FieldSampling::Automatic;
  if (name == "cubature") return FieldSampling::Cubature;
  if (name == "tetrahedron") return FieldSampling::Tetrahedron;
  if (name == "frame") return FieldSampling::Frame;
  throw InputError("unknown field sampling '" + name + "' (expected auto, cubature, tetrahedron or frame)");
}

const char* to_string(FieldSampling s) {
  switch (s) {
    case FieldSampling::Automatic: return "auto";
    case FieldSampling::Cubature: return "cubature";
    case FieldSampling::Tetrahedron: return "tetrahedron";
    case FieldSampling::Frame: return "frame";
  }
  return "unknown";
}

double seed_density(const Field& field, const Vec3& y, int p) {
  return std::pow(std::abs(field.sample(y, p).M.determinant()), static_cast<double>(p) / (p + 3));
}

double integrate_seed_density(const Field& field, const Domain& domain, int p) {
  const SimplexRule rule = grundmann_moeller(3, 3);
  double total = 0;
  for (std::size_t t = 0; t < domain.tets().size(); ++t) {
    const auto c = domain.tet_corners(static_cast<int>(t));
    double sum = 0;
    for (std::size_t q = 0; q < rule.weight.size(); ++q) {
      const auto& l = rule.barycentric[q];
      sum += rule.weight[q] * seed_density(field, l[0] * c[0] + l[1] * c[1] + l[2] * c[2] + l[3] * c[3], p);
    }
    total += sum * tet_volume(c[0], c[1], c[2], c[3]);
  }
  return total;
}

void validate_field(const Field& field, const Domain& domain, int p) {
  auto check = [&](const Vec3& y) {
    const FieldSample s = field.sample(y, p);
    std::ostringstream at;
    at << "(" << y.x() << ", " << y.y() << ", " << y.z() << ")";
    if (!(s.rho > 0) || !std::isfinite(s.rho))
      throw InputError("field '" + field.name() + "': density " + std::to_string(s.rho) +
                       " is not positive at " + at.str());
    if (!s.M.allFinite()) throw InputError("field '" + field.name() + "': M is not finite at " + at.str());
    const double det = s.M.determinant();
    if (!(std::abs(det) > 1e-300) || !std::isfinite(det))
      throw InputError("field '" + field.name() + "': M is singular at " + at.str());
  };
  for (const Vec3& y : domain.points()) check(y);
  for (std::size_t t = 0; t < domain.tets().size(); ++t) {
    const auto c = domain.tet_corners(static_cast<int>(t));
    check(0.25 * (c[0] + c[1] + c[2] + c[3]));
  }
}

}  // namespace cvtmesh
