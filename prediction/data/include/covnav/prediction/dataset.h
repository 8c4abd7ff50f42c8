#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "covnav/core/scene.h"

namespace covnav::prediction {

/// How frame ids of a trajectory file map to time. ETH/UCY: consecutive annotations are 10 ids
/// and 0.4 s apart.
struct DatasetFormat {
  std::int64_t frame_step = 10;  ///< ids between consecutive annotated frames
  double dt_s = 0.4;             ///< seconds between consecutive annotated frames
  std::string validate() const;  ///< empty when valid, else what is wrong
};

/// The largest |x| or |y| a trajectory file may hold, in m: beyond it squared distances lose the
/// precision the models need.
inline constexpr double kMaxCoordinateM = 1e6;
/// The largest |time| a frame id may stand for, in s (about 31 years): beyond it a double no
/// longer resolves the microseconds that the resampling's interpolation relies on.
inline constexpr double kMaxTimeS = 1e9;

/// One trajectory file as read: the scene (times t = frame / frame_step * dt_s) plus the sorted
/// list of annotated frame ids, which says where the recording has gaps.
struct RecordedScene {
  core::Scene scene;
  std::vector<std::int64_t> frames;  ///< sorted, unique frame ids that have at least one row
  DatasetFormat format;
  std::string path;
  /// Time in seconds of a frame id.
  double timeOf(std::int64_t frame) const {
    return static_cast<double>(frame) / static_cast<double>(format.frame_step) * format.dt_s;
  }
};

/// Reads a file of `frame ped_id x y` rows (tab or space separated; ids as integers or floats
/// such as `780.0`). Blank lines and lines starting with '#' are skipped.
/// Throws covnav::Error with file:line for: a wrong field count, a non-numeric field, NaN/inf,
/// a non-integral id, a frame id off the grid of frame_step or beyond kMaxTimeS, a coordinate
/// beyond kMaxCoordinateM, a control byte (NUL) inside a field, a duplicate (frame, id) row, an
/// empty file, or fewer than min_frames distinct frames.
RecordedScene readTrajectoryFile(const std::string& path, const DatasetFormat& format = {},
                                 std::size_t min_frames = 2);

/// The same, from text already in memory; `name` stands for the file in error messages.
RecordedScene parseTrajectoryText(const std::string& text, const std::string& name,
                                  const DatasetFormat& format = {}, std::size_t min_frames = 2);

}  // namespace covnav::prediction
