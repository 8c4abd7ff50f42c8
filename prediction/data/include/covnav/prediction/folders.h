#pragma once

#include <string>

namespace covnav::prediction {

/// Where the ETH/UCY data lives: `value` if not empty, else $COVNAV_DATA, else
/// ../shared/data/eth_ucy relative to the source tree. Throws covnav::Error naming the place it
/// looked when that folder does not exist.
std::string resolveDataRoot(const std::string& value = "");
/// The same without throwing: empty when no data folder is found.
std::string findDataRoot(const std::string& value = "");

/// The folder of trained model files: `value` if not empty, else $COVNAV_MODELS, else the
/// installed package's share/covnav/models (found next to the covnav library, then next to the
/// executable), else the source tree's models/. Never throws; a missing model file is reported
/// by the factory that reads it.
std::string resolveModelsDir(const std::string& value = "");

/// The folder of the shipped scenario files (scenarios/data: plan-once templates, and the
/// closed-loop episode sets in its closed_loop/ subfolder), found like resolveModelsDir():
/// `value`, else $COVNAV_SCENARIOS, else the installed share/covnav/scenarios, else the source
/// tree's scenarios/data. Never throws.
std::string resolveScenariosDir(const std::string& value = "");

/// True for the model sets a predictor can be built from: all5 (trained on all five training
/// parts; for deployment) and the five split names (leave-one-scene-out evaluation).
bool isModelSetName(const std::string& name);

}  // namespace covnav::prediction
