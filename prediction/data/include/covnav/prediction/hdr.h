#pragma once

#include <Eigen/Core>

#include "covnav/core/gaussian_mixture.h"

namespace covnav::prediction {

/// Accuracy settings of hdrLevel() for mixtures that are neither one Gaussian nor concentric.
struct HdrOptions {
  int angle_pieces = 12;  ///< base pieces of [0, 2 pi) per component (plus tangent breaks)
  int angle_nodes = 6;    ///< Gauss-Legendre nodes per angular piece
  /// Pieces narrower than a base piece (2 pi / angle_pieces) get angle_nodes scaled by their
  /// width, but at least this many; 0: angle_nodes on every piece.
  int min_piece_nodes = 2;
  /// Along a ray, cut points closer than this many widths of the narrowest bump to the previous
  /// one are merged (many overlapping components put theirs close together); 0: none merged.
  double merge_cut_widths = 0.25;
  int concentric_angles = 64;  ///< trapezoid nodes of the concentric path (periodic: spectral)
};

/// The highest-density-region level of a point under a mixture p: the mass of the region where
/// the density is higher than at the point, u(y) = P_{X~p}(p(X) > p(y)), in [0, 1]. The point is
/// inside HDR_a, the smallest region of mass a, exactly when u(y) < a, so the fraction of truths
/// with u < a is the HDR coverage at level a (docs/metrics.md).
///
/// How it is computed: for one Gaussian u = 1 - exp(-d^2 / 2) (d the Mahalanobis distance), so
/// HDR coverage at a = 1 - exp(-r^2 / 2) is PPEI_r; for components with one mean and covariances
/// proportional to one matrix (scale mixtures) u = sum_j w_j (1 - exp(-d^2 / (2 s_j))); for
/// concentric components (one mean, any covariances) polar quadrature about the mean, where the
/// region is star-shaped and the radial integral is closed-form; for any other mixture
/// u = sum_j w_j P_j(p(X) > p(y)), each term by polar quadrature about component j's mean in its
/// whitened frame: Gauss-Legendre in the angle with breaks at the tangents to every component's
/// support ellipse {w_i N_i > p(y) / K} (which together contain the region); along each ray
/// the density is a sum of 1-D Gaussian bumps in rho, cut at every bump's peak and at every
/// interior extremum into monotone pieces, each crossing found by bracketed Newton, the radial
/// mass in closed form; radial cuts closer than HdrOptions::merge_cut_widths are merged and
/// narrow angular pieces get fewer nodes (what makes 25 overlapping components affordable:
/// bench/hdr_bench.cpp); components of weight below 1e-9 are left out (together they move u by
/// less than 3e-8 for 25 components). Error against a finer quadrature and Monte Carlo:
/// tests/prediction/hdr_test.cpp (5e-5 per point on average, under 1e-3 at worst). Thread-safe.
double hdrLevel(const core::GaussianMixture2& mixture, const Eigen::Vector2d& p_world,
                const HdrOptions& options = {});

/// The HDR level forced through the general (non-concentric) path, for tests of its accuracy.
double hdrLevelGeneral(const core::GaussianMixture2& mixture, const Eigen::Vector2d& p_world,
                       const HdrOptions& options = {});

}  // namespace covnav::prediction
