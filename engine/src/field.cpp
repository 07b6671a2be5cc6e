#include "cvtmesh/engine/field.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <sstream>
#include <vector>

#include "cvtmesh/engine/cubature.hpp"
#include "cvtmesh/engine/error.hpp"
#include "cvtmesh/engine/induced_norm.hpp"
#include "vector_math.hpp"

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

FieldJet Field::framed_jet(const Vec3& y, const DensityJet& d, int p) const {
  // M = s D P / N, s = rho^(1/p), N = ||D P||: dM = (ds D P + s D dP) / N - M dN / N,
  // ds = s grad(rho) / (p rho); dN = 0 for max mu, else its envelope derivative.
  FieldJet j;
  const FrameJet f = frame_jet_(y);
  j.value.rho = d.rho;
  const Mat3 DP = constant_mu_.asDiagonal() * f.P;
  double norm = constant_mu_.maxCoeff();
  std::array<double, 3> dnorm{0, 0, 0};
  if (normalisation_ == Normalisation::InducedNorm) {
    const InducedNorm n = induced_norm(DP, p);
    norm = n.value;
    for (int m = 0; m < 3; ++m) dnorm[m] = induced_norm_derivative(DP, n, constant_mu_.asDiagonal() * f.dP[m], p);
  }
  const double scale = root(j.value.rho, p) / norm;
  j.value.M = scale * DP;
  check(j.value, y);
  for (int m = 0; m < 3; ++m)
    j.dM[m] = scale * constant_mu_.asDiagonal() * f.dP[m] +
              j.value.M * (d.gradient[m] / (p * j.value.rho) - dnorm[m] / norm);
  return j;
}

void Field::jets(const Vec3* y, std::size_t n, int p, FieldJet* out) const {
  if (!frame_jet_ || !density_batch_) {
    for (std::size_t k = 0; k < n; ++k) out[k] = jet(y[k], p);
    return;
  }
  thread_local std::vector<DensityJet> density;
  density.resize(n);
  density_jets(y, n, density.data(), true);
  for (std::size_t k = 0; k < n; ++k) out[k] = framed_jet(y[k], density[k], p);
}

FieldJet Field::jet(const Vec3& y, int p) const {
  if (frame_jet_) return framed_jet(y, density_jet(y), p);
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

namespace {

Vec3 parse_point(const std::string& spec, const Vec3& fallback) {
  const auto colon = spec.find(':');
  if (colon == std::string::npos) return fallback;
  Vec3 c;
  std::stringstream ss(spec.substr(colon + 1));
  std::string item;
  for (int k = 0; k < 3; ++k) {
    if (!std::getline(ss, item, ',')) throw InputError("field '" + spec + "': expected three numbers after ':'");
    char* end = nullptr;
    c[k] = std::strtod(item.c_str(), &end);
    if (item.empty() || *end != '\0' || !std::isfinite(c[k]))
      throw InputError("field '" + spec + "': '" + item + "' is not a number");
  }
  if (std::getline(ss, item, ',')) throw InputError("field '" + spec + "': expected three numbers after ':'");
  return c;
}

}  // namespace

// Rows u = d / r, e2 = w / |w| with w = a x u (a = z, or x where u is
// parallel to z: singular only there), e3 = u x e2. Differentiated:
// du = (I - u u^T) dd / r,
// de2 = (I - e2 e2^T) (a x du) / |w|, de3 = du x e2 + u x de2.
Field::FrameJet radial_frame_jet(const Vec3& d, const std::array<Vec3, 3>& dd) {
  Field::FrameJet f;
  const double r = d.norm();
  if (r < 1e-12) {
    f.P = Mat3::Identity();
    for (Mat3& m : f.dP) m.setZero();
    return f;
  }
  const Vec3 u = d / r;
  Vec3 axis = Vec3::UnitZ();
  Vec3 w = axis.cross(u);
  if (w.norm() < 1e-12) axis = Vec3::UnitX(), w = axis.cross(u);
  const double wn = w.norm();
  const Vec3 e2 = w / wn, e3 = u.cross(e2);
  f.P.row(0) = u;
  f.P.row(1) = e2;
  f.P.row(2) = e3;
  for (int m = 0; m < 3; ++m) {
    const Vec3 du = (dd[m] - u * u.dot(dd[m])) / r;
    const Vec3 dw = axis.cross(du);
    const Vec3 de2 = (dw - e2 * e2.dot(dw)) / wn;
    f.dP[m].row(0) = du;
    f.dP[m].row(1) = de2;
    f.dP[m].row(2) = du.cross(e2) + u.cross(de2);
  }
  return f;
}

namespace {

// Liu et al. 2009, example 4, extended to 3D (Test 1).
double levy_density(const Vec3& y) {
  const double s = std::sin(M_PI * y.x()) * std::sin(M_PI * y.y()) * std::sin(M_PI * y.z());
  return std::exp(-20.0 * y.squaredNorm()) + 0.05 * s * s;
}

// levy_density and its gradient, sharing the sines and the exponential.
DensityJet levy_density_jet(const Vec3& y) {
  const Vec3 sn(std::sin(M_PI * y.x()), std::sin(M_PI * y.y()), std::sin(M_PI * y.z()));
  const Vec3 cs(std::cos(M_PI * y.x()), std::cos(M_PI * y.y()), std::cos(M_PI * y.z()));
  const double s = sn.prod();
  const double e = std::exp(-20.0 * y.squaredNorm());
  const Vec3 ds = M_PI * Vec3(cs.x() * sn.y() * sn.z(), sn.x() * cs.y() * sn.z(), sn.x() * sn.y() * cs.z());
  return DensityJet{e + 0.05 * s * s, -40.0 * e * y + 0.1 * s * ds};
}

// levy_density_jet at n points, their sines, cosines and exponentials
// computed as arrays (vector_math.hpp).
void levy_density_jets(const Vec3* u, std::size_t n, DensityJet* out) {
  thread_local std::vector<double> buffer;
  buffer.resize(11 * n);
  double* theta = buffer.data();  // pi u, by point and axis
  double* sn = theta + 3 * n;
  double* cs = sn + 3 * n;
  double* power = cs + 3 * n;  // -20 |u|^2
  double* e = power + n;
  for (std::size_t k = 0; k < n; ++k) {
    for (int a = 0; a < 3; ++a) theta[3 * k + a] = M_PI * u[k][a];
    power[k] = -20.0 * u[k].squaredNorm();
  }
  vector_math::sin_cos(theta, sn, cs, 3 * n);
  vector_math::exp(power, e, n);
  for (std::size_t k = 0; k < n; ++k) {
    const double *sk = sn + 3 * k, *ck = cs + 3 * k;
    const double s = sk[0] * sk[1] * sk[2];
    const Vec3 ds = M_PI * Vec3(ck[0] * sk[1] * sk[2], sk[0] * ck[1] * sk[2], sk[0] * sk[1] * ck[2]);
    out[k] = DensityJet{e[k] + 0.05 * s * s, -40.0 * e[k] * u[k] + 0.1 * s * ds};
  }
}

// The fixed rotation of BD: 30 degrees about (1, 2, 3)/|.|, chosen to break
// the alignment of the density's symmetries with the kd-tree cuts.
Mat3 bd_rotation() {
  return Eigen::AngleAxisd(M_PI / 6, Vec3(1, 2, 3).normalized()).toRotationMatrix();
}

Field make_builtin_field(const std::string& spec, const Domain& domain) {
  const std::string name = spec.substr(0, spec.find(':'));
  const Vec3 centre = domain.bounding_box().center();
  auto one = [](const Vec3&) { return 1.0; };
  auto unit_density = [](const Vec3&) { return DensityJet{1.0, Vec3::Zero()}; };
  const std::array<Vec3, 3> unit = {Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ()};
  // rho = 1 and a constant frame: eq. (10) gives a constant M.
  auto constant_field = [&](const std::string& name, const Vec3& mu) {
    return Field::uniform(name, Mat3((mu / mu.maxCoeff()).asDiagonal()));
  };
  if (spec == "iso") return constant_field("iso", Vec3::Ones());
  // Cells twice as long along x as along y and z: shape ratio 2.
  if (spec == "constant") return constant_field("constant", Vec3(1, 2, 2));
  if (name == "radial") {
    const Vec3 c = parse_point(spec, centre);
    return Field::framed("radial", one, unit_density, [c, unit](const Vec3& y) { return radial_frame_jet(y - c, unit); },
                         Vec3::Ones());
  }
  if (name == "well") {
    // Test 3: a "quadratic" density rising towards a well at c, 1.05 - d^2/L^2
    // (L: half the box's diagonal, so 0.05 at its far corners), and the
    // radial anisotropy turned towards c.
    const Vec3 c = parse_point(spec, centre);
    const double L2 = std::pow(domain.diagonal() / 2, 2);
    return Field::framed("well", [c, L2](const Vec3& y) { return 1.05 - (y - c).squaredNorm() / L2; },
                         [c, L2](const Vec3& y) {
                           return DensityJet{1.05 - (y - c).squaredNorm() / L2, -2 * (y - c) / L2};
                         },
                         [c, unit](const Vec3& y) { return radial_frame_jet(y - c, unit); }, Vec3::Ones());
  }
  if (spec == "levy") {
    // Test 1: density on [-1,1]^3 with facets oriented towards the origin.
    Field f = Field::framed("levy", levy_density, levy_density_jet,
                            [unit](const Vec3& y) { return radial_frame_jet(y, unit); }, Vec3::Ones());
    f.set_density_batch(levy_density_jets);
    return f;
  }
  if (spec == "periodic" || spec == "periodic-radial") {
    // BD / Test 5: the Test 1 density, rescaled from the domain's box onto
    // [-1,1]^3 by u = R (2 (y - lo) / ext - 1) and rotated; isotropic. The
    // paper's text gives BD "the density from Test 1", the caption of its
    // Fig. 11 "periodic density and anisotropy from Test 1": periodic-radial
    // adds Test 1's frame, radial about u = 0, carried back to y (rows P_u R).
    const Box b = domain.bounding_box();
    const Mat3 R = bd_rotation();
    const Vec3 lo = b.lo, ext = b.hi - b.lo;
    const Vec3 du = (2 * ext.cwiseInverse()).eval();  // d(2 (y - lo) / ext - 1)/dy
    auto map = [=](const Vec3& y) -> Vec3 { return R * Vec3((y - lo).cwiseProduct(du).array() - 1.0); };
    auto rho = [=](const Vec3& y) { return levy_density(map(y)); };
    auto rho_jet = [=](const Vec3& y) {
      DensityJet d = levy_density_jet(map(y));
      d.gradient = (R.transpose() * d.gradient).cwiseProduct(du);
      return d;
    };
    auto rho_batch = [=](const Vec3* y, std::size_t n, DensityJet* out) {
      thread_local std::vector<Vec3> u;
      u.resize(n);
      for (std::size_t k = 0; k < n; ++k) u[k] = map(y[k]);
      levy_density_jets(u.data(), n, out);
      for (std::size_t k = 0; k < n; ++k) out[k].gradient = (R.transpose() * out[k].gradient).cwiseProduct(du);
    };
    Field f = Field::isotropic("periodic", rho, rho_jet);
    if (spec == "periodic-radial") {
      const std::array<Vec3, 3> dmap = {R.col(0) * du.x(), R.col(1) * du.y(), R.col(2) * du.z()};
      f = Field::framed("periodic-radial", rho, rho_jet,
                        [=](const Vec3& y) {
                          Field::FrameJet frame = radial_frame_jet(map(y), dmap);
                          frame.P *= R;
                          for (Mat3& d : frame.dP) d *= R;
                          return frame;
                        },
                        Vec3::Ones());
    }
    f.set_density_batch(rho_batch);
    return f;
  }
  if (spec == "cylinder") {
    // Test 2: axis z; d = distance to it. mu_1 = 1 along the axis,
    // mu_2 = mu_3 = 1 - d/2 in [1/2, 1] (radial and tangential), rho = 1/(0.05 + d^2).
    auto dist = [](const Vec3& y) { return std::hypot(y.x(), y.y()); };
    return Field("cylinder",
                 [=](const Vec3& y) {
                   const double d = dist(y);
                   return 1.0 / (0.05 + d * d);
                 },
                 [=](const Vec3& y) {
                   const double d = dist(y);
                   Mat3 P = Mat3::Identity();
                   if (d > 1e-12) {
                     const Vec3 er(y.x() / d, y.y() / d, 0);
                     P.row(0) = Vec3::UnitZ();
                     P.row(1) = er;
                     P.row(2) = Vec3::UnitZ().cross(er);
                   }
                   return P;
                 },
                 [=](const Vec3& y) -> Vec3 {
                   const double m = 1.0 - 0.5 * std::min(dist(y), 1.0);
                   return Vec3(1, m, m);
                 });
  }
  throw InputError("unknown field '" + spec +
                   "' (expected iso, constant, radial[:cx,cy,cz], well[:cx,cy,cz], levy, cylinder, periodic, periodic-radial)");
}

}  // namespace

Field make_field(const std::string& spec, const Domain& domain) {
  Field f = make_builtin_field(spec, domain);
  f.set_length_scale(domain.diagonal() > 0 ? domain.diagonal() : 1.0);
  return f;
}

Normalisation parse_normalisation(const std::string& name) {
  if (name == "max") return Normalisation::MaxMagnitude;
  if (name == "pnorm") return Normalisation::InducedNorm;
  throw InputError("unknown normalisation '" + name + "' (expected max or pnorm)");
}

const char* to_string(Normalisation n) { return n == Normalisation::InducedNorm ? "pnorm" : "max"; }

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
