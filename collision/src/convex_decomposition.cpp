#include "covnav/collision/convex_decomposition.h"

#include <algorithm>
#include <cmath>

#include "covnav/core/error.h"
#include "covnav/core/obstacles.h"

namespace covnav::collision {

namespace {

double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

/// Distance tolerance (m) for duplicate and collinear vertices, relative to the coordinates.
double tolerance(const Polygon2& v) {
  double scale = 1e-300;
  for (const auto& p : v) scale = std::max({scale, std::abs(p.x()), std::abs(p.y())});
  return 1e-12 * scale;
}

/// Counter-clockwise copy without duplicate or collinear vertices.
Polygon2 cleaned(const Polygon2& input) {
  Polygon2 v = input;
  if (signedArea2(v) < 0.0) std::reverse(v.begin(), v.end());
  const double eps = tolerance(v);
  bool changed = true;
  while (changed && v.size() >= 3) {
    changed = false;
    for (std::size_t i = 0; i < v.size() && v.size() >= 3; ++i) {
      const std::size_t prev = (i + v.size() - 1) % v.size(), next = (i + 1) % v.size();
      const double len = (v[next] - v[prev]).norm();
      if ((v[i] - v[prev]).norm() <= eps || std::abs(cross(v[prev], v[i], v[next])) <= eps * len) {
        // Drop duplicates, and collinear vertices that lie between their neighbours.
        const bool between = (v[i] - v[prev]).dot(v[next] - v[i]) >= 0.0;
        if ((v[i] - v[prev]).norm() <= eps || between) {
          v.erase(v.begin() + static_cast<std::ptrdiff_t>(i));
          changed = true;
        }
      }
    }
  }
  return v;
}

bool insideTriangle(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                    const Eigen::Vector2d& c) {
  return cross(a, b, p) >= 0.0 && cross(b, c, p) >= 0.0 && cross(c, a, p) >= 0.0;
}

/// Ear clipping of a counter-clockwise simple polygon: triangles as vertex indices.
std::vector<std::vector<int>> triangulate(const Polygon2& v) {
  std::vector<int> idx(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) idx[i] = static_cast<int>(i);
  std::vector<std::vector<int>> tris;
  std::size_t guard = 0;
  while (idx.size() > 3) {
    bool clipped = false;
    for (std::size_t i = 0; i < idx.size(); ++i) {
      const int a = idx[(i + idx.size() - 1) % idx.size()], b = idx[i],
                c = idx[(i + 1) % idx.size()];
      if (cross(v[a], v[b], v[c]) <= 0.0) continue;  // reflex or flat: not an ear
      bool empty = true;
      for (const int k : idx) {
        if (k == a || k == b || k == c) continue;
        if (v[k] == v[a] || v[k] == v[b] || v[k] == v[c]) continue;
        if (insideTriangle(v[k], v[a], v[b], v[c])) {
          empty = false;
          break;
        }
      }
      if (!empty) continue;
      tris.push_back({a, b, c});
      idx.erase(idx.begin() + static_cast<std::ptrdiff_t>(i));
      clipped = true;
      break;
    }
    if (!clipped || ++guard > 4 * v.size() * v.size()) {
      throw Error("decomposeConvex: ear clipping found no ear (polygon not simple?)");
    }
  }
  tris.push_back(idx);
  return tris;
}

bool convexAt(const Polygon2& v, const std::vector<int>& poly, std::size_t i) {
  const std::size_t n = poly.size();
  const auto& a = v[poly[(i + n - 1) % n]];
  const auto& b = v[poly[i]];
  const auto& c = v[poly[(i + 1) % n]];
  return cross(a, b, c) >= 0.0;
}

/// Position of the directed edge u -> v in a polygon, or npos.
std::size_t findEdge(const std::vector<int>& poly, int u, int w) {
  for (std::size_t i = 0; i < poly.size(); ++i) {
    if (poly[i] == u && poly[(i + 1) % poly.size()] == w) return i;
  }
  return static_cast<std::size_t>(-1);
}

/// Hertel-Mehlhorn: merge neighbours across a diagonal while both merged corners stay convex.
std::vector<std::vector<int>> mergeConvex(const Polygon2& v, std::vector<std::vector<int>> polys) {
  bool merged_any = true;
  while (merged_any) {
    merged_any = false;
    for (std::size_t p = 0; p < polys.size() && !merged_any; ++p) {
      for (std::size_t e = 0; e < polys[p].size() && !merged_any; ++e) {
        const int u = polys[p][e], w = polys[p][(e + 1) % polys[p].size()];
        for (std::size_t q = 0; q < polys.size() && !merged_any; ++q) {
          if (q == p) continue;
          const std::size_t f = findEdge(polys[q], w, u);
          if (f == static_cast<std::size_t>(-1)) continue;
          // Merged outline: p from w around to u, then q after u up to before w.
          std::vector<int> m;
          const std::size_t np = polys[p].size(), nq = polys[q].size();
          for (std::size_t k = 0; k < np; ++k) m.push_back(polys[p][(e + 1 + k) % np]);
          for (std::size_t k = 2; k < nq; ++k) m.push_back(polys[q][(f + k) % nq]);
          // Only the corners at u and w change.
          const std::size_t iu = np - 1, iw = 0;
          if (!convexAt(v, m, iu) || !convexAt(v, m, iw)) continue;
          polys[p] = std::move(m);
          polys.erase(polys.begin() + static_cast<std::ptrdiff_t>(q));
          merged_any = true;
        }
      }
    }
  }
  return polys;
}

}  // namespace

double signedArea2(const Polygon2& v) {
  double a = 0.0;
  for (std::size_t i = 0, j = v.size() - 1; i < v.size(); j = i++) {
    a += v[j].x() * v[i].y() - v[i].x() * v[j].y();
  }
  return a;
}

bool isConvex(const Polygon2& polygon) {
  if (polygon.size() < 3) return false;
  const double sign = signedArea2(polygon) >= 0.0 ? 1.0 : -1.0;
  const double eps = tolerance(polygon);
  const std::size_t n = polygon.size();
  for (std::size_t i = 0; i < n; ++i) {
    const auto& a = polygon[(i + n - 1) % n];
    const auto& b = polygon[i];
    const auto& c = polygon[(i + 1) % n];
    if (sign * cross(a, b, c) < -eps * std::max((c - a).norm(), 1e-300)) return false;
  }
  return true;
}

std::vector<Polygon2> decomposeConvex(const Polygon2& polygon) {
  const std::string problem = core::validateObstacle(core::PolygonObstacle{polygon});
  if (!problem.empty()) throw Error("decomposeConvex: " + problem);
  const Polygon2 v = cleaned(polygon);
  if (v.size() < 3)
    throw Error("decomposeConvex: fewer than three distinct, non-collinear vertices");
  if (isConvex(v)) return {v};
  const auto polys = mergeConvex(v, triangulate(v));
  std::vector<Polygon2> out;
  for (const auto& poly : polys) {
    Polygon2 part;
    for (const int i : poly) part.push_back(v[i]);
    out.push_back(std::move(part));
  }
  return out;
}

}  // namespace covnav::collision
