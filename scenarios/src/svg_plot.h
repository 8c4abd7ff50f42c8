#pragma once

#include <string>
#include <vector>

namespace covnav::scenarios::detail {

/// A minimal SVG line chart (no dependency): several series over a shared x axis, an optional
/// dashed reference line, axis ticks and a legend. Enough for the paper-style figures.
struct LineSeries {
  std::string label;
  std::vector<double> x, y;
  bool dashed = false;
  bool markers = false;  ///< also draw a dot at every point
};

struct LinePanel {
  std::string title, x_label, y_label;
  std::vector<LineSeries> series;
  double y_min = 0.0, y_max = 1.0;  ///< fixed y range; set y_auto to fit the data instead
  bool y_auto = false;
  /// Logarithmic axes (decade ticks); points with a non-positive coordinate are left out. With
  /// y_log, a fixed y range is given by y_min > 0 and y_max.
  bool x_log = false, y_log = false;
};

/// Renders panels side by side into one SVG document.
std::string renderSvg(const std::vector<LinePanel>& panels, const std::string& title);

}  // namespace covnav::scenarios::detail
