#pragma once
// Drawing a map in SVG, shared by the plan picture and the episode picture (private).

#include <Eigen/Core>
#include <algorithm>
#include <sstream>
#include <variant>
#include <vector>

#include "covnav/core/obstacles.h"

namespace covnav::scenarios::detail {

/// World metres to SVG pixels: the map fitted into max_w x max_h with a 10 px border (SVG's y
/// points down).
struct MapFrame {
  Eigen::Vector2d lo, hi;
  double scale = 1.0, width = 0.0, height = 0.0;
  static MapFrame fit(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, double max_w = 900.0,
                      double max_h = 700.0) {
    MapFrame f;
    f.lo = lo;
    f.hi = hi;
    f.scale = std::min(max_w / (hi.x() - lo.x()), max_h / (hi.y() - lo.y()));
    f.width = (hi.x() - lo.x()) * f.scale + 20.0;
    f.height = (hi.y() - lo.y()) * f.scale + 20.0;
    return f;
  }
  Eigen::Vector2d px(const Eigen::Vector2d& p) const {
    return {(p.x() - lo.x()) * scale + 10.0, (hi.y() - p.y()) * scale + 10.0};
  }
};

/// The map's frame (a light box) and its static obstacles: segments as thick lines, everything
/// else as filled outlines.
inline void drawMap(std::ostringstream& os, const MapFrame& f,
                    const std::vector<core::Obstacle>& obstacles) {
  os << "<rect x='10' y='10' width='" << f.width - 20 << "' height='" << f.height - 20
     << "' fill='#fafafa' stroke='#444'/>\n";
  for (const auto& o : obstacles) {
    if (const auto* seg = std::get_if<core::SegmentObstacle>(&o)) {
      const Eigen::Vector2d a = f.px(seg->a_m), b = f.px(seg->b_m);
      os << "<line x1='" << a.x() << "' y1='" << a.y() << "' x2='" << b.x() << "' y2='" << b.y()
         << "' stroke='#555' stroke-width='" << std::max(2.0, seg->thickness_m * f.scale)
         << "'/>\n";
      continue;
    }
    os << "<polygon fill='#999' stroke='#555' points='";
    for (const auto& p : core::obstacleOutline(o, 24)) {
      const Eigen::Vector2d q = f.px(p);
      os << q.x() << "," << q.y() << " ";
    }
    os << "'/>\n";
  }
}

/// A polyline through world points (nothing for fewer than two).
inline void drawPolyline(std::ostringstream& os, const MapFrame& f,
                         const std::vector<Eigen::Vector2d>& pts, const char* style) {
  if (pts.size() < 2) return;
  os << "<polyline fill='none' " << style << " points='";
  for (const auto& p : pts) {
    const Eigen::Vector2d q = f.px(p);
    os << q.x() << "," << q.y() << " ";
  }
  os << "'/>\n";
}

}  // namespace covnav::scenarios::detail
