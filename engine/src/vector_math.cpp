#include "vector_math.hpp"

#include <cmath>

#ifdef CVTMESH_LIBMVEC
// glibc declares these vector variants only under -ffast-math, whose other
// assumptions (no NaN, no infinity) the field checks cannot make; declaring
// them here lets -fopenmp-simd call libmvec with IEEE semantics kept.
// Each loop is compiled twice, for AVX2 (4 lanes, chosen at load time where
// the processor has it) and for the baseline (2 lanes).
extern "C" {
__attribute__((simd("notinbranch"))) double sin(double);
__attribute__((simd("notinbranch"))) double cos(double);
__attribute__((simd("notinbranch"))) double exp(double);
}
#define CVTMESH_VECTOR_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define CVTMESH_VECTOR_CLONES
#endif

namespace cvtmesh::vector_math {

CVTMESH_VECTOR_CLONES void sin_cos(const double* x, double* s, double* c, std::size_t n) {
#pragma omp simd
  for (std::size_t k = 0; k < n; ++k) {
    s[k] = std::sin(x[k]);
    c[k] = std::cos(x[k]);
  }
}

CVTMESH_VECTOR_CLONES void exp(const double* x, double* e, std::size_t n) {
#pragma omp simd
  for (std::size_t k = 0; k < n; ++k) e[k] = std::exp(x[k]);
}

}  // namespace cvtmesh::vector_math
