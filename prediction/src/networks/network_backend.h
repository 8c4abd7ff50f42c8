#pragma once

// Which implementation runs a trained network at inference, without torch headers.

#include "covnav/prediction/predictor_registry.h"

namespace covnav::prediction::detail {

/// Which implementation runs a trained network at inference: the Eigen path (eigen_nn.h, the
/// default; fast for single scenes) or libtorch (the reference the Eigen path is tested against).
enum class NetworkBackend { kEigen, kLibtorch };
/// The backend predictors use when none is named: $COVNAV_NN_BACKEND (eigen or libtorch) if set,
/// else kEigen. Throws covnav::Error on another value.
NetworkBackend defaultNetworkBackend();
/// options.network_backend ("eigen", "libtorch"), or defaultNetworkBackend() when empty.
NetworkBackend networkBackendFor(const PredictorOptions& options);

}  // namespace covnav::prediction::detail
