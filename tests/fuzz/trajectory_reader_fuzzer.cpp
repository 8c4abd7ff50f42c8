// libFuzzer target: the ETH/UCY reader (prediction::parseTrajectoryText) on arbitrary text, and
// the windows and resampled observations built from whatever it accepts. Refusals are
// covnav::Error; an accepted file holds only finite, in-range values on the frame grid.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "covnav/core/error.h"
#include "covnav/prediction/dataset.h"
#include "covnav/prediction/resampling.h"
#include "covnav/prediction/windows.h"

namespace {

using namespace covnav::prediction;

void require(bool ok) {
  if (!ok) std::abort();
}

void checkAccepted(const RecordedScene& rec) {
  for (std::size_t i = 1; i < rec.frames.size(); ++i) require(rec.frames[i - 1] < rec.frames[i]);
  for (const auto& a : rec.scene.agents) {
    require(a.t_s.size() == a.p_world.size() && !a.t_s.empty());
    for (std::size_t k = 0; k < a.size(); ++k) {
      require(std::isfinite(a.t_s[k]) && std::abs(a.t_s[k]) <= kMaxTimeS);
      require(std::abs(a.p_world[k].x()) <= kMaxCoordinateM &&
              std::abs(a.p_world[k].y()) <= kMaxCoordinateM);
      if (k > 0) require(a.t_s[k - 1] < a.t_s[k]);
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // The first byte picks the format (ETH/UCY's 10 ids per 0.4 s, or 6 ids, or 1) and how many
  // frames a file needs; the rest is the file.
  if (size == 0) return 0;
  DatasetFormat format;
  format.frame_step = data[0] % 3 == 0 ? 10 : data[0] % 3 == 1 ? 6 : 1;
  const std::size_t min_frames = 1 + (data[0] >> 2) % 3;
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  try {
    const RecordedScene rec = parseTrajectoryText(text, "fuzz.txt", format, min_frames);
    checkAccepted(rec);
    WindowOptions wo;
    wo.obs_len = 3;
    wo.pred_len = 2;
    wo.min_targets = 1;
    const auto windows = buildWindows(rec, wo);
    GridOptions grid;
    grid.dt_s = format.dt_s;
    grid.obs_len = 3;
    grid.horizon_steps = 2;
    for (std::size_t w = 0; w < windows.size() && w < 4; ++w) {
      const auto& win = windows[w];
      require(win.future.size() == win.observation.agents.size());
      for (std::size_t t : win.targets) require(t < win.observation.agents.size());
      const auto obs = resampleObservation(win.observation.agents, win.observation.t0_s, grid);
      for (const auto& a : obs.agents) {
        for (std::size_t k = 0; k < a.size(); ++k) require(a.t_s[k] <= win.observation.t0_s + 1e-9);
      }
    }
  } catch (const covnav::Error&) {
    // A refused file: the expected outcome for most inputs.
  }
  return 0;
}
