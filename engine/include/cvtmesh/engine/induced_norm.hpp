// The induced p-norm of a 3x3 matrix, ||A||_p = max_{x != 0} ||A x||_p / ||x||_p,
// the normalisation of eq. (10) as the paper writes it.
//
// For p = 2 it is the largest singular value; for other p it has no closed
// form (computing it is NP-hard in general dimension). In 3D, for an even p,
// ||A x||_p^p / ||x||_p^p is a ratio of polynomials, maximised over the unit
// sphere by Newton's method from the three best of 13 directions (the axes,
// the face and the body diagonals). Boyd's power iteration (Higham 1992,
// "Estimating the matrix p-norm") converges too slowly near rotations close
// to the identity, where the ratio is nearly flat, to give the derivative.
// The maximiser need not be unique: where two directions attain the maximum,
// the norm has a kink as a function of A.
#pragma once
#include "cvtmesh/engine/geometry.hpp"

namespace cvtmesh {

struct InducedNorm {
  double value = 0;  ///< ||A||_p
  Vec3 x;            ///< a maximiser, ||x||_p = 1
};

/// ||A||_p for an even p >= 2.
InducedNorm induced_norm(const Mat3& A, int p);

/// The derivative of ||A||_p along dA at a maximiser n.x (the envelope
/// theorem: the maximiser's own change does not move the maximum), exact
/// where that maximiser is unique.
double induced_norm_derivative(const Mat3& A, const InducedNorm& n, const Mat3& dA, int p);

}  // namespace cvtmesh
