#pragma once

#include <Eigen/Core>

namespace covnav::prediction::detail {

/// One observed step of an agent's history as the Eigen networks' inputs see it, in world units
/// (metres, seconds): the position, the velocity (the difference to the previous sample over dt,
/// 0 where either sample is missing), the acceleration (the velocity's difference over dt, 0
/// where any of the three samples is missing) and the sample's mask; nn_torch's differences()
/// on the libtorch side.
struct HistoryStep {
  float p[2], v[2], a[2];
  float mask;
};

/// Calls step(t, h) for t = 0 .. T - 1 over one agent's T samples (positions obs[2 t],
/// obs[2 t + 1]; masks mask[t]). The one history-feature builder of the Eigen networks
/// (CovarianceNet's encoder and the Trajectron's history).
template <class Step>
void forEachHistoryStep(const float* obs, const float* mask, Eigen::Index T, float dt,
                        Step&& step) {
  float v_prev[2] = {0.0f, 0.0f};
  float vm_prev = 0.0f;
  for (Eigen::Index t = 0; t < T; ++t) {
    const float vm = t > 0 ? mask[t] * mask[t - 1] : 0.0f;
    const float am = t > 0 ? vm * vm_prev : 0.0f;
    HistoryStep h;
    for (int d = 0; d < 2; ++d) {
      const float v = t > 0 ? (obs[t * 2 + d] - obs[(t - 1) * 2 + d]) / dt * vm : 0.0f;
      const float a = t > 0 ? (v - v_prev[d]) / dt * am : 0.0f;
      h.p[d] = obs[t * 2 + d];
      h.v[d] = v;
      h.a[d] = a;
      v_prev[d] = v;
    }
    h.mask = mask[t];
    vm_prev = vm;
    step(t, h);
  }
}

}  // namespace covnav::prediction::detail
