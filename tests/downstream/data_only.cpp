// A downstream program against the libtorch-free targets alone: covnav::prediction_data (the
// ETH/UCY reader and windows) and covnav::scenario_format (the scenario YAML loader). The install
// test checks that it loads no libtorch library.
#include <iostream>

#include "covnav/prediction/dataset.h"
#include "covnav/prediction/windows.h"
#include "covnav/scenarios/scenario.h"

int main() {
  std::string text;
  for (int f = 0; f < 20; ++f) {
    text += std::to_string(10 * f) + " 1 " + std::to_string(0.5 * f) + " 0\n" +
            std::to_string(10 * f) + " 2 0 " + std::to_string(0.4 * f) + "\n";
  }
  const auto rec = covnav::prediction::parseTrajectoryText(text, "inline.txt");
  const auto windows = covnav::prediction::buildWindows(rec);
  const auto scenario = covnav::scenarios::parseScenario(
      "covnav_scenario: 1\nname: data_only\nmap:\n  bounds: {min: [-5, -5], max: [5, 5]}\n"
      "start: {position: [-4, 0]}\ngoal: {position: [4, 0]}\ndelta: 0.05\ncrowd: {source: "
      "synthetic, pattern: plaza, pedestrians: 5}\n",
      "inline.yaml", ".");
  std::cout << "data_only: " << rec.scene.agents.size() << " agents, " << windows.size()
            << " windows, scenario " << scenario.name << " with " << scenario.episodes.size()
            << " episode\n";
  return rec.scene.agents.size() == 2 && windows.size() == 1 && scenario.episodes.size() == 1 ? 0
                                                                                              : 1;
}
