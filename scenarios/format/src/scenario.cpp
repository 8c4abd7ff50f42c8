#include "covnav/scenarios/scenario.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <variant>

#include "covnav/collision/static_world.h"
#include "covnav/core/error.h"
#include "covnav/core/number_text.h"
#include "covnav/planner/planning_world.h"

namespace covnav::scenarios {

namespace fs = std::filesystem;

namespace {

constexpr int kVersion = 1;
constexpr std::size_t kMaxFileBytes = 16u << 20;
// Costs that grow with the input, bounded before any work (docs/scenarios.md, "Limits"): the
// collision checks of a polygon grow with its vertices squared, the static world with the
// obstacles, the synthetic crowd's simulation with its pedestrians over its duration.
constexpr std::size_t kMaxPolygonVertices = 1000;
constexpr std::size_t kMaxPolygonVerticesInAll = 100000;
constexpr std::size_t kMaxObstacles = 100000;
// The distance field asks each node's nearest polygon for its exact distance, through every
// convex part of it: measured about 1e-10 s x nodes x vertices^2 (a 1,000-vertex star: 2.5 s on
// a 14 m map, 165 s for 100 of them). The field's nodes times the polygons' squared vertex counts
// stay below this, about 10 s before the first plan.
constexpr double kMaxPolygonFieldWork = 1e11;
constexpr int kMaxSyntheticPedestrians = 200;
constexpr double kMaxPedestrianSeconds = 200.0 * 600.0;
constexpr double kMaxCoordinateM = 1e6;
constexpr double kMaxTimeS = 1e9;  // as the ETH/UCY reader: doubles still resolve microseconds

std::string num(double x) {
  std::ostringstream os;
  os.precision(10);
  os << x;
  return os.str();
}

/// Where a node sits, for messages: "file:line: key".
struct Ctx {
  std::string file;
  std::string key;
  int line = 0;
};

[[noreturn]] void fail(const Ctx& c, const std::string& what) {
  std::ostringstream os;
  os << c.file << ":" << c.line << ": " << (c.key.empty() ? "" : "'" + c.key + "': ") << what;
  throw Error(os.str());
}

/// The keys of a scenario's `tracker` mapping and the fields they set (reader and writer).
const std::pair<const char*, double TrackerOptions::*> kTrackerKeys[] = {
    {"noise", &TrackerOptions::noise_m},         {"dropout", &TrackerOptions::dropout},
    {"latency_ms", &TrackerOptions::latency_ms}, {"range", &TrackerOptions::range_m},
    {"ghosts", &TrackerOptions::ghosts_per_s},   {"inflate", &TrackerOptions::inflate_m}};

Ctx at(const Ctx& parent, const YAML::Node& node, const std::string& key) {
  Ctx c{parent.file, parent.key.empty() ? key : parent.key + "." + key, parent.line};
  if (node.IsDefined() && node.Mark().line >= 0) c.line = node.Mark().line + 1;
  return c;
}

void checkKeys(const Ctx& c, const YAML::Node& map, const std::set<std::string>& allowed) {
  if (!map.IsMap()) fail(c, "expected a mapping");
  for (const auto& kv : map) {
    const std::string k = kv.first.Scalar();
    if (!allowed.count(k)) {
      std::string known;
      for (const auto& a : allowed) known += (known.empty() ? "" : ", ") + a;
      Ctx kc = at(c, kv.first, k);
      fail(kc, "unknown key (known here: " + known + ")");
    }
  }
}

YAML::Node required(const Ctx& c, const YAML::Node& map, const std::string& key) {
  const YAML::Node n = map[key];
  if (!n.IsDefined() || n.IsNull()) fail(at(c, map, key), "missing required key");
  return n;
}

double number(const Ctx& c, const YAML::Node& n) {
  if (!n.IsScalar()) fail(c, "expected a number");
  double v = 0.0;
  if (const auto problem = core::parseFiniteNumber(n.Scalar(), &v); !problem.empty())
    fail(c, "expected a finite number: " + problem);
  return v;
}

double numberOr(const Ctx& c, const YAML::Node& map, const std::string& key, double fallback) {
  const YAML::Node n = map[key];
  if (!n.IsDefined() || n.IsNull()) return fallback;
  return number(at(c, n, key), n);
}

std::int64_t integer(const Ctx& c, const YAML::Node& n, std::int64_t lo, std::int64_t hi) {
  if (!n.IsScalar()) fail(c, "expected an integer");
  std::int64_t v = 0;
  if (const auto problem = core::parseInteger(n.Scalar(), lo, hi, &v, true); !problem.empty())
    fail(c, "expected an integer: " + problem);
  return v;
}

std::string text(const Ctx& c, const YAML::Node& n) {
  if (!n.IsScalar()) fail(c, "expected a string");
  return n.Scalar();
}

bool boolean(const Ctx& c, const YAML::Node& n) {
  const std::string s = text(c, n);
  if (s == "true" || s == "yes" || s == "on") return true;
  if (s == "false" || s == "no" || s == "off") return false;
  fail(c, "expected true or false, got '" + s.substr(0, 40) + "'");
}

Eigen::Vector2d point(const Ctx& c, const YAML::Node& n) {
  if (!n.IsSequence() || n.size() != 2) fail(c, "expected a point [x, y]");
  return {number(c, n[0]), number(c, n[1])};
}

core::Obstacle obstacle(const Ctx& c, const YAML::Node& n) {
  if (!n.IsMap() || n.size() != 1)
    fail(c, "an obstacle is one of {circle: ...}, {box: ...}, {polygon: ...}, {segment: ...}");
  const std::string type = n.begin()->first.Scalar();
  const YAML::Node body = n.begin()->second;
  const Ctx bc = at(c, body, type);
  core::Obstacle out;
  if (type == "circle") {
    checkKeys(bc, body, {"center", "radius"});
    core::CircleObstacle o;
    o.center_m = point(at(bc, body["center"], "center"), required(bc, body, "center"));
    o.radius_m = number(at(bc, body["radius"], "radius"), required(bc, body, "radius"));
    out = o;
  } else if (type == "box") {
    checkKeys(bc, body, {"center", "half_extents", "yaw"});
    core::BoxObstacle o;
    o.center_m = point(at(bc, body["center"], "center"), required(bc, body, "center"));
    o.half_extents_m =
        point(at(bc, body["half_extents"], "half_extents"), required(bc, body, "half_extents"));
    o.yaw_rad = numberOr(bc, body, "yaw", 0.0);
    out = o;
  } else if (type == "polygon") {
    checkKeys(bc, body, {"vertices"});
    core::PolygonObstacle o;
    const YAML::Node v = required(bc, body, "vertices");
    const Ctx vc = at(bc, v, "vertices");
    if (!v.IsSequence()) fail(vc, "expected a list of points");
    if (v.size() > kMaxPolygonVertices)
      fail(vc, "a polygon of " + std::to_string(v.size()) + " vertices (at most " +
                   std::to_string(kMaxPolygonVertices) +
                   "); split it into smaller polygons or simplify its outline");
    for (const auto& p : v) o.vertices_m.push_back(point(vc, p));
    out = o;
  } else if (type == "segment") {
    checkKeys(bc, body, {"a", "b", "thickness"});
    core::SegmentObstacle o;
    o.a_m = point(at(bc, body["a"], "a"), required(bc, body, "a"));
    o.b_m = point(at(bc, body["b"], "b"), required(bc, body, "b"));
    o.thickness_m = numberOr(bc, body, "thickness", 0.0);
    out = o;
  } else {
    fail(bc, "unknown obstacle type (known: circle, box, polygon, segment)");
  }
  const std::string problem = core::validateObstacle(out);
  if (!problem.empty()) fail(bc, problem);
  return out;
}

std::string readFileLimited(const std::string& path, const std::string& what) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw Error(what + " " + path + ": not a readable file");
  const auto size = fs::file_size(path, ec);
  if (ec || size > kMaxFileBytes) throw Error(what + " " + path + ": larger than 16 MiB");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(what + " " + path + ": cannot be opened");
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

/// Every mapping in the document, aliases visited once: a key given twice is an error naming
/// the second occurrence (which value yaml-cpp would use is not the user's to guess).
void checkNoDuplicateKeys(const std::string& file, const YAML::Node& doc) {
  std::vector<std::pair<YAML::Node, std::string>> todo = {{doc, ""}};
  std::set<int> seen;  // positions of the collections already checked (an alias repeats one)
  while (!todo.empty()) {
    const auto [node, path] = todo.back();
    todo.pop_back();
    if (!node.IsMap() && !node.IsSequence()) continue;
    if (node.Mark().pos >= 0 && !seen.insert(node.Mark().pos).second) continue;
    if (node.IsSequence()) {
      std::size_t i = 0;
      for (const auto& item : node) todo.push_back({item, path + ".[" + std::to_string(i++) + "]"});
      continue;
    }
    std::map<std::string, int> lines;
    for (const auto& kv : node) {
      const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : "?";
      const int line = kv.first.Mark().line + 1;
      const std::string full = path.empty() ? key : path + "." + key;
      if (const auto it = lines.find(key); it != lines.end())
        fail(Ctx{file, full, line}, "duplicated key (first given on line " +
                                        std::to_string(it->second) + "); give each key once");
      lines[key] = line;
      todo.push_back({kv.second, full});
    }
  }
}

/// The axis-aligned box an obstacle covers.
void obstacleBox(const core::Obstacle& o, Eigen::Vector2d* lo, Eigen::Vector2d* hi) {
  if (const auto* c = std::get_if<core::CircleObstacle>(&o)) {
    *lo = c->center_m.array() - c->radius_m;
    *hi = c->center_m.array() + c->radius_m;
  } else if (const auto* b = std::get_if<core::BoxObstacle>(&o)) {
    const double cs = std::abs(std::cos(b->yaw_rad)), sn = std::abs(std::sin(b->yaw_rad));
    const Eigen::Vector2d r(cs * b->half_extents_m.x() + sn * b->half_extents_m.y(),
                            sn * b->half_extents_m.x() + cs * b->half_extents_m.y());
    *lo = b->center_m - r;
    *hi = b->center_m + r;
  } else if (const auto* g = std::get_if<core::PolygonObstacle>(&o)) {
    *lo = *hi = g->vertices_m.front();
    for (const auto& v : g->vertices_m) {
      *lo = lo->cwiseMin(v);
      *hi = hi->cwiseMax(v);
    }
  } else {
    const auto& sg = std::get<core::SegmentObstacle>(o);
    *lo = sg.a_m.cwiseMin(sg.b_m).array() - 0.5 * sg.thickness_m;
    *hi = sg.a_m.cwiseMax(sg.b_m).array() + 0.5 * sg.thickness_m;
  }
}

/// Empty when the obstacle lies within the map bounds widened by the map's own size on each
/// side (an obstacle further out cannot be met, and huge extents break the collision library's
/// tree), else what to do.
std::string obstacleReachProblem(const core::Obstacle& o, const Eigen::Vector2d& map_lo,
                                 const Eigen::Vector2d& map_hi) {
  Eigen::Vector2d lo, hi;
  obstacleBox(o, &lo, &hi);
  const Eigen::Vector2d size = map_hi - map_lo;
  const Eigen::Vector2d reach_lo = map_lo - size, reach_hi = map_hi + size;
  if (lo.allFinite() && hi.allFinite() && (lo.array() >= reach_lo.array()).all() &&
      (hi.array() <= reach_hi.array()).all())
    return {};
  std::ostringstream os;
  os.precision(6);
  os << "the obstacle spans [" << lo.x() << ", " << hi.x() << "] x [" << lo.y() << ", " << hi.y()
     << "] m, beyond the map bounds by more than the map's own size (allowed: [" << reach_lo.x()
     << ", " << reach_hi.x() << "] x [" << reach_lo.y() << ", " << reach_hi.y()
     << "] m); clip it to the map";
  return os.str();
}

}  // namespace

double recordedStepSeconds(const std::string& file) {
  return fs::path(file).filename().string() == "biwi_eth.txt" ? 0.4 * 10.0 / 6.0 : 0.4;
}

namespace {

/// The fields of an occupancy grid's YAML file (map_server format).
struct GridFile {
  std::string image;  ///< relative to the YAML file's folder
  double resolution_m = 0.0;
  double origin_x_m = 0.0, origin_y_m = 0.0;
  bool negate = false;
  double occupied_thresh = 0.65, free_thresh = 0.65;
};

/// Reads and checks an occupancy grid's YAML file; every error names yaml_path:line.
GridFile readGridFile(const std::string& yaml_path) {
  const std::string yaml_text = readFileLimited(yaml_path, "occupancy grid");
  YAML::Node doc;
  try {
    doc = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw Error(yaml_path + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  const Ctx c{yaml_path, "", 1};
  if (!doc.IsMap()) fail(c, "an occupancy grid file is a YAML mapping (map_server format)");
  checkNoDuplicateKeys(yaml_path, doc);
  checkKeys(c, doc,
            {"image", "resolution", "origin", "negate", "occupied_thresh", "free_thresh", "mode"});
  // map_server's modes: trinary (its default) is read; scale and raw grade the cells into costs,
  // which covnav's obstacles cannot hold.
  if (doc["mode"].IsDefined()) {
    const Ctx mc = at(c, doc["mode"], "mode");
    const std::string mode = text(mc, doc["mode"]);
    if (mode == "scale" || mode == "raw")
      fail(mc, "mode '" + mode +
                   "' is not supported (covnav reads occupied and free cells only): use trinary");
    if (mode != "trinary")
      fail(mc, "unknown mode '" + mode.substr(0, 40) + "' (map_server knows trinary, scale, raw)");
  }
  GridFile g;
  g.image = text(at(c, doc["image"], "image"), required(c, doc, "image"));
  g.resolution_m = number(at(c, doc["resolution"], "resolution"), required(c, doc, "resolution"));
  if (!(g.resolution_m > 0.0) || g.resolution_m > 100.0)
    fail(at(c, doc["resolution"], "resolution"), "must be in (0, 100] m");
  const YAML::Node origin = required(c, doc, "origin");
  const Ctx oc = at(c, origin, "origin");
  if (!origin.IsSequence() || origin.size() != 3) fail(oc, "expected [x, y, yaw]");
  g.origin_x_m = number(oc, origin[0]);
  g.origin_y_m = number(oc, origin[1]);
  if (number(oc, origin[2]) != 0.0) fail(oc, "a rotated map origin (yaw != 0) is not supported");
  g.negate = doc["negate"].IsDefined()
                 ? integer(at(c, doc["negate"], "negate"), doc["negate"], 0, 1) == 1
                 : false;
  g.occupied_thresh = numberOr(c, doc, "occupied_thresh", 0.65);
  if (!(g.occupied_thresh > 0.0 && g.occupied_thresh <= 1.0))
    fail(at(c, doc["occupied_thresh"], "occupied_thresh"), "must be in (0, 1]");
  // map_server's trinary meaning: occupied above occupied_thresh, free below free_thresh,
  // unknown in between; covnav treats an unknown cell as an obstacle (it does not plan through
  // space its map does not know). Without free_thresh every cell that is not occupied is free.
  g.free_thresh = numberOr(c, doc, "free_thresh", g.occupied_thresh);
  if (!(g.free_thresh >= 0.0 && g.free_thresh <= g.occupied_thresh))
    fail(at(c, doc["free_thresh"], "free_thresh"), "must be in [0, occupied_thresh]");
  return g;
}

/// A grey image, row by row from the top.
struct PgmImage {
  long width = 0, height = 0, maxval = 0;
  std::vector<int> pixels;  ///< width * height values in [0, maxval]
};

/// Reads a PGM image (P5 binary or P2 plain); every error names the file.
PgmImage readPgm(const std::string& path) {
  const std::string pgm = readFileLimited(path, "occupancy grid image");
  // PGM header: magic, width, height, maxval, with comments.
  std::size_t pos = 0;
  auto token = [&]() {
    while (pos < pgm.size()) {
      if (std::isspace(static_cast<unsigned char>(pgm[pos]))) {
        ++pos;
      } else if (pgm[pos] == '#') {
        while (pos < pgm.size() && pgm[pos] != '\n') ++pos;
      } else {
        break;
      }
    }
    std::string t;
    while (pos < pgm.size() && !std::isspace(static_cast<unsigned char>(pgm[pos]))) t += pgm[pos++];
    return t;
  };
  const std::string magic = token();
  if (magic != "P5" && magic != "P2") throw Error(path + ": not a PGM image (P5 or P2)");
  auto header_int = [&](const char* what, long lo, long hi) {
    const std::string t = token();
    std::int64_t v = 0;
    if (const auto problem = core::parseInteger(t, lo, hi, &v); !problem.empty())
      throw Error(path + ": bad PGM " + what + ": " + problem);
    return static_cast<long>(v);
  };
  PgmImage img;
  img.width = header_int("width", 1, 20000);
  img.height = header_int("height", 1, 20000);
  img.maxval = header_int("maxval", 1, 255);
  if (img.width * img.height > 25000000L) throw Error(path + ": more than 25 million cells");
  img.pixels.resize(static_cast<std::size_t>(img.width * img.height));
  if (magic == "P5") {
    ++pos;  // the single whitespace after maxval
    if (pgm.size() < pos + img.pixels.size()) throw Error(path + ": truncated PGM data");
    for (std::size_t i = 0; i < img.pixels.size(); ++i)
      img.pixels[i] = static_cast<unsigned char>(pgm[pos + i]);
  } else {
    for (auto& p : img.pixels) p = static_cast<int>(header_int("pixel", 0, img.maxval));
  }
  return img;
}

/// One box obstacle per run of cells in an image row that are not free (occupied, or unknown),
/// placed by the grid's origin and resolution; throws past kMaxObstacles (naming yaml_path).
std::vector<core::Obstacle> occupiedRunBoxes(const GridFile& g, const PgmImage& img,
                                             const std::string& yaml_path) {
  const long w = img.width, h = img.height;
  const double res = g.resolution_m;
  std::vector<core::Obstacle> out;
  for (long j = 0; j < h; ++j) {
    long run_start = -1;
    for (long i = 0; i <= w; ++i) {
      bool occupied = false;
      if (i < w) {
        const double v =
            static_cast<double>(img.pixels[static_cast<std::size_t>(j * w + i)]) / img.maxval;
        const double occ = g.negate ? v : 1.0 - v;
        // Not free: occupied or (with free_thresh below occupied_thresh) unknown.
        occupied =
            g.free_thresh == g.occupied_thresh ? occ > g.occupied_thresh : !(occ < g.free_thresh);
      }
      if (occupied && run_start < 0) run_start = i;
      if (!occupied && run_start >= 0) {
        // Image row j is counted from the top; the origin is the lower-left pixel's corner.
        const double y = g.origin_y_m + (static_cast<double>(h - 1 - j) + 0.5) * res;
        const double x0 = g.origin_x_m + run_start * res, x1 = g.origin_x_m + i * res;
        core::BoxObstacle b;
        b.center_m = {0.5 * (x0 + x1), y};
        b.half_extents_m = {0.5 * (x1 - x0), 0.5 * res};
        out.push_back(b);
        if (out.size() > kMaxObstacles)
          throw Error(yaml_path + ": more than " + std::to_string(kMaxObstacles) +
                      " runs of occupied cells (each one box obstacle); use a coarser resolution");
        run_start = -1;
      }
    }
  }
  return out;
}

}  // namespace

std::vector<core::Obstacle> loadOccupancyGrid(const std::string& yaml_path) {
  const GridFile grid = readGridFile(yaml_path);
  const fs::path image_path = fs::path(yaml_path).parent_path() / grid.image;
  return occupiedRunBoxes(grid, readPgm(image_path.string()), yaml_path);
}

namespace {

/// One scenario file being read: each step reads one part of the document into `s`, in the order
/// the errors are reported (the map before the robot, the robot before the episodes, ...).
class ScenarioReader {
 public:
  ScenarioReader(const YAML::Node& doc, const std::string& name, const std::string& base_dir,
                 const std::vector<std::string>& known_predictors)
      : doc_(doc), root_{name, "", 1}, base_dir_(base_dir), known_predictors_(known_predictors) {}

  Scenario read() {
    readHeader();
    readMap();
    world_ = std::make_unique<collision::StaticWorld>(s_.obstacles);
    readRobot();
    readEpisodes();
    readPromise();
    readTracker();
    readController();
    readPredictor();
    readPlanner();
    readCrowd();
    return std::move(s_);
  }

 private:
  const YAML::Node& doc_;
  const Ctx root_;
  const std::string& base_dir_;
  const std::vector<std::string>& known_predictors_;
  Scenario s_;
  std::unique_ptr<collision::StaticWorld> world_;  // the map's obstacles, once read
  std::vector<Ctx> time_ctx_;                      // where each episode's start time is written

  void readHeader() {
    if (!doc_.IsMap()) fail(root_, "a scenario file is a YAML mapping");
    checkNoDuplicateKeys(root_.file, doc_);
    checkKeys(root_, doc_,
              {"covnav_scenario", "name", "map", "robot", "start", "goal", "episodes", "delta",
               "risk_budget", "budget_pace", "budget_plan_delta", "controller", "tracker",
               "predictor", "planner", "crowd"});
    s_.path = root_.file;
    const YAML::Node v = required(root_, doc_, "covnav_scenario");
    const Ctx vc = at(root_, v, "covnav_scenario");
    if (integer(vc, v, 0, 1000) != kVersion)
      fail(vc, "unsupported scenario version (this covnav reads version 1)");
    s_.name = text(at(root_, doc_["name"], "name"), required(root_, doc_, "name"));
  }

  void readMap() {
    const YAML::Node map = required(root_, doc_, "map");
    const Ctx mc = at(root_, map, "map");
    checkKeys(mc, map, {"bounds", "obstacles", "occupancy_grid"});
    readBounds(mc, map);
    if (map["obstacles"].IsDefined()) readObstacles(mc, map["obstacles"]);
    if (map["occupancy_grid"].IsDefined()) readOccupancyGrid(mc, map["occupancy_grid"]);
  }

  void readBounds(const Ctx& mc, const YAML::Node& map) {
    const YAML::Node b = required(mc, map, "bounds");
    const Ctx bc = at(mc, b, "bounds");
    checkKeys(bc, b, {"min", "max"});
    s_.lo_m = point(at(bc, b["min"], "min"), required(bc, b, "min"));
    s_.hi_m = point(at(bc, b["max"], "max"), required(bc, b, "max"));
    if (!(s_.hi_m.x() > s_.lo_m.x()) || !(s_.hi_m.y() > s_.lo_m.y()))
      fail(bc, "max must exceed min on both axes");
    if (s_.lo_m.cwiseAbs().maxCoeff() > kMaxCoordinateM ||
        s_.hi_m.cwiseAbs().maxCoeff() > kMaxCoordinateM)
      fail(bc, "a corner lies more than 1e6 m from the origin; give the map in local metres");
    if (const std::string problem = planner::PlanningWorld::boundsProblem(s_.lo_m, s_.hi_m);
        !problem.empty())
      fail(bc, problem);
  }

  void readObstacles(const Ctx& mc, const YAML::Node& obs) {
    std::size_t polygon_vertices = 0;
    double polygon_work = 0.0;  // the field's nodes x the sum of the polygons' vertices squared
    const double field_nodes = planner::PlanningWorld::fieldNodes(s_.lo_m, s_.hi_m);
    const Ctx oc = at(mc, obs, "obstacles");
    if (!obs.IsSequence()) fail(oc, "expected a list of obstacles");
    if (obs.size() > kMaxObstacles)
      fail(oc, "more than " + std::to_string(kMaxObstacles) + " obstacles");
    for (std::size_t i = 0; i < obs.size(); ++i) {
      const Ctx ic = at(oc, obs[i], "[" + std::to_string(i) + "]");
      const core::Obstacle o = obstacle(ic, obs[i]);
      if (const auto* g = std::get_if<core::PolygonObstacle>(&o)) {
        polygon_vertices += g->vertices_m.size();
        if (polygon_vertices > kMaxPolygonVerticesInAll)
          fail(ic, "the polygons have more than " + std::to_string(kMaxPolygonVerticesInAll) +
                       " vertices in all; simplify their outlines");
        const double n = static_cast<double>(g->vertices_m.size());
        polygon_work += field_nodes * n * n;
        if (polygon_work > kMaxPolygonFieldWork) {
          std::ostringstream os;
          os.precision(3);
          os << "the polygons' outlines cost too much on this map: its " << field_nodes
             << " distance-field nodes times the sum of their vertex counts squared pass "
             << kMaxPolygonFieldWork
             << " (about 10 s before the first plan); simplify the outlines (fewer vertices) or "
                "make the map smaller";
          fail(at(ic, obs[i].begin()->second, "polygon"), os.str());
        }
      }
      if (const std::string problem = obstacleReachProblem(o, s_.lo_m, s_.hi_m); !problem.empty())
        fail(at(ic, obs[i].begin()->second, obs[i].begin()->first.Scalar()), problem);
      s_.obstacles.push_back(o);
    }
  }

  void readOccupancyGrid(const Ctx& mc, const YAML::Node& node) {
    const Ctx gc = at(mc, node, "occupancy_grid");
    const std::string grid = text(gc, node);
    const fs::path p = fs::path(grid).is_absolute() ? fs::path(grid) : fs::path(base_dir_) / grid;
    std::vector<core::Obstacle> cells;
    try {
      cells = loadOccupancyGrid(p.string());
    } catch (const Error& e) {
      fail(gc, e.what());
    }
    if (s_.obstacles.size() + cells.size() > kMaxObstacles)
      fail(gc, "the grid's " + std::to_string(cells.size()) + " boxes and the " +
                   std::to_string(s_.obstacles.size()) + " listed obstacles are more than " +
                   std::to_string(kMaxObstacles) + " obstacles");
    for (auto& o : cells) {
      if (const std::string problem = obstacleReachProblem(o, s_.lo_m, s_.hi_m); !problem.empty())
        fail(gc, "a cell of the grid: " + problem + " (check its origin and resolution)");
      s_.obstacles.push_back(std::move(o));
    }
  }

  void readRobot() {
    if (!doc_["robot"].IsDefined()) return;
    const YAML::Node r = doc_["robot"];
    const Ctx rc = at(root_, r, "robot");
    checkKeys(rc, r, {"model", "radius", "max_speed", "max_accel", "max_yaw_rate"});
    if (r["model"].IsDefined()) {
      try {
        s_.robot.kind = planner::parseRobotKind(text(at(rc, r["model"], "model"), r["model"]));
      } catch (const Error& e) {
        fail(at(rc, r["model"], "model"), e.what());
      }
    }
    s_.robot.radius_m = numberOr(rc, r, "radius", s_.robot.radius_m);
    s_.robot.max_speed_mps = numberOr(rc, r, "max_speed", s_.robot.max_speed_mps);
    s_.robot.max_accel_mps2 = numberOr(rc, r, "max_accel", s_.robot.max_accel_mps2);
    s_.robot.max_yaw_rate_rps = numberOr(rc, r, "max_yaw_rate", s_.robot.max_yaw_rate_rps);
    const std::string problem = s_.robot.validate();
    if (!problem.empty()) fail(rc, problem);
  }

  void checkFree(const Ctx& c, const Eigen::Vector2d& p, const char* what) const {
    if (p.x() < s_.lo_m.x() || p.x() > s_.hi_m.x() || p.y() < s_.lo_m.y() || p.y() > s_.hi_m.y())
      fail(c, std::string(what) + " lies outside the map bounds");
    if (world_->inCollision(p, s_.robot.radius_m))
      fail(c, std::string(what) + " lies inside a static obstacle (with the robot radius)");
  }

  // A drive has somewhere to go: the goal lies beyond the goal tolerance of the start.
  void checkDrive(const Ctx& c, const Episode& e) const {
    if ((e.goal_m - e.start_m).norm() <= s_.goal_tolerance_m)
      fail(c, "the goal lies within the goal tolerance (" + num(s_.goal_tolerance_m) +
                  " m) of the start: there is nothing to drive; move one of them");
  }

  // Times on the crowd's clock, checked against the crowd in readCrowd(); here only the range.
  static void checkTime(const Ctx& c, const Episode& e) {
    if (!(e.start_time_s >= 0.0 && e.start_time_s <= kMaxTimeS))
      fail(c,
           "a start time must be in [0, 1e9] s on the crowd's clock, got " + num(e.start_time_s));
  }

  // The episode's start time, written at `c`: checked and remembered for readCrowd().
  void addEpisode(Episode e, const Ctx& c) {
    time_ctx_.push_back(c);
    checkTime(c, e);
    e.line = c.line;
    s_.episodes.push_back(e);
  }

  void readEpisodes() {
    const bool has_start = doc_["start"].IsDefined(), has_goal = doc_["goal"].IsDefined();
    if (has_start != has_goal) fail(root_, "'start' and 'goal' come together");
    if (has_goal) readSingleEpisode();
    if (doc_["episodes"].IsDefined()) readEpisodeList(doc_["episodes"]);
    if (s_.episodes.empty()) fail(root_, "needs 'start' and 'goal', or a list 'episodes'");
  }

  void readSingleEpisode() {
    const YAML::Node g = doc_["goal"];
    const Ctx gc = at(root_, g, "goal");
    checkKeys(gc, g, {"position", "tolerance"});
    s_.goal_tolerance_m = numberOr(gc, g, "tolerance", s_.goal_tolerance_m);
    if (!(s_.goal_tolerance_m > 0.0 && s_.goal_tolerance_m <= 100.0))
      fail(at(gc, g["tolerance"], "tolerance"), "must be in (0, 100] m");
    const YAML::Node st = doc_["start"];
    const Ctx sc = at(root_, st, "start");
    checkKeys(sc, st, {"position", "heading", "speed", "time"});
    Episode e;
    e.start_m = point(at(sc, st["position"], "position"), required(sc, st, "position"));
    e.goal_m = point(at(gc, g["position"], "position"), required(gc, g, "position"));
    e.heading_rad = numberOr(
        sc, st, "heading", std::atan2(e.goal_m.y() - e.start_m.y(), e.goal_m.x() - e.start_m.x()));
    s_.initial_speed_mps = numberOr(sc, st, "speed", 0.0);
    if (!(s_.initial_speed_mps >= 0.0 && s_.initial_speed_mps <= s_.robot.max_speed_mps))
      fail(at(sc, st["speed"], "speed"), "must be in [0, robot max_speed]");
    e.start_time_s = numberOr(sc, st, "time", 0.0);
    checkFree(at(sc, st["position"], "position"), e.start_m, "the start");
    checkFree(at(gc, g["position"], "position"), e.goal_m, "the goal");
    checkDrive(at(gc, g["position"], "position"), e);
    addEpisode(e, at(sc, st["time"], "time"));
  }

  void readEpisodeList(const YAML::Node& list) {
    const Ctx lc = at(root_, list, "episodes");
    if (!list.IsSequence() || list.size() == 0) fail(lc, "expected a non-empty list of episodes");
    if (list.size() > 1000000) fail(lc, "more than a million episodes");
    for (std::size_t i = 0; i < list.size(); ++i) {
      const YAML::Node n = list[i];
      const Ctx ec = at(lc, n, "[" + std::to_string(i) + "]");
      checkKeys(ec, n, {"start", "goal", "time", "heading", "replaces", "speed"});
      Episode e;
      e.start_m = point(at(ec, n["start"], "start"), required(ec, n, "start"));
      e.goal_m = point(at(ec, n["goal"], "goal"), required(ec, n, "goal"));
      e.start_time_s = numberOr(ec, n, "time", 0.0);
      e.heading_rad = numberOr(
          ec, n, "heading", std::atan2(e.goal_m.y() - e.start_m.y(), e.goal_m.x() - e.start_m.x()));
      if (n["replaces"].IsDefined()) {
        const double id = numberOr(ec, n, "replaces", -1.0);
        if (!(id >= 0.0 && id <= 1e9 && id == std::floor(id)))
          fail(at(ec, n["replaces"], "replaces"), "must be a recorded agent id (an integer >= 0)");
        e.replaces_agent = static_cast<int>(id);
      }
      if (n["speed"].IsDefined()) {
        e.initial_speed_mps = numberOr(ec, n, "speed", 0.0);
        if (!(e.initial_speed_mps >= 0.0 && e.initial_speed_mps <= s_.robot.max_speed_mps))
          fail(at(ec, n["speed"], "speed"), "must be in [0, robot max_speed]");
      }
      checkFree(at(ec, n["start"], "start"), e.start_m, "the start");
      checkFree(at(ec, n["goal"], "goal"), e.goal_m, "the goal");
      checkDrive(at(ec, n["goal"], "goal"), e);
      addEpisode(e, n["time"].IsDefined() ? at(ec, n["time"], "time") : ec);
    }
  }

  // delta per plan, and the drive's budget with its pace.
  void readPromise() {
    s_.planner.robot = s_.robot;
    s_.planner.delta = number(at(root_, doc_["delta"], "delta"), required(root_, doc_, "delta"));
    if (!(s_.planner.delta > 0.0 && s_.planner.delta < 1.0))
      fail(at(root_, doc_["delta"], "delta"), "delta must be in (0, 1)");
    if (doc_["risk_budget"].IsDefined()) {
      const Ctx bc = at(root_, doc_["risk_budget"], "risk_budget");
      s_.risk_budget = number(bc, doc_["risk_budget"]);
      if (!(s_.risk_budget > 0.0 && s_.risk_budget < 1.0))
        fail(bc, "risk_budget (the risk of a whole drive) must be in (0, 1)");
    }
    if (doc_["budget_pace"].IsDefined()) {
      const Ctx pc = at(root_, doc_["budget_pace"], "budget_pace");
      s_.budget_pace = number(pc, doc_["budget_pace"]);
      if (!(s_.budget_pace > 0.0 && s_.budget_pace <= 100.0))
        fail(pc, "budget_pace (the share of the budget a plan may take) must be in (0, 100]");
    }
    if (doc_["budget_plan_delta"].IsDefined()) {
      const Ctx fc = at(root_, doc_["budget_plan_delta"], "budget_plan_delta");
      s_.budget_plan_delta = number(fc, doc_["budget_plan_delta"]);
      if (!(s_.budget_plan_delta >= 0.0 && s_.budget_plan_delta < 1.0))
        fail(fc,
             "budget_plan_delta (the delta of a whole plan under a risk budget) must be 0 or "
             "in (0, 1)");
    }
  }

  void readTracker() {
    if (!doc_["tracker"].IsDefined()) return;
    const YAML::Node tr = doc_["tracker"];
    const Ctx tc = at(root_, tr, "tracker");
    if (!tr.IsMap())
      fail(tc,
           "tracker is a mapping {noise: M, dropout: P, latency_ms: L, range: M, ghosts: R, "
           "inflate: M}");
    checkKeys(tc, tr, {"noise", "dropout", "latency_ms", "range", "ghosts", "inflate"});
    for (const auto& [key, member] : kTrackerKeys) {
      if (!tr[key].IsDefined()) continue;
      const Ctx fc = at(tc, tr[key], key);
      TrackerOptions one;  // this field's own rule
      one.*member = s_.tracker.*member = number(fc, tr[key]);
      if (const std::string problem = one.validate(); !problem.empty()) fail(fc, problem);
    }
  }

  void readController() {
    if (!doc_["controller"].IsDefined()) return;
    const YAML::Node c = doc_["controller"];
    const Ctx cc = at(root_, c, "controller");
    if (!c.IsMap()) fail(cc, "controller is a mapping {name: N, <parameter>: value, ...}");
    s_.controller.name = text(at(cc, c["name"], "name"), required(cc, c, "name"));
    for (const auto& kv : c) {
      const std::string key = kv.first.as<std::string>();
      if (key == "name") continue;
      s_.controller.params[key] = number(at(cc, kv.second, key.c_str()), kv.second);
    }
    const std::string problem = navigation::validateController(s_.controller);
    if (!problem.empty()) fail(cc, problem);
  }

  void readPredictor() {
    if (!doc_["predictor"].IsDefined()) return;
    const YAML::Node p = doc_["predictor"];
    const Ctx pc = at(root_, p, "predictor");
    checkKeys(pc, p, {"name", "model_set"});
    s_.predictor = text(at(pc, p["name"], "name"), required(pc, p, "name"));
    if (p["model_set"].IsDefined())
      s_.model_set = text(at(pc, p["model_set"], "model_set"), p["model_set"]);
    if (!known_predictors_.empty() && std::find(known_predictors_.begin(), known_predictors_.end(),
                                                s_.predictor) == known_predictors_.end())
      fail(at(pc, p["name"], "name"),
           "unknown predictor '" + s_.predictor.substr(0, 40) + "' (covnav predictors lists them)");
  }

  void readPlanner() {
    if (!doc_["planner"].IsDefined()) return;
    const YAML::Node p = doc_["planner"];
    const Ctx pc = at(root_, p, "planner");
    checkKeys(pc, p,
              {"algorithm", "deadline_ms", "cpu_time_budget", "iterations", "refine", "seed",
               "risk_model", "risk_temporal", "horizon", "pedestrian_radius",
               "max_pedestrian_speed", "risk_weight", "commitment", "cost_to_go", "commit",
               "appearance_weight", "proximity_weight", "proximity_range", "arc_candidates"});
    readPlannerSearch(pc, p);
    auto& o = s_.planner;
    // Keys parsed by a CrowdRiskOptions method: its error, with the key's file and line.
    const auto parsed = [&](const char* key,
                            void (planner::CrowdRiskOptions::*parse)(const std::string&)) {
      if (!p[key].IsDefined()) return;
      const Ctx rc = at(pc, p[key], key);
      try {
        (o.risk.*parse)(text(rc, p[key]));
      } catch (const Error& e) {
        fail(rc, e.what());
      }
    };
    parsed("risk_model", &planner::CrowdRiskOptions::parseModel);
    parsed("risk_temporal", &planner::CrowdRiskOptions::parseTemporal);
    o.horizon_s = numberOr(pc, p, "horizon", o.horizon_s);
    o.risk_weight = numberOr(pc, p, "risk_weight", o.risk_weight);
    o.commitment_s = numberOr(pc, p, "commitment", o.commitment_s);
    o.commit_s = numberOr(pc, p, "commit", o.commit_s);
    o.appearance.weight_s = numberOr(pc, p, "appearance_weight", o.appearance.weight_s);
    o.proximity.weight_s = numberOr(pc, p, "proximity_weight", o.proximity.weight_s);
    o.arc_candidates_s = numberOr(pc, p, "arc_candidates", o.arc_candidates_s);
    o.proximity.range_m = numberOr(pc, p, "proximity_range", o.proximity.range_m);
    if (p["cost_to_go"].IsDefined()) {
      const Ctx gc = at(pc, p["cost_to_go"], "cost_to_go");
      const std::string v = text(gc, p["cost_to_go"]);
      if (v != "geodesic" && v != "straight")
        fail(gc, "expected geodesic (around the static map) or straight, got '" + v.substr(0, 40) +
                     "'");
      o.geodesic_cost_to_go = v == "geodesic";
    }
    o.risk.pedestrian_radius_m = numberOr(pc, p, "pedestrian_radius", o.risk.pedestrian_radius_m);
    o.risk.max_pedestrian_speed_mps =
        numberOr(pc, p, "max_pedestrian_speed", o.risk.max_pedestrian_speed_mps);
    const std::string problem = o.validate();
    if (!problem.empty()) fail(pc, problem);
  }

  // The search's keys: algorithm, budget, refinement and seed.
  void readPlannerSearch(const Ctx& pc, const YAML::Node& p) {
    auto& o = s_.planner;
    if (p["algorithm"].IsDefined())
      o.algorithm = text(at(pc, p["algorithm"], "algorithm"), p["algorithm"]);
    o.deadline_ms = numberOr(pc, p, "deadline_ms", o.deadline_ms);
    if (p["iterations"].IsDefined())
      o.iterations = static_cast<std::size_t>(
          integer(at(pc, p["iterations"], "iterations"), p["iterations"], 0, 100000000));
    if (p["refine"].IsDefined()) o.refine = boolean(at(pc, p["refine"], "refine"), p["refine"]);
    if (p["cpu_time_budget"].IsDefined())
      o.cpu_time_budget =
          boolean(at(pc, p["cpu_time_budget"], "cpu_time_budget"), p["cpu_time_budget"]);
    if (p["seed"].IsDefined())
      o.seed = static_cast<std::uint32_t>(
          integer(at(pc, p["seed"], "seed"), p["seed"], 0, 4294967295LL));
  }

  void readCrowd() {
    const YAML::Node crowd = required(root_, doc_, "crowd");
    const Ctx cc = at(root_, crowd, "crowd");
    if (!crowd.IsMap()) fail(cc, "expected a mapping");
    const std::string source =
        text(at(cc, crowd["source"], "source"), required(cc, crowd, "source"));
    if (source == "eth_ucy") {
      readRecordedCrowd(cc, crowd);
    } else if (source == "synthetic") {
      readSyntheticCrowd(cc, crowd);
    } else {
      fail(at(cc, crowd["source"], "source"), "unknown crowd source (known: eth_ucy, synthetic)");
    }
  }

  void readRecordedCrowd(const Ctx& cc, const YAML::Node& crowd) {
    checkKeys(cc, crowd, {"source", "file", "frames", "step_s"});
    s_.crowd.kind = CrowdSource::Kind::kRecorded;
    s_.crowd.file = text(at(cc, crowd["file"], "file"), required(cc, crowd, "file"));
    if (s_.crowd.file.find("..") != std::string::npos || fs::path(s_.crowd.file).is_absolute())
      fail(at(cc, crowd["file"], "file"), "must be a path inside the data folder (no '..')");
    s_.crowd.step_s = recordedStepSeconds(s_.crowd.file);
    s_.crowd.step_s = numberOr(cc, crowd, "step_s", s_.crowd.step_s);
    if (!(s_.crowd.step_s > 0.0 && s_.crowd.step_s <= 10.0))
      fail(at(cc, crowd["step_s"], "step_s"), "must be in (0, 10] s");
    if (!crowd["frames"].IsDefined()) return;
    const YAML::Node f = crowd["frames"];
    const Ctx fc = at(cc, f, "frames");
    if (!f.IsSequence() || f.size() != 2) fail(fc, "expected [first, last]");
    s_.crowd.first_frame = integer(fc, f[0], 0, 1000000000LL);
    s_.crowd.last_frame = integer(fc, f[1], 0, 1000000000LL);
    if (s_.crowd.last_frame < s_.crowd.first_frame) fail(fc, "last must not precede first");
    // Frame ids are 10 per annotation (docs/scenarios.md, "Time").
    const double t0 = static_cast<double>(s_.crowd.first_frame) / 10.0 * s_.crowd.step_s;
    const double t1 = static_cast<double>(s_.crowd.last_frame) / 10.0 * s_.crowd.step_s;
    for (std::size_t i = 0; i < s_.episodes.size(); ++i)
      if (!(s_.episodes[i].start_time_s >= t0 - 1e-9 && s_.episodes[i].start_time_s <= t1 + 1e-9))
        fail(time_ctx_[i], "the start time " + num(s_.episodes[i].start_time_s) +
                               " s is outside the frame window's [" + num(t0) + ", " + num(t1) +
                               "] s");
  }

  void readSyntheticCrowd(const Ctx& cc, const YAML::Node& crowd) {
    checkKeys(cc, crowd, {"source", "pattern", "pedestrians", "seed", "duration", "entry"});
    s_.crowd.kind = CrowdSource::Kind::kSynthetic;
    if (crowd["pattern"].IsDefined()) {
      s_.crowd.pattern = text(at(cc, crowd["pattern"], "pattern"), crowd["pattern"]);
      if (s_.crowd.pattern != "crossing" && s_.crowd.pattern != "plaza")
        fail(at(cc, crowd["pattern"], "pattern"), "unknown pattern (known: crossing, plaza)");
    }
    if (crowd["entry"].IsDefined()) {
      s_.crowd.entry = text(at(cc, crowd["entry"], "entry"), crowd["entry"]);
      if (s_.crowd.entry != "edge" && s_.crowd.entry != "outside")
        fail(at(cc, crowd["entry"], "entry"), "unknown entry (known: edge, outside)");
    }
    if (crowd["pedestrians"].IsDefined())
      s_.crowd.pedestrians =
          static_cast<int>(integer(at(cc, crowd["pedestrians"], "pedestrians"),
                                   crowd["pedestrians"], 0, kMaxSyntheticPedestrians));
    if (crowd["seed"].IsDefined())
      s_.crowd.seed = static_cast<std::uint64_t>(
          integer(at(cc, crowd["seed"], "seed"), crowd["seed"], 0, 4294967295LL));
    s_.crowd.duration_s = numberOr(cc, crowd, "duration", s_.crowd.duration_s);
    if (!(s_.crowd.duration_s > 0.0 && s_.crowd.duration_s <= 3600.0))
      fail(at(cc, crowd["duration"], "duration"), "must be in (0, 3600] s");
    // The whole crowd is simulated before the first episode: bound its cost.
    if (s_.crowd.pedestrians * s_.crowd.duration_s > kMaxPedestrianSeconds)
      fail(at(cc, crowd["duration"].IsDefined() ? crowd["duration"] : crowd["pedestrians"],
              crowd["duration"].IsDefined() ? "duration" : "pedestrians"),
           std::to_string(s_.crowd.pedestrians) + " pedestrians for " + num(s_.crowd.duration_s) +
               " s are more than " + num(kMaxPedestrianSeconds) +
               " pedestrian-seconds to simulate; fewer pedestrians or a shorter duration");
    for (std::size_t i = 0; i < s_.episodes.size(); ++i)
      if (!(s_.episodes[i].start_time_s < s_.crowd.duration_s))
        fail(time_ctx_[i], "the start time " + num(s_.episodes[i].start_time_s) +
                               " s is not inside the synthetic crowd's duration (" +
                               num(s_.crowd.duration_s) + " s)");
  }
};

}  // namespace

Scenario parseScenario(const std::string& text_in, const std::string& name,
                       const std::string& base_dir,
                       const std::vector<std::string>& known_predictors) {
  YAML::Node doc;
  try {
    doc = YAML::Load(text_in);
  } catch (const YAML::Exception& e) {
    throw Error(name + ":" + std::to_string(e.mark.line + 1) + ": not valid YAML: " + e.msg);
  }
  return ScenarioReader(doc, name, base_dir, known_predictors).read();
}

namespace {

std::string pt(const Eigen::Vector2d& p) { return "[" + num(p.x()) + ", " + num(p.y()) + "]"; }

std::string obstacleYaml(const core::Obstacle& o) {
  if (const auto* c = std::get_if<core::CircleObstacle>(&o))
    return "circle: {center: " + pt(c->center_m) + ", radius: " + num(c->radius_m) + "}";
  if (const auto* b = std::get_if<core::BoxObstacle>(&o))
    return "box: {center: " + pt(b->center_m) + ", half_extents: " + pt(b->half_extents_m) +
           (b->yaw_rad != 0.0 ? ", yaw: " + num(b->yaw_rad) : std::string()) + "}";
  if (const auto* g = std::get_if<core::PolygonObstacle>(&o)) {
    std::string v;
    for (const auto& p : g->vertices_m) v += (v.empty() ? "" : ", ") + pt(p);
    return "polygon: {vertices: [" + v + "]}";
  }
  const auto& sg = std::get<core::SegmentObstacle>(o);
  return "segment: {a: " + pt(sg.a_m) + ", b: " + pt(sg.b_m) +
         ", thickness: " + num(sg.thickness_m) + "}";
}

/// The `episodes:` list of scenarioToYaml (a heading or speed only where it is not the default).
void writeEpisodes(std::ostringstream& os, const std::vector<Episode>& episodes) {
  os << "episodes:\n";
  for (const auto& e : episodes) {
    os << "  - {start: " << pt(e.start_m) << ", goal: " << pt(e.goal_m)
       << ", time: " << num(e.start_time_s);
    const double toward = std::atan2(e.goal_m.y() - e.start_m.y(), e.goal_m.x() - e.start_m.x());
    if (std::abs(e.heading_rad - toward) > 1e-9) os << ", heading: " << num(e.heading_rad);
    if (e.replaces_agent >= 0) os << ", replaces: " << e.replaces_agent;
    if (std::isfinite(e.initial_speed_mps)) os << ", speed: " << num(e.initial_speed_mps);
    os << "}\n";
  }
}

}  // namespace

std::string scenarioToYaml(const Scenario& s, const std::string& comment) {
  std::ostringstream os;
  std::istringstream lines(comment);
  for (std::string l; std::getline(lines, l);) os << "# " << l << "\n";
  os << "covnav_scenario: " << kVersion << "\nname: " << s.name
     << "\nmap:\n  bounds: {min: " << pt(s.lo_m) << ", max: " << pt(s.hi_m) << "}\n";
  if (!s.obstacles.empty()) {
    os << "  obstacles:\n";
    for (const auto& o : s.obstacles) os << "    - " << obstacleYaml(o) << "\n";
  }
  const planner::RobotOptions& r = s.robot;
  os << "robot: {model: " << planner::robotKindName(r.kind) << ", radius: " << num(r.radius_m)
     << ", max_speed: " << num(r.max_speed_mps) << ", max_accel: " << num(r.max_accel_mps2)
     << ", max_yaw_rate: " << num(r.max_yaw_rate_rps) << "}\n";
  writeEpisodes(os, s.episodes);
  os << "delta: " << num(s.planner.delta) << "\n";
  if (s.risk_budget > 0.0) os << "risk_budget: " << num(s.risk_budget) << "\n";
  if (s.budget_pace != navigation::RiskBudget::kDefaultPace)
    os << "budget_pace: " << num(s.budget_pace) << "\n";
  if (s.budget_plan_delta != navigation::RiskBudget::kDefaultPlanDelta)
    os << "budget_plan_delta: " << num(s.budget_plan_delta) << "\n";
  if (s.tracker.active()) {
    os << "tracker: {";
    for (const auto& [key, member] : kTrackerKeys)
      os << (key == kTrackerKeys[0].first ? "" : ", ") << key << ": " << num(s.tracker.*member);
    os << "}\n";
  }
  if (s.controller.name != "planner") {
    os << "controller: {name: " << s.controller.name;
    for (const auto& [k, v] : s.controller.params) os << ", " << k << ": " << num(v);
    os << "}\n";
  }
  os << "predictor: {name: " << s.predictor;
  if (!s.model_set.empty()) os << ", model_set: " << s.model_set;
  const planner::PlannerOptions& p = s.planner;
  os << "}\nplanner: {algorithm: " << p.algorithm << ", deadline_ms: " << num(p.deadline_ms)
     << ", cpu_time_budget: " << (p.cpu_time_budget ? "true" : "false")
     << ", iterations: " << p.iterations << ", refine: " << (p.refine ? "true" : "false")
     << ", seed: " << p.seed << ", risk_model: " << p.risk.modelName();
  if (planner::makeRiskModel(p.risk)->usesTemporalModel())
    os << ", risk_temporal: " << p.risk.temporalName();
  os << ", horizon: " << num(p.horizon_s)
     << ", pedestrian_radius: " << num(p.risk.pedestrian_radius_m)
     << ", max_pedestrian_speed: " << num(p.risk.max_pedestrian_speed_mps);
  os << ", risk_weight: " << num(p.risk_weight);
  if (p.commitment_s != planner::PlannerOptions().commitment_s)
    os << ", commitment: " << num(p.commitment_s);
  if (!p.geodesic_cost_to_go) os << ", cost_to_go: straight";
  if (p.commit_s != planner::PlannerOptions().commit_s) os << ", commit: " << num(p.commit_s);
  if (p.appearance.weight_s != planner::PlannerOptions().appearance.weight_s)
    os << ", appearance_weight: " << num(p.appearance.weight_s);
  if (p.arc_candidates_s != planner::PlannerOptions().arc_candidates_s)
    os << ", arc_candidates: " << num(p.arc_candidates_s);
  if (p.proximity.weight_s != planner::PlannerOptions().proximity.weight_s)
    os << ", proximity_weight: " << num(p.proximity.weight_s)
       << ", proximity_range: " << num(p.proximity.range_m);
  os << "}\n";
  const CrowdSource& c = s.crowd;
  if (c.kind == CrowdSource::Kind::kRecorded) {
    os << "crowd:\n  source: eth_ucy\n  file: " << c.file << "\n";
    if (c.first_frame != std::numeric_limits<std::int64_t>::min() ||
        c.last_frame != std::numeric_limits<std::int64_t>::max())
      os << "  frames: [" << c.first_frame << ", " << c.last_frame << "]\n";
    if (c.step_s != recordedStepSeconds(c.file)) os << "  step_s: " << num(c.step_s) << "\n";
  } else {
    os << "crowd: {source: synthetic, pattern: " << c.pattern << ", pedestrians: " << c.pedestrians
       << ", seed: " << c.seed << ", duration: " << num(c.duration_s);
    if (c.entry != "edge") os << ", entry: " << c.entry;
    os << "}\n";
  }
  return os.str();
}

Scenario loadScenario(const std::string& path, const std::vector<std::string>& known_predictors) {
  const std::string body = readFileLimited(path, "scenario");
  return parseScenario(body, path, fs::path(path).parent_path().string(), known_predictors);
}

planner::RobotState episodeStartState(const Scenario& s, std::size_t episode, double t_s) {
  if (episode >= s.episodes.size())
    throw Error("scenario " + s.name + ": no episode " + std::to_string(episode) + " (it has " +
                std::to_string(s.episodes.size()) + ")");
  const Episode& e = s.episodes[episode];
  planner::RobotState r;
  r.x_m = e.start_m.x();
  r.y_m = e.start_m.y();
  r.theta_rad = e.heading_rad;
  r.v_mps = std::isfinite(e.initial_speed_mps) ? e.initial_speed_mps : s.initial_speed_mps;
  r.vx_mps = r.v_mps * std::cos(r.theta_rad);
  r.vy_mps = r.v_mps * std::sin(r.theta_rad);
  r.t_s = t_s;
  return r;
}

std::string defaultModelSet(const Scenario& s) {
  if (s.crowd.kind == CrowdSource::Kind::kSynthetic) return "all5";
  const std::string first = fs::path(s.crowd.file).begin()->string();
  for (const char* split : {"eth", "hotel", "univ", "zara1", "zara2"})
    if (first == split) return split;
  return "all5";
}

std::string modelSetProblem(const Scenario& s, const std::string& model_set) {
  if (s.crowd.kind != CrowdSource::Kind::kRecorded) return {};
  const std::string own = defaultModelSet(s);
  const std::string set = !model_set.empty() ? model_set : !s.model_set.empty() ? s.model_set : own;
  if (own == "all5" || set == own) return {};
  return s.path + " replays " + s.crowd.file + ", a scene of split " + own + ", and asks for the " +
         set.substr(0, 40) +
         " models, which saw it in training: a recorded scene is predicted "
         "with the models of its own split (" +
         own + "), never all5";
}

}  // namespace covnav::scenarios
