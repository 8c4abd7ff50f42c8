#pragma once

#include <Eigen/Core>
#include <vector>

namespace covnav::collision {

/// A polygon as its vertices in order, metres.
using Polygon2 = std::vector<Eigen::Vector2d>;

/// Twice the signed area (positive for counter-clockwise order).
double signedArea2(const Polygon2& polygon);

/// True when the polygon is convex (no reflex vertex, either orientation; collinear vertices
/// allowed).
bool isConvex(const Polygon2& polygon);

/// Splits a simple polygon into convex parts, each counter-clockwise: ear-clipping triangulation
/// followed by Hertel-Mehlhorn merging (Hertel and Mehlhorn, "Fast triangulation of simple
/// polygons", FCT 1983), which removes every diagonal whose removal keeps both sides convex (at
/// most 4x the minimal number of parts). Duplicate and collinear vertices are
/// dropped first; a convex input comes back as one part. Throws covnav::Error for fewer than three
/// distinct vertices, zero area or a self-intersecting outline.
std::vector<Polygon2> decomposeConvex(const Polygon2& polygon);

}  // namespace covnav::collision
