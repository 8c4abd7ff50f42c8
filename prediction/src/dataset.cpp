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

double parseField(const std::string& tok, const std::string& name, std::size_t line,
                  const char* field) {
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(tok.c_str(), &end);
  if (end == tok.c_str() || *end != '\0' || errno == ERANGE) {
    fail(name, line, std::string("field '") + field + "' is not a number: '" + tok + "'");
  }
  if (!std::isfinite(v)) {
    fail(name, line, std::string("field '") + field + "' is not finite: '" + tok + "'");
  }
  return v;
}

std::int64_t toInteger(double v, const std::string& name, std::size_t line, const char* field,
                       const std::string& tok) {
  const double r = std::round(v);
  if (std::abs(v - r) > 1e-6 || std::abs(r) > 9e15) {
    fail(name, line, std::string("field '") + field + "' is not an integer id: '" + tok + "'");
  }
  return static_cast<std::int64_t>(r);
}

}  // namespace

RecordedScene parseTrajectoryText(const std::string& text, const std::string& name,
                                  const DatasetFormat& format, std::size_t min_frames) {
  if (const auto problem = format.validate(); !problem.empty()) {
    throw Error(name + ": bad dataset format: " + problem);
  }
  struct Row {
    std::int64_t frame;
    double x, y;
  };
  std::map<int, std::vector<Row>> by_agent;
  std::map<std::pair<std::int64_t, int>, std::size_t> seen;  // (frame, id) -> line
  std::set<std::int64_t> frames;
  std::istringstream in(text);
  std::string line_text;
  std::size_t line = 0;
  std::size_t rows = 0;
  while (std::getline(in, line_text)) {
    ++line;
    if (!line_text.empty() && line_text.back() == '\r') line_text.pop_back();
    std::istringstream ls(line_text);
    std::vector<std::string> toks;
    std::string tok;
    while (ls >> tok) toks.push_back(tok);
    if (toks.empty() || toks[0][0] == '#') continue;
    if (toks.size() != 4) {
      fail(name, line,
           "expected 4 fields 'frame ped_id x y', found " + std::to_string(toks.size()));
    }
    const double fv = parseField(toks[0], name, line, "frame");
    const double iv = parseField(toks[1], name, line, "ped_id");
    const double x = parseField(toks[2], name, line, "x");
    const double y = parseField(toks[3], name, line, "y");
    const std::int64_t frame = toInteger(fv, name, line, "frame", toks[0]);
    const std::int64_t id64 = toInteger(iv, name, line, "ped_id", toks[1]);
    if (id64 < std::numeric_limits<int>::min() || id64 > std::numeric_limits<int>::max()) {
      fail(name, line, "ped_id out of range: '" + toks[1] + "'");
    }
    const int id = static_cast<int>(id64);
    if (frame % format.frame_step != 0) {
      fail(name, line,
           "frame id " + toks[0] + " is off the step grid (not a multiple of " +
               std::to_string(format.frame_step) + "); set the dataset's frame step");
    }
    const auto key = std::make_pair(frame, id);
    if (const auto it = seen.find(key); it != seen.end()) {
      fail(name, line,
           "duplicate row for frame " + toks[0] + ", ped_id " + toks[1] + " (first at line " +
               std::to_string(it->second) + ")");
    }
    seen.emplace(key, line);
    frames.insert(frame);
    by_agent[id].push_back({frame, x, y});
    ++rows;
  }
  if (rows == 0) fail(name, line, "no data rows (empty file)");
  if (frames.size() < min_frames) {
    fail(name, line,
         "only " + std::to_string(frames.size()) + " distinct frames, need at least " +
             std::to_string(min_frames));
  }
  RecordedScene rec;
  rec.path = name;
  rec.format = format;
  rec.frames.assign(frames.begin(), frames.end());
  rec.scene.name = name;
  rec.scene.dt_s = format.dt_s;
  for (auto& [id, agent_rows] : by_agent) {
    std::sort(agent_rows.begin(), agent_rows.end(),
              [](const Row& a, const Row& b) { return a.frame < b.frame; });
    core::AgentTrack track;
    track.id = id;
    for (const auto& r : agent_rows) track.append(rec.timeOf(r.frame), Eigen::Vector2d(r.x, r.y));
    rec.scene.agents.push_back(std::move(track));
  }
  return rec;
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
