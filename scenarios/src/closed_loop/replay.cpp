#include "covnav/scenarios/closed_loop/replay.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "../svg_map.h"
#include "covnav/core/atomic_file.h"
#include "covnav/core/error.h"

namespace covnav::scenarios {

using nlohmann::json;

namespace {

/// Millimetres are enough for a picture, and keep the file small.
double mm(double x) { return std::round(x * 1000.0) / 1000.0; }
json xy(const Eigen::Vector2d& p) { return json::array({mm(p.x()), mm(p.y())}); }

std::string title(const EpisodeResult& r) {
  std::ostringstream os;
  os << r.scenario << " episode " << r.episode << ", " << r.predictor;
  if (r.risk_model != "chance") os << " + " << r.risk_model;
  if (std::isfinite(r.delta)) os << ", delta " << r.delta;
  os << ": " << episodeStatusName(r.status);
  return os.str();
}

std::string htmlEscape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '&':
        out += "&amp;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

// The player: draws frame i of DATA on the canvas. Kept as one raw string so the file is
// self-contained; window.onerror reports script errors in #status for the headless test.
constexpr const char* kPlayer = R"JS(
window.onerror = function (msg, src, line) {
  document.getElementById('status').textContent = 'script error: ' + msg + ' (line ' + line + ')';
};
const cv = document.getElementById('view'), ctx = cv.getContext('2d');
const W = cv.width, H = cv.height, pad = 10;
const sx = (W - 2 * pad) / (DATA.hi[0] - DATA.lo[0]), sy = (H - 2 * pad) / (DATA.hi[1] - DATA.lo[1]);
const s = Math.min(sx, sy);
function px(p) { return [pad + (p[0] - DATA.lo[0]) * s, H - pad - (p[1] - DATA.lo[1]) * s]; }
function cycleAt(t) {
  let k = 0;
  for (let i = 0; i < DATA.cycles.length; i++) if (DATA.cycles[i].t <= t + 1e-9) k = i;
  return DATA.cycles[k];
}
function ellipse(m, c, color) {
  // 1-sigma ellipse of the covariance [sxx, sxy, syy].
  const a = c[0], b = c[1], d = c[2];
  const tr = (a + d) / 2, det = Math.sqrt(Math.max(0, (a - d) * (a - d) / 4 + b * b));
  const l1 = tr + det, l2 = Math.max(0, tr - det);
  const ang = Math.atan2(l1 - a, b === 0 ? 1e-12 : b);
  const q = px(m);
  ctx.beginPath();
  ctx.ellipse(q[0], q[1], Math.sqrt(l1) * s, Math.sqrt(l2) * s, -ang, 0, 2 * Math.PI);
  ctx.strokeStyle = color; ctx.stroke();
}
function draw(i) {
  const f = DATA.steps[i];
  ctx.fillStyle = '#fafafa'; ctx.fillRect(0, 0, W, H);
  ctx.fillStyle = '#999';
  for (const o of DATA.obstacles) {
    ctx.beginPath();
    o.forEach((p, j) => { const q = px(p); if (j === 0) ctx.moveTo(q[0], q[1]); else ctx.lineTo(q[0], q[1]); });
    ctx.closePath(); ctx.fill();
  }
  const c = cycleAt(f.t);
  for (const p of c.preds) {
    for (const comp of p.k) {
      ctx.beginPath();
      comp.m.forEach((m, j) => { const q = px(m); if (j === 0) ctx.moveTo(q[0], q[1]); else ctx.lineTo(q[0], q[1]); });
      ctx.strokeStyle = 'rgba(230,128,0,0.7)'; ctx.stroke();
      comp.m.forEach((m, j) => { if (j % 3 === 2) ellipse(m, comp.c[j], 'rgba(230,128,0,0.45)'); });
    }
  }
  ctx.beginPath();
  c.plan.forEach((p, j) => { const q = px(p); if (j === 0) ctx.moveTo(q[0], q[1]); else ctx.lineTo(q[0], q[1]); });
  ctx.strokeStyle = '#36c'; ctx.lineWidth = 2; ctx.stroke(); ctx.lineWidth = 1;
  ctx.beginPath();
  for (let j = 0; j <= i; j++) { const q = px(DATA.steps[j].r); if (j === 0) ctx.moveTo(q[0], q[1]); else ctx.lineTo(q[0], q[1]); }
  ctx.strokeStyle = '#12a'; ctx.stroke();
  const g = px(DATA.goal);
  ctx.beginPath(); ctx.arc(g[0], g[1], DATA.goal_tolerance * s, 0, 2 * Math.PI);
  ctx.strokeStyle = '#c22'; ctx.lineWidth = 2; ctx.stroke(); ctx.lineWidth = 1;
  ctx.fillStyle = 'rgba(34,170,119,0.6)';
  for (let j = 0; j < f.ids.length; j++) {
    const q = px(f.p[j]);
    ctx.beginPath(); ctx.arc(q[0], q[1], DATA.pedestrian_radius * s, 0, 2 * Math.PI); ctx.fill();
  }
  const r = px(f.r);
  ctx.beginPath(); ctx.arc(r[0], r[1], DATA.robot_radius * s, 0, 2 * Math.PI);
  ctx.fillStyle = 'rgba(17,34,170,0.8)'; ctx.fill();
  if (DATA.collision && f.t >= DATA.collision.t - 1e-9) {
    const q = px(DATA.collision.p);
    ctx.beginPath(); ctx.arc(q[0], q[1], 12, 0, 2 * Math.PI); ctx.strokeStyle = '#f00'; ctx.lineWidth = 3; ctx.stroke(); ctx.lineWidth = 1;
  }
  document.getElementById('time').textContent =
    't = ' + (f.t - DATA.steps[0].t).toFixed(1) + ' s, v = ' + f.v.toFixed(2) + ' m/s, ' +
    f.ids.length + ' pedestrians, plan ' + c.status + ', plan risk bound ' + c.risk.toPrecision(3);
}
const slider = document.getElementById('slider');
slider.max = DATA.steps.length - 1;
slider.oninput = () => draw(+slider.value);
let timer = null;
document.getElementById('play').onclick = () => {
  if (timer) { clearInterval(timer); timer = null; return; }
  timer = setInterval(() => {
    const i = (+slider.value + 1) % DATA.steps.length; slider.value = i; draw(i);
  }, 1000 * DATA.step_s);
};
// Self-check: every frame once, then the first; count the pixels drawn on the last one.
let inked = 0;
for (let i = 0; i < DATA.steps.length; i++) {
  draw(i);
  if (i === DATA.steps.length - 1) {
    const img = ctx.getImageData(0, 0, W, H).data;
    for (let k = 0; k < img.length; k += 4) if (img[k] < 200 || img[k + 1] < 200 || img[k + 2] < 200) inked++;
  }
}
draw(0);
document.getElementById('status').textContent =
  'ok: rendered ' + DATA.steps.length + ' frames, ' + inked + ' inked pixels';
)JS";

/// The replay's frames: per trace step the time, the robot's position and speed, and the
/// pedestrians seen.
json replaySteps(const EpisodeResult& r) {
  json steps = json::array();
  for (const auto& st : r.trace.steps) {
    json f;
    f["t"] = mm(st.t_s);
    f["r"] = xy(st.robot.position());
    f["v"] = mm(st.robot.speed());
    f["ids"] = st.ids;
    json ps = json::array();
    for (const auto& p : st.positions) ps.push_back(xy(p));
    f["p"] = std::move(ps);
    steps.push_back(std::move(f));
  }
  return steps;
}

/// One agent's prediction in the replay: per mixture component its means and covariances
/// (xx, xy, yy) over the steps.
json replayPrediction(const core::PredictedTrajectory& p) {
  json agent;
  agent["id"] = p.agent_id;
  agent["k"] = json::array();
  const std::size_t n = p.steps.empty() ? 0 : p.steps.front().size();
  for (std::size_t k = 0; k < n; ++k) {
    json comp;
    comp["m"] = json::array();
    comp["c"] = json::array();
    for (const auto& step : p.steps) {
      const auto& g = step.components()[std::min(k, step.size() - 1)].gaussian;
      comp["m"].push_back(xy(g.mean()));
      comp["c"].push_back(json::array({mm(g.cov()(0, 0) * 1e3) / 1e3, mm(g.cov()(0, 1) * 1e3) / 1e3,
                                       mm(g.cov()(1, 1) * 1e3) / 1e3}));
    }
    agent["k"].push_back(std::move(comp));
  }
  return agent;
}

/// The replay's planning cycles: time, status, risk bound, plan and predictions.
json replayCycles(const EpisodeResult& r) {
  json cycles = json::array();
  for (const auto& c : r.trace.cycles) {
    json o;
    o["t"] = mm(c.t_s);
    o["status"] = c.status;
    o["risk"] = c.risk_joint;
    json plan = json::array();
    for (const auto& p : c.plan) plan.push_back(xy(p));
    o["plan"] = std::move(plan);
    json preds = json::array();
    for (const auto& p : c.predictions) preds.push_back(replayPrediction(p));
    o["preds"] = std::move(preds);
    cycles.push_back(std::move(o));
  }
  return cycles;
}

/// The replay page: the title, the episode's message, the canvas and the player over DATA = d.
std::string replayPage(const Scenario& scenario, const EpisodeResult& r, const json& d) {
  const double aspect =
      (scenario.hi_m.y() - scenario.lo_m.y()) / (scenario.hi_m.x() - scenario.lo_m.x());
  const int width = 900;
  const int height = std::clamp(static_cast<int>(width * aspect), 300, 900);
  std::ostringstream os;
  os << "<!DOCTYPE html>\n<html><head><meta charset='utf-8'><title>" << htmlEscape(title(r))
     << "</title>\n<style>body{font-family:sans-serif;margin:12px}canvas{border:1px solid "
        "#444}#status{color:#666;font-size:12px}</style></head><body>\n<h3>"
     << htmlEscape(title(r)) << "</h3>\n<p>" << htmlEscape(r.message) << "; promised risk "
     << r.promised_risk_estimate << " .. " << r.promised_risk
     << " (lower estimate .. union bound). Blue: robot and its plan; green: pedestrians; orange: "
        "predicted means and 1-sigma ellipses.</p>\n<canvas id='view' width='"
     << width << "' height='" << height
     << "'></canvas><br>\n<button id='play'>play / pause</button> <input type='range' "
        "id='slider' min='0' value='0' style='width:70%'> <span id='time'></span>\n<div "
        "id='status'>loading</div>\n<script>\nconst DATA = "
     << d.dump() << ";\n"
     << kPlayer << "</script>\n</body></html>\n";
  return os.str();
}

}  // namespace

void writeReplayHtml(const std::string& path, const Scenario& scenario, const EpisodeResult& r) {
  if (r.trace.steps.empty() || r.trace.cycles.empty())
    throw Error("replay of " + r.scenario + " episode " + std::to_string(r.episode) +
                ": no trace (run with record_trace)");
  json d;
  d["lo"] = xy(scenario.lo_m);
  d["hi"] = xy(scenario.hi_m);
  d["obstacles"] = json::array();
  for (const auto& o : scenario.obstacles) {
    json poly = json::array();
    for (const auto& p : core::obstacleOutline(o, 24)) poly.push_back(xy(p));
    d["obstacles"].push_back(std::move(poly));
  }
  const Episode& e = scenario.episodes.at(r.episode);
  d["goal"] = xy(e.goal_m);
  d["goal_tolerance"] = scenario.goal_tolerance_m;
  d["robot_radius"] = scenario.robot.radius_m;
  d["pedestrian_radius"] = scenario.planner.risk.pedestrian_radius_m;
  d["step_s"] = r.trace.steps.size() > 1 ? r.trace.steps[1].t_s - r.trace.steps[0].t_s : 0.1;
  d["steps"] = replaySteps(r);
  d["cycles"] = replayCycles(r);
  if (r.collision) {
    // Where the robot was at the contact.
    Eigen::Vector2d p = r.trace.steps.back().robot.position();
    for (const auto& st : r.trace.steps)
      if (st.t_s <= r.collision_time_s + 1e-9) p = st.robot.position();
    d["collision"] = {{"t", r.collision_time_s}, {"p", xy(p)}};
  }
  core::writeFileAtomic(path, replayPage(scenario, r, d));
}

void writeEpisodeSvg(const std::string& path, const Scenario& scenario, const EpisodeResult& r) {
  if (r.trace.steps.empty())
    throw Error("picture of " + r.scenario + " episode " + std::to_string(r.episode) +
                ": no trace (run with record_trace)");
  const detail::MapFrame f = detail::MapFrame::fit(scenario.lo_m, scenario.hi_m);
  const double scale = f.scale, w = f.width, h = f.height;
  auto px = [&](const Eigen::Vector2d& p) { return f.px(p); };
  std::ostringstream os;
  os << std::setprecision(5);
  // Below the map: the title line, then the robot's speed over time (a strip of 70 px).
  const double strip = 70.0, strip_top = h + 30.0;
  os << "<svg xmlns='http://www.w3.org/2000/svg' width='" << w << "' height='"
     << strip_top + strip + 24
     << "' font-family='sans-serif' font-size='12'>\n<rect width='100%' "
        "height='100%' fill='white'/>\n";
  detail::drawMap(os, f, scenario.obstacles);
  std::map<int, std::vector<Eigen::Vector2d>> paths;
  for (const auto& st : r.trace.steps)
    for (std::size_t i = 0; i < st.ids.size(); ++i) paths[st.ids[i]].push_back(st.positions[i]);
  for (const auto& [id, pts] : paths)
    detail::drawPolyline(os, f, pts, "stroke='#2a7' stroke-opacity='0.6'");
  // The path coloured by the robot's speed: red standing, blue at full speed.
  const std::size_t n = r.trace.steps.size();
  const double v_max = scenario.robot.max_speed_mps;
  auto speedColour = [&](double v) {
    const double a = std::clamp(v / v_max, 0.0, 1.0);
    std::ostringstream c;
    c << "rgb(" << static_cast<int>(220 * (1 - a)) << "," << static_cast<int>(60 * a) << ","
      << static_cast<int>(60 + 195 * a) << ")";
    return c.str();
  };
  for (std::size_t i = 1; i < n; ++i) {
    const Eigen::Vector2d a = px(r.trace.steps[i - 1].robot.position());
    const Eigen::Vector2d b = px(r.trace.steps[i].robot.position());
    const double v = 0.5 * (r.trace.steps[i - 1].robot.speed() + r.trace.steps[i].robot.speed());
    os << "<line x1='" << a.x() << "' y1='" << a.y() << "' x2='" << b.x() << "' y2='" << b.y()
       << "' stroke='" << speedColour(v) << "' stroke-width='3'/>\n";
  }
  const Episode& e = scenario.episodes.at(r.episode);
  const Eigen::Vector2d s = px(e.start_m), g = px(e.goal_m);
  os << "<circle cx='" << s.x() << "' cy='" << s.y() << "' r='" << scenario.robot.radius_m * scale
     << "' fill='#12a'/>\n<circle cx='" << g.x() << "' cy='" << g.y() << "' r='"
     << scenario.goal_tolerance_m * scale << "' fill='none' stroke='#c22' stroke-width='2'/>\n";
  if (r.collision) {
    Eigen::Vector2d p = r.trace.steps.back().robot.position();
    for (const auto& st : r.trace.steps)
      if (st.t_s <= r.collision_time_s + 1e-9) p = st.robot.position();
    const Eigen::Vector2d q = px(p);
    os << "<circle cx='" << q.x() << "' cy='" << q.y()
       << "' r='12' fill='none' stroke='red' stroke-width='3'/>\n";
  }
  os << "<text x='10' y='" << h + 18 << "'>" << htmlEscape(title(r)) << ", " << paths.size()
     << " pedestrians, path " << r.path_length_m << " m</text>\n";
  // The speed strip: v(t) from the start to the episode's end, 0 .. v_max.
  const double t0 = r.trace.steps.front().t_s;
  const double span = std::max(1e-6, r.trace.steps.back().t_s - t0);
  const double x0 = 64.0, x1 = w - 10.0;
  auto sx = [&](double t) { return x0 + (t - t0) / span * (x1 - x0); };
  auto sy = [&](double v) { return strip_top + strip - std::clamp(v / v_max, 0.0, 1.0) * strip; };
  os << "<rect x='" << x0 << "' y='" << strip_top << "' width='" << x1 - x0 << "' height='" << strip
     << "' fill='none' stroke='#999'/>\n<text x='4' y='" << strip_top + 10 << "'>" << v_max
     << " m/s</text>\n<text x='4' y='" << strip_top + strip << "'>0</text>\n";
  os << "<polyline fill='none' stroke='#12a' stroke-width='1.5' points='";
  for (const auto& st : r.trace.steps) os << sx(st.t_s) << "," << sy(st.robot.speed()) << " ";
  os << "'/>\n<text x='" << x0 << "' y='" << strip_top + strip + 16
     << "'>robot speed over the episode's " << span
     << " s (path colour: red standing, blue at full speed)</text>\n</svg>\n";
  core::writeFileAtomic(path, os.str());
}

}  // namespace covnav::scenarios
