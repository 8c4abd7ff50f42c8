#pragma once

#include <string>
#include <utility>
#include <vector>

namespace covnav::scenarios::detail {

/// A minimal SVG chart (no dependency): series of lines and/or points over a shared x axis, with
/// optional vertical interval bars, dashed reference lines, axis ticks, a legend and notes under
/// the panels. The one chart writer of the library: the predictor reports' figures and the
/// closed-loop report's plots.
struct LineSeries {
  LineSeries() = default;
  LineSeries(std::string label_, std::vector<double> x_, std::vector<double> y_,
             bool dashed_ = false, bool markers_ = false)
      : label(std::move(label_)),
        x(std::move(x_)),
        y(std::move(y_)),
        dashed(dashed_),
        markers(markers_) {}
  std::string label;
  std::vector<double> x, y;
  bool dashed = false;   ///< a reference line: dashed, black unless `color` is set
  bool markers = false;  ///< also draw a dot at every point
  bool line = true;      ///< draw the polyline through the points (false: points only)
  /// Optional vertical bars from y_lo[k] to y_hi[k] at x[k] (both as long as x, or empty).
  std::vector<double> y_lo, y_hi;
  /// Optional, as long as x: a point drawn as an open circle (e.g. a count of zero).
  std::vector<bool> hollow;
  /// Palette index (0-9), so that one method keeps its colour across panels; -1: by position.
  int color = -1;
};

struct LinePanel {
  std::string title, x_label, y_label;
  std::vector<LineSeries> series;
  double y_min = 0.0, y_max = 1.0;  ///< fixed y range; set y_auto to fit the data instead
  bool y_auto = false;
  /// A fixed x range (x_fixed); by default the data's. With x_log, x_min > 0.
  double x_min = 0.0, x_max = 1.0;
  bool x_fixed = false;
  /// Logarithmic axes (decade ticks); points with a non-positive coordinate are left out. With
  /// y_log, a fixed y range is given by y_min > 0 and y_max.
  bool x_log = false, y_log = false;
};

/// Renders panels side by side into one SVG document; `notes` are lines of text under them.
std::string renderSvg(const std::vector<LinePanel>& panels, const std::string& title,
                      const std::vector<std::string>& notes = {});

}  // namespace covnav::scenarios::detail
