#pragma once

// Eigen decomposition of a 2x2 SPD matrix in plain doubles, shared by the scalar disc probability
// and the per-instruction-set batch kernels. Internal linkage (an anonymous namespace), so every
// translation unit compiles its own copy with its own instruction-set flags.

#include <algorithm>
#include <cmath>

namespace covnav::collision::detail {
namespace {

/// [[a, b], [b, c]] = l1 u1 u1' + l2 u2 u2', l1 >= l2, without cancellation: the small eigenvalue
/// as det / l1, the unit eigenvector u1 from the better-conditioned of the two null-space
/// candidates ((1, 0) for a multiple of the identity).
inline void eigen2(double a, double b, double c, double* l1, double* l2, double* u1x, double* u1y) {
  const double scale = a > c ? a : c;
  const double an = a / scale, bn = b / scale, cn = c / scale;
  const double hd = 0.5 * (an - cn);
  const double rad = std::sqrt(hd * hd + bn * bn);
  const double l1n = 0.5 * (an + cn) + rad;
  const double detn = an * cn - bn * bn;
  *l1 = l1n * scale;
  const double l2n = detn / l1n;
  *l2 = (l2n > 0.0 ? l2n : 0.0) * scale;
  const double vx = hd >= 0.0 ? hd + rad : bn, vy = hd >= 0.0 ? bn : rad - hd;
  const double n = std::sqrt(vx * vx + vy * vy);
  *u1x = n > 0.0 ? vx / n : 1.0;
  *u1y = n > 0.0 ? vy / n : 0.0;
}

}  // namespace
}  // namespace covnav::collision::detail
