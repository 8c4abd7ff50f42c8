#pragma once

namespace covnav::prediction {
class PredictorRegistry;
namespace detail {
/// Registers every predictor this module builds (explicitly, so static linking keeps them).
void registerBuiltinPredictors(PredictorRegistry& registry);
}  // namespace detail
}  // namespace covnav::prediction
