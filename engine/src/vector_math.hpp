// sin, cos and exp of whole arrays, for fields evaluated at a tetrahedron's
// cubature points at once. With glibc the loops call its vector math library
// (libmvec, within 4 ulp; 4 lanes with AVX2, 2 at the x86-64 baseline),
// 6 times faster with AVX2 (2.5 without) than the scalar calls that dominate
// the cost of a trigonometric field; elsewhere they are plain loops.
#pragma once
#include <cstddef>

namespace cvtmesh::vector_math {

/// s[k] = sin(x[k]), c[k] = cos(x[k]) for k < n.
void sin_cos(const double* x, double* s, double* c, std::size_t n);

/// e[k] = exp(x[k]) for k < n.
void exp(const double* x, double* e, std::size_t n);

}  // namespace cvtmesh::vector_math
