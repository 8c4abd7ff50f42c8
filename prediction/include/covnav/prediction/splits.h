#pragma once

#include <string>
#include <vector>

#include "covnav/prediction/dataset.h"
#include "covnav/prediction/windows.h"

namespace covnav::prediction {

/// The five leave-one-scene-out splits of ETH/UCY, in the order tables list them.
const std::vector<std::string>& splitNames();
/// True for eth, hotel, univ, zara1, zara2.
bool isSplitName(const std::string& name);

/// Where the ETH/UCY data lives: `cli_value` if not empty, else $COVNAV_DATA, else
/// ../shared/data/eth_ucy relative to the repository root. Throws covnav::Error naming the
/// places it looked when the chosen directory does not exist.
std::string resolveDataRoot(const std::string& cli_value = "");
/// The same without throwing: empty when no data directory is found.
std::string findDataRoot(const std::string& cli_value = "");

/// The trajectory files of <root>/<split>/<part> (part: train, val or test), sorted by name.
/// Throws covnav::Error when the folder is missing or holds no .txt file.
std::vector<std::string> splitFiles(const std::string& root, const std::string& split,
                                    const std::string& part);

/// Reads every file of a split part and builds its windows.
std::vector<Window> loadSplitWindows(const std::string& root, const std::string& split,
                                     const std::string& part, const DatasetFormat& format = {},
                                     const WindowOptions& options = {});

/// Reads one file and builds its windows.
std::vector<Window> loadFileWindows(const std::string& path, const DatasetFormat& format = {},
                                    const WindowOptions& options = {});

}  // namespace covnav::prediction
