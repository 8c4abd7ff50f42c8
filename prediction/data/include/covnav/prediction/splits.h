#pragma once

#include <string>
#include <vector>

#include "covnav/prediction/dataset.h"
#include "covnav/prediction/folders.h"
#include "covnav/prediction/windows.h"

namespace covnav::prediction {

/// The five leave-one-scene-out splits of ETH/UCY, in the order tables list them.
const std::vector<std::string>& splitNames();
/// True for eth, hotel, univ, zara1, zara2.
bool isSplitName(const std::string& name);

/// The benchmark scene (a split name) a trajectory file of the ETH/UCY layout belongs to, by its
/// file stem: biwi_eth* -> eth, biwi_hotel* -> hotel, students001* and students003* -> univ,
/// crowds_zara01* -> zara1, crowds_zara02* -> zara2. "" for the two files no split tests on
/// (crowds_zara03*, uni_examples*: training data of every split); any other stem is a scene of
/// its own (returned unchanged).
std::string benchmarkSceneOf(const std::string& file_stem);

/// The trajectory files of <root>/<split>/<part> (part: train, val or test), sorted by name.
/// Throws covnav::Error when the folder is missing or holds no .txt file.
std::vector<std::string> splitFiles(const std::string& root, const std::string& split,
                                    const std::string& part);

/// Reads every file of a split part and builds its windows.
std::vector<Window> loadSplitWindows(const std::string& root, const std::string& split,
                                     const std::string& part, const DatasetFormat& format = {},
                                     const WindowOptions& options = {});

/// The windows a model of `model_set` is trained or validated on: loadSplitWindows of the split,
/// or for all5 those of all five splits' `part` (train or val) in splitNames() order.
std::vector<Window> trainingWindows(const std::string& root, const std::string& model_set,
                                    const std::string& part);

/// Reads one file and builds its windows.
std::vector<Window> loadFileWindows(const std::string& path, const DatasetFormat& format = {},
                                    const WindowOptions& options = {});

}  // namespace covnav::prediction
