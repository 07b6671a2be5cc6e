// A field linear in y, so that ||M(y)(y - x)||_p^p is a polynomial of degree
// 2p: with a cubature margin of p the integrals are exact, and finite
// differences test the gradient formulas themselves.
#pragma once
#include "cvtmesh/engine/field.hpp"

namespace cvtmesh::test {

inline Field linear_field() {
  return Field(
      "linear", [](const Vec3& y) { return 1.0 + 0.1 * y.x(); },
      [](const Vec3& y, int) -> Mat3 {
        Mat3 M;
        M << 1 + 0.2 * y.x(), 0.05 * y.y(), 0.1, 0.03 * y.z(), 0.8 + 0.1 * y.y(), 0.02 * y.x(), 0.0, 0.04 * y.z(),
            1.2 - 0.1 * y.z();
        return M;
      });
}

}  // namespace cvtmesh::test
