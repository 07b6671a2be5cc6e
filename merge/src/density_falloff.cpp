#include "cvtmesh/merge/density_falloff.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include "cvtmesh/engine/parallel.hpp"

namespace cvtmesh {

Field::Scalar falloff_factor(const Domain& voi, double length, double floor) {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  const int g = 48;
  const Box b = voi.bounding_box();
  const Vec3 step = (b.hi - b.lo) / g;
  auto table = std::make_shared<std::vector<double>>((g + 1) * (g + 1) * (g + 1));
  parallel_for(table->size(), [&](std::size_t idx) {
    const int i = static_cast<int>(idx % (g + 1)), j = static_cast<int>(idx / (g + 1) % (g + 1)),
              k = static_cast<int>(idx / ((g + 1) * (g + 1)));
    const Vec3 y = b.lo + Vec3(i, j, k).cwiseProduct(step);
    if (voi.locate(y) >= 0) {
      (*table)[idx] = 1.0;
      return;
    }
    // Distance to the boundary triangles within reach (beyond 3 lengths s = floor).
    Box q;
    q.lo = y - Vec3::Constant(3 * length);
    q.hi = y + Vec3::Constant(3 * length);
    double d2 = std::numeric_limits<double>::infinity();
    const K::Point_3 p(y.x(), y.y(), y.z());
    voi.boundary_tree().query(q, [&](int t) {
      const auto& tri = voi.boundary_triangles()[t];
      auto pt = [&](int v) { return K::Point_3(voi.points()[v].x(), voi.points()[v].y(), voi.points()[v].z()); };
      d2 = std::min(d2, CGAL::to_double(CGAL::squared_distance(p, K::Triangle_3(pt(tri[0]), pt(tri[1]), pt(tri[2])))));
    });
    (*table)[idx] = std::max(floor, std::exp(-d2 / (length * length)));
  });
  return [table, b, step, g](const Vec3& y) {
    const Vec3 t = (y - b.lo).cwiseQuotient(step);
    double w[3][2];
    int base[3];
    for (int a = 0; a < 3; ++a) {
      base[a] = std::min(std::max(static_cast<int>(std::floor(t[a])), 0), g - 1);
      const double f = std::min(std::max(t[a] - base[a], 0.0), 1.0);
      w[a][0] = 1 - f;
      w[a][1] = f;
    }
    double s = 0;
    for (int c = 0; c < 8; ++c) {
      const int di = c & 1, dj = (c >> 1) & 1, dk = (c >> 2) & 1;
      s += w[0][di] * w[1][dj] * w[2][dk] *
           (*table)[((base[2] + dk) * (g + 1) + base[1] + dj) * (g + 1) + base[0] + di];
    }
    return s;
  };
}

Field density_falloff(const Field& field, Field::Scalar factor) {
  return Field(field.name() + "+falloff", [&field, factor](const Vec3& y) { return field.density(y) * factor(y); },
               [&field, factor](const Vec3& y, int p) -> Mat3 {
                 const FieldSample s = field.sample(y, p);
                 return std::pow(factor(y), 1.0 / p) * s.M;  // eq. (10): M scales with rho^(1/p)
               });
}

}  // namespace cvtmesh
