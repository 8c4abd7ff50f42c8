#include "covnav/prediction/dataset.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "covnav/core/error.h"
#include "covnav/core/number_text.h"

namespace covnav::prediction {

std::string DatasetFormat::validate() const {
  if (frame_step <= 0) return "frame_step must be > 0, got " + std::to_string(frame_step);
  if (!(dt_s > 0.0) || !std::isfinite(dt_s)) return "dt_s must be > 0, got " + std::to_string(dt_s);
  return {};
}

namespace {

[[noreturn]] void fail(const std::string& name, std::size_t line, const std::string& what) {
  std::ostringstream os;
  os << name << ":" << line << ": " << what;
  throw Error(os.str());
}

/// A coordinate (core::parseFiniteNumber), at most kMaxCoordinateM from the origin.
double parseCoordinate(const std::string& tok, const std::string& name, std::size_t line,
                       const char* field) {
  double v = 0.0;
  if (const auto problem = core::parseFiniteNumber(tok, &v); !problem.empty()) {
    const std::string f = std::string("field '") + field + "' ";
    char* end = nullptr;
    const double loose = std::strtod(tok.c_str(), &end);  // only to tell nan/inf apart
    if (end == tok.c_str() + tok.size() && !std::isfinite(loose) &&
        tok.find_first_of("nN") != std::string::npos)
      fail(name, line, f + "is not finite: " + core::quoteToken(tok));
    if (problem.find("out of the range") != std::string::npos) fail(name, line, f + problem);
    fail(name, line, f + "is not a number: " + core::quoteToken(tok));
  }
  if (std::abs(v) > kMaxCoordinateM) {
    fail(name, line,
         std::string("field '") + field + "' " + core::quoteToken(tok) + " is beyond " +
             core::formatBound(kMaxCoordinateM) +
             " m from the origin (shift the coordinates; larger values lose precision)");
  }
  return v;
}

/// A frame or pedestrian id: an integer (`780` or `780.0`) in [lo, hi].
std::int64_t parseId(const std::string& tok, const std::string& name, std::size_t line,
                     const char* field, std::int64_t lo, std::int64_t hi,
                     const std::string& hint = "") {
  std::int64_t v = 0;
  if (const auto problem = core::parseInteger(tok, lo, hi, &v, true); !problem.empty()) {
    const std::string f = std::string("field '") + field + "' ";
    if (problem.find("out of range") != std::string::npos) fail(name, line, f + problem + hint);
    fail(name, line, f + "is not an integer id: " + core::quoteToken(tok));
  }
  return v;
}

/// One data row of a trajectory file.
struct TrajectoryRow {
  std::int64_t frame;
  double x, y;
};

/// The rows of a trajectory file read so far.
struct TrajectoryRows {
  std::map<int, std::vector<TrajectoryRow>> by_agent;
  std::map<std::pair<std::int64_t, int>, std::size_t> seen;  // (frame, id) -> line
  std::set<std::int64_t> frames;
  std::size_t rows = 0;
};

/// The whitespace-separated tokens of one line, a trailing '\r' dropped.
std::vector<std::string> lineTokens(std::string& line_text) {
  if (!line_text.empty() && line_text.back() == '\r') line_text.pop_back();
  std::istringstream ls(line_text);
  std::vector<std::string> toks;
  std::string tok;
  while (ls >> tok) toks.push_back(tok);
  return toks;
}

/// Checks one data row 'frame ped_id x y' (line `line` of `name`) and adds it to out.
void addRow(const std::vector<std::string>& toks, const std::string& name, std::size_t line,
            const DatasetFormat& format, std::int64_t max_frame, TrajectoryRows& out) {
  if (toks.size() != 4) {
    fail(name, line, "expected 4 fields 'frame ped_id x y', found " + std::to_string(toks.size()));
  }
  for (const auto& t : toks) {
    if (t.find('\0') != std::string::npos || t.find('\x7f') != std::string::npos)
      fail(name, line, "a control byte inside " + core::quoteToken(t) + " (not a text file?)");
  }
  const std::int64_t frame =
      parseId(toks[0], name, line, "frame", -max_frame, max_frame,
              " (its time would pass " + core::formatBound(kMaxTimeS) +
                  " s, where times lose precision; number the frames from 0)");
  const int id =
      static_cast<int>(parseId(toks[1], name, line, "ped_id", std::numeric_limits<int>::min(),
                               std::numeric_limits<int>::max()));
  const double x = parseCoordinate(toks[2], name, line, "x");
  const double y = parseCoordinate(toks[3], name, line, "y");
  if (frame % format.frame_step != 0) {
    fail(name, line,
         "frame id " + std::to_string(frame) + " is off the step grid (not a multiple of " +
             std::to_string(format.frame_step) + "); set the dataset's frame step");
  }
  const auto key = std::make_pair(frame, id);
  if (const auto it = out.seen.find(key); it != out.seen.end()) {
    fail(name, line,
         "duplicate row for frame " + toks[0] + ", ped_id " + toks[1] + " (first at line " +
             std::to_string(it->second) + ")");
  }
  out.seen.emplace(key, line);
  out.frames.insert(frame);
  out.by_agent[id].push_back({frame, x, y});
  ++out.rows;
}

/// The recorded scene of the rows read: one track per id, sorted by frame.
RecordedScene sceneOf(TrajectoryRows& rows, const std::string& name, const DatasetFormat& format) {
  RecordedScene rec;
  rec.path = name;
  rec.format = format;
  rec.frames.assign(rows.frames.begin(), rows.frames.end());
  rec.scene.name = name;
  rec.scene.dt_s = format.dt_s;
  for (auto& [id, agent_rows] : rows.by_agent) {
    std::sort(agent_rows.begin(), agent_rows.end(),
              [](const TrajectoryRow& a, const TrajectoryRow& b) { return a.frame < b.frame; });
    core::AgentTrack track;
    track.id = id;
    for (const auto& r : agent_rows) track.append(rec.timeOf(r.frame), Eigen::Vector2d(r.x, r.y));
    rec.scene.agents.push_back(std::move(track));
  }
  return rec;
}

}  // namespace

RecordedScene parseTrajectoryText(const std::string& text, const std::string& name,
                                  const DatasetFormat& format, std::size_t min_frames) {
  if (const auto problem = format.validate(); !problem.empty()) {
    throw Error(name + ": bad dataset format: " + problem);
  }
  TrajectoryRows rows;
  std::istringstream in(text);
  std::string line_text;
  std::size_t line = 0;
  // Frame ids whose times stay within kMaxTimeS, where doubles still resolve microseconds.
  const std::int64_t max_frame = static_cast<std::int64_t>(
      std::min(9e15, kMaxTimeS / format.dt_s * static_cast<double>(format.frame_step)));
  while (std::getline(in, line_text)) {
    ++line;
    const std::vector<std::string> toks = lineTokens(line_text);
    if (toks.empty() || toks[0][0] == '#') continue;
    addRow(toks, name, line, format, max_frame, rows);
  }
  if (rows.rows == 0) fail(name, line, "no data rows (empty file)");
  if (rows.frames.size() < min_frames) {
    fail(name, line,
         "only " + std::to_string(rows.frames.size()) + " distinct frames, need at least " +
             std::to_string(min_frames));
  }
  return sceneOf(rows, name, format);
}

RecordedScene readTrajectoryFile(const std::string& path, const DatasetFormat& format,
                                 std::size_t min_frames) {
  std::ifstream f(path);
  if (!f) throw Error(path + ": cannot open trajectory file");
  std::ostringstream ss;
  ss << f.rdbuf();
  return parseTrajectoryText(ss.str(), path, format, min_frames);
}

}  // namespace covnav::prediction
