// The built-in fields named on the command line (make_field): the paper's
// Tests 1, 2 and 4-5 and BD, with their densities and frames in closed form.
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include "cvtmesh/engine/error.hpp"
#include "cvtmesh/engine/field.hpp"
#include "vector_math.hpp"

namespace cvtmesh {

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

Field::FrameJet radial_frame_jet(const Vec3& d) {
  return radial_frame_jet(d, {Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ()});
}

namespace {

// Test 2's frame, rows (z, e_r, e_t): e_r = (x, y, 0) / d, e_t = z x e_r, d
// the distance to the z axis, with de_r = (I - e_r e_r^T) dy_h / d (dy_h the
// horizontal part) and de_t = z x de_r. The identity on the axis.
Field::FrameJet cylinder_frame_jet(const Vec3& y) {
  Field::FrameJet f;
  const double d = std::sqrt(y.x() * y.x() + y.y() * y.y());
  f.P = Mat3::Identity();
  for (Mat3& m : f.dP) m.setZero();
  if (d < 1e-12) return f;
  const Vec3 er(y.x() / d, y.y() / d, 0);
  f.P.row(0) = Vec3::UnitZ();
  f.P.row(1) = er;
  f.P.row(2) = Vec3::UnitZ().cross(er);
  for (int m = 0; m < 2; ++m) {
    const Vec3 der = (Vec3::Unit(m) - er * er[m]) / d;
    f.dP[m].row(1) = der;
    f.dP[m].row(2) = Vec3::UnitZ().cross(der);
  }
  return f;
}

// The frame radial about c at a tetrahedron's points, in one call.
Field::FrameBatch radial_frames(const Vec3& c) {
  return [c](const Vec3* y, std::size_t n, Field::FrameJet* out) {
    for (std::size_t k = 0; k < n; ++k) out[k] = radial_frame_jet(y[k] - c);
  };
}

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
  // rho = 1 and a constant frame: eq. (10) gives a constant M.
  auto constant_field = [&](const std::string& name, const Vec3& mu) {
    return Field::uniform(name, Mat3((mu / mu.maxCoeff()).asDiagonal()));
  };
  if (spec == "iso") return constant_field("iso", Vec3::Ones());
  // Cells twice as long along x as along y and z: shape ratio 2.
  if (spec == "constant") return constant_field("constant", Vec3(1, 2, 2));
  if (name == "radial") {
    const Vec3 c = parse_point(spec, centre);
    Field f = Field::framed("radial", [c](const Vec3& y) { return radial_frame_jet(y - c); }, Vec3::Ones());
    f.set_frame_batch(radial_frames(c));
    return f;
  }
  if (name == "well") {
    // Test 3: a "quadratic" density rising towards a well at c, 1.05 - d^2/L^2
    // (L: half the box's diagonal, so 0.05 at its far corners), and the
    // radial anisotropy turned towards c.
    const Vec3 c = parse_point(spec, centre);
    const double L2 = std::pow(domain.diagonal() / 2, 2);
    Field f = Field::framed("well", [c, L2](const Vec3& y) { return 1.05 - (y - c).squaredNorm() / L2; },
                            [c, L2](const Vec3& y) {
                              return DensityJet{1.05 - (y - c).squaredNorm() / L2, -2 * (y - c) / L2};
                            },
                            [c](const Vec3& y) { return radial_frame_jet(y - c); }, Vec3::Ones());
    f.set_frame_batch(radial_frames(c));
    return f;
  }
  if (spec == "levy") {
    // Test 1: density on [-1,1]^3 with facets oriented towards the origin.
    Field f = Field::framed("levy", levy_density, levy_density_jet,
                            [](const Vec3& y) { return radial_frame_jet(y); }, Vec3::Ones());
    f.set_density_batch(levy_density_jets);
    f.set_frame_batch(radial_frames(Vec3::Zero()));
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
    auto rho = [](const Vec3& y) { return 1.0 / (0.05 + y.x() * y.x() + y.y() * y.y()); };
    auto rho_jet = [](const Vec3& y) {
      const double r = 1.0 / (0.05 + y.x() * y.x() + y.y() * y.y());
      return DensityJet{r, -2 * r * r * Vec3(y.x(), y.y(), 0)};
    };
    return Field::framed("cylinder", rho, rho_jet, cylinder_frame_jet, [](const Vec3& y) {
      // Clamped at d = 1 (the drilled sphere's equator), where dmu jumps: the
      // side d < 1 is taken there.
      const double d = std::sqrt(y.x() * y.x() + y.y() * y.y());
      Field::MagnitudesJet mu;
      if (d < 1) {
        mu.mu = Vec3(1, 1 - 0.5 * d, 1 - 0.5 * d);
        if (d > 0)
          for (int m = 0; m < 2; ++m) mu.dmu[m] = Vec3(0, -0.5 * y[m] / d, -0.5 * y[m] / d);
      } else {
        mu.mu = Vec3(1, 0.5, 0.5);
      }
      return mu;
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

}  // namespace cvtmesh
