// Packing, validation, instruction-set dispatch and the scalar fallback of the batch risk API; the
// kernels are in batch_risk_kernel.h (one translation unit per instruction set).
#include "covnav/collision/batch_risk.h"

#include <cmath>
#include <sstream>

#include "batch_risk_abi.h"
#include "check_query.h"
#include "covnav/collision/disc_probability.h"
#include "covnav/core/error.h"
#include "mills_ratio.h"

namespace covnav::collision {

namespace {

using Screening = BatchRiskOptions::Screening;

std::string elementError(const char* who, std::size_t index, const std::string& what) {
  std::ostringstream os;
  os << who << ": element " << index << ": " << what;
  return os.str();
}

const detail::BatchKernels& kernelsFor(core::Isa isa) {
  switch (core::resolveIsa(isa)) {
    case core::Isa::kAvx512:
      return detail::batchKernelsAvx512();
    case core::Isa::kAvx2:
      return detail::batchKernelsAvx2();
    default:
      return detail::batchKernelsSse2();
  }
}

/// Kernel arguments for one disc (stride 0) or one disc per element (stride 1).
detail::BatchKernelArgs kernelArgs(const GaussianBatch& g, const double* x, const double* y,
                                   const double* r, std::size_t stride, double* out) {
  detail::BatchKernelArgs a;
  a.n = g.size();
  a.mean_x = g.meanX();
  a.mean_y = g.meanY();
  a.cov_xx = g.covXX();
  a.cov_xy = g.covXY();
  a.cov_yy = g.covYY();
  a.disc_x = x;
  a.disc_y = y;
  a.radius = r;
  a.disc_stride = stride;
  a.mills = detail::millsTable();
  a.out = out;
  return a;
}

void checkSizes(const GaussianBatch& g, const DiscBatch& d, const char* who) {
  if (g.size() != d.size()) {
    std::ostringstream os;
    os << who << ": " << g.size() << " Gaussians but " << d.size() << " discs";
    throw Error(os.str());
  }
}

void runExact(const GaussianBatch& g, detail::BatchKernelArgs args, const BatchRiskOptions& options,
              BatchInfo* info) {
  if (const std::string err = options.validate(); !err.empty()) {
    throw Error("discProbabilityBatch: " + err);
  }
  const core::Isa isa = core::resolveIsa(options.isa);
  const detail::BatchKernels& k = kernelsFor(isa);
  const std::size_t n = g.size();
  if (options.screening != Screening::kNone) {
    // The bounds go to out first; the exact kernel keeps those below screen_below.
    if (options.screening == Screening::kAnnulus) {
      k.annulus(args);
    } else {
      k.half_plane(args);
    }
    if (options.screening == Screening::kBoth) {
      thread_local std::vector<double> second;
      second.resize(n);
      detail::BatchKernelArgs b = args;
      b.out = second.data();
      k.annulus(b);
      for (std::size_t i = 0; i < n; ++i) args.out[i] = std::min(args.out[i], second[i]);
    }
    args.screening = static_cast<int>(options.screening);
    args.screen_below = options.screen_below;
  }
  if (info) {
    info->paths.resize(n);
    args.path = reinterpret_cast<std::uint8_t*>(info->paths.data());
  }
  k.exact(args);
  // The elements the kernel left to the scalar function (NaN): flat limit, extreme ratios.
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isnan(args.out[i])) continue;
    const std::size_t d = i * args.disc_stride;
    Eigen::Matrix2d cov;
    cov << g.covXX()[i], g.covXY()[i], g.covXY()[i], g.covYY()[i];
    const core::Gaussian2 gi(Eigen::Vector2d(g.meanX()[i], g.meanY()[i]), cov);
    args.out[i] =
        discProbability(gi, Eigen::Vector2d(args.disc_x[d], args.disc_y[d]), args.radius[d]);
  }
  if (info) {
    static_assert(sizeof(BatchPath) == 1, "BatchPath is one byte: the kernels write it");
    info->trivial = info->vector = info->scalar = info->screened = 0;
    std::size_t* counts[] = {&info->trivial, &info->vector, &info->scalar, &info->screened};
    for (BatchPath p : info->paths) ++*counts[static_cast<std::size_t>(p)];  // BatchPath's order
    info->isa = isa;
  }
}

}  // namespace

// ---- GaussianBatch, DiscBatch -------------------------------------------------------------------

GaussianBatch::GaussianBatch(const std::vector<core::Gaussian2>& gaussians) {
  reserve(gaussians.size());
  for (const auto& g : gaussians) add(g);
}

void GaussianBatch::add(const core::Gaussian2& g) {
  mean_x_.push_back(g.mean().x());
  mean_y_.push_back(g.mean().y());
  cov_xx_.push_back(g.cov()(0, 0));
  cov_xy_.push_back(g.cov()(0, 1));
  cov_yy_.push_back(g.cov()(1, 1));
}

void GaussianBatch::add(double mean_x, double mean_y, double cov_xx, double cov_xy, double cov_yy) {
  if (!std::isfinite(mean_x) || !std::isfinite(mean_y)) {
    throw Error(elementError("GaussianBatch::add", size(), "the mean is not finite"));
  }
  Eigen::Matrix2d cov;
  cov << cov_xx, cov_xy, cov_xy, cov_yy;
  if (const std::string err = core::checkSpd(cov); !err.empty()) {
    throw Error(elementError("GaussianBatch::add", size(), err));
  }
  mean_x_.push_back(mean_x);
  mean_y_.push_back(mean_y);
  cov_xx_.push_back(cov_xx);
  cov_xy_.push_back(cov_xy);
  cov_yy_.push_back(cov_yy);
}

void GaussianBatch::clear() {
  for (auto* v : {&mean_x_, &mean_y_, &cov_xx_, &cov_xy_, &cov_yy_}) v->clear();
}

void GaussianBatch::reserve(std::size_t n) {
  for (auto* v : {&mean_x_, &mean_y_, &cov_xx_, &cov_xy_, &cov_yy_}) v->reserve(n);
}

void DiscBatch::add(const Eigen::Vector2d& p_world, double radius_m) {
  if (!p_world.allFinite() || !(radius_m >= 0.0) || !std::isfinite(radius_m)) {
    std::ostringstream os;
    os << "centre (" << p_world.x() << ", " << p_world.y() << ") and radius " << radius_m
       << " m: the centre must be finite and the radius finite and >= 0";
    throw Error(elementError("DiscBatch::add", size(), os.str()));
  }
  x_.push_back(p_world.x());
  y_.push_back(p_world.y());
  radius_.push_back(radius_m);
}

void DiscBatch::clear() {
  for (auto* v : {&x_, &y_, &radius_}) v->clear();
}

void DiscBatch::reserve(std::size_t n) {
  for (auto* v : {&x_, &y_, &radius_}) v->reserve(n);
}

std::string BatchRiskOptions::validate() const {
  if (screening != Screening::kNone && !(screen_below >= 0.0 && screen_below <= 1.0)) {
    std::ostringstream os;
    os << "screen_below must be in [0, 1], got " << screen_below;
    return os.str();
  }
  if (!core::isaSupported(isa)) {
    return std::string("instruction set ") + core::isaName(isa) + " is not supported by this CPU";
  }
  return "";
}

// ---- the batch functions -----------------------------------------------------------------------

void discProbabilityBatch(const GaussianBatch& g, const Eigen::Vector2d& p_world, double radius_m,
                          double* out, const BatchRiskOptions& options, BatchInfo* info) {
  detail::checkQuery(p_world, radius_m, "discProbabilityBatch");
  const double x = p_world.x(), y = p_world.y();
  runExact(g, kernelArgs(g, &x, &y, &radius_m, 0, out), options, info);
}

void discProbabilityBatch(const GaussianBatch& g, const DiscBatch& discs, double* out,
                          const BatchRiskOptions& options, BatchInfo* info) {
  checkSizes(g, discs, "discProbabilityBatch");
  runExact(g, kernelArgs(g, discs.x(), discs.y(), discs.radius(), 1, out), options, info);
}

void halfPlaneBoundBatch(const GaussianBatch& g, const Eigen::Vector2d& p_world, double radius_m,
                         double* out, core::Isa isa) {
  detail::checkQuery(p_world, radius_m, "halfPlaneBoundBatch");
  const double x = p_world.x(), y = p_world.y();
  kernelsFor(isa).half_plane(kernelArgs(g, &x, &y, &radius_m, 0, out));
}

void halfPlaneBoundBatch(const GaussianBatch& g, const DiscBatch& discs, double* out,
                         core::Isa isa) {
  checkSizes(g, discs, "halfPlaneBoundBatch");
  kernelsFor(isa).half_plane(kernelArgs(g, discs.x(), discs.y(), discs.radius(), 1, out));
}

void annulusBoundBatch(const GaussianBatch& g, const Eigen::Vector2d& p_world, double radius_m,
                       double* out, core::Isa isa) {
  detail::checkQuery(p_world, radius_m, "annulusBoundBatch");
  const double x = p_world.x(), y = p_world.y();
  kernelsFor(isa).annulus(kernelArgs(g, &x, &y, &radius_m, 0, out));
}

void annulusBoundBatch(const GaussianBatch& g, const DiscBatch& discs, double* out, core::Isa isa) {
  checkSizes(g, discs, "annulusBoundBatch");
  kernelsFor(isa).annulus(kernelArgs(g, discs.x(), discs.y(), discs.radius(), 1, out));
}

}  // namespace covnav::collision
