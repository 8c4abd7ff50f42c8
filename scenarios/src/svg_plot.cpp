#include "svg_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "covnav/core/error.h"

namespace covnav::scenarios::detail {

namespace {
const char* kColors[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd",
                         "#8c564b", "#e377c2", "#17becf", "#7f7f7f", "#bcbd22"};

std::string esc(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '<')
      o += "&lt;";
    else if (c == '>')
      o += "&gt;";
    else if (c == '&')
      o += "&amp;";
    else
      o += c;
  }
  return o;
}

const char* seriesColor(const LineSeries& s, std::size_t i) {
  if (s.color >= 0) return kColors[s.color % 10];
  return s.dashed ? "black" : kColors[i % 10];
}

double niceStep(double range) {
  const double raw = range / 5.0;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0}) {
    if (raw <= m * mag) return m * mag;
  }
  return 10.0 * mag;
}
/// Where one panel draws: its data ranges (log10 on a log axis) and its plot box in pixels.
struct Frame {
  const LinePanel& panel;
  double x_min, x_max, y_min, y_max;  ///< the data ranges, log10 on a log axis
  double x0, x1, y0, y1;              ///< the plot box: x0 left, x1 right, y0 bottom, y1 top
  double tx(double x) const { return panel.x_log ? std::log10(x) : x; }
  double ty(double y) const { return panel.y_log ? std::log10(y) : y; }
  bool drawable(double x, double y) const {
    return (!panel.x_log || x > 0) && (!panel.y_log || y > 0) && std::isfinite(x) &&
           std::isfinite(y);
  }
  double sx(double x) const { return x0 + (x - x_min) / (x_max - x_min) * (x1 - x0); }
  double sy(double y) const { return y0 - (y - y_min) / (y_max - y_min) * (y0 - y1); }
  /// A data point's pixel coordinates, clamped to the box.
  double px(double x) const { return sx(std::clamp(tx(x), x_min, x_max)); }
  double py(double y) const { return sy(std::clamp(ty(y), y_min, y_max)); }
};

constexpr double kPanelW = 440, kPanelH = 330;

/// The panel's frame: the fixed ranges, or the data's (a 5 % pad on an automatic y range).
Frame frameOf(const LinePanel& panel, double ox) {
  const double ml = 60, mr = 20, mt = 50, mb = 50;
  Frame f{panel, 0, 0, 0, 0, ox + ml, ox + kPanelW - mr, mt + kPanelH - mb - 20, mt};
  f.x_min = panel.x_fixed ? f.tx(panel.x_min) : 1e300;
  f.x_max = panel.x_fixed ? f.tx(panel.x_max) : -1e300;
  f.y_min = panel.y_auto ? 1e300 : f.ty(panel.y_min);
  f.y_max = panel.y_auto ? -1e300 : f.ty(panel.y_max);
  for (const auto& s : panel.series) {
    for (std::size_t k = 0; k < s.x.size() && k < s.y.size(); ++k) {
      if (!f.drawable(s.x[k], s.y[k])) continue;
      if (!panel.x_fixed)
        f.x_min = std::min(f.x_min, f.tx(s.x[k])), f.x_max = std::max(f.x_max, f.tx(s.x[k]));
      if (panel.y_auto)
        f.y_min = std::min(f.y_min, f.ty(s.y[k])), f.y_max = std::max(f.y_max, f.ty(s.y[k]));
    }
  }
  if (!(f.x_max > f.x_min)) f.x_min = 0, f.x_max = 1;
  if (!(f.y_max > f.y_min)) f.y_max = f.y_min + 1;
  if (panel.y_auto) {
    const double pad = 0.05 * (f.y_max - f.y_min);
    f.y_min -= pad;
    f.y_max += pad;
  }
  return f;
}

/// The panel's title, box, grid, tick labels and axis labels.
void drawAxes(const Frame& f, double ox, std::ostringstream& os) {
  const LinePanel& panel = f.panel;
  os << "<text x='" << (f.x0 + f.x1) / 2 << "' y='" << f.y1 - 10
     << "' text-anchor='middle' font-size='13'>" << esc(panel.title) << "</text>\n";
  os << "<rect x='" << f.x0 << "' y='" << f.y1 << "' width='" << f.x1 - f.x0 << "' height='"
     << f.y0 - f.y1 << "' fill='none' stroke='black'/>\n";
  auto label = [](bool log, double v) {  // decade ticks read 10^v
    std::ostringstream l;
    l << (log ? std::pow(10.0, v) : v);
    return l.str();
  };
  const double ys = panel.y_log ? std::max(1.0, std::round(niceStep(f.y_max - f.y_min)))
                                : niceStep(f.y_max - f.y_min);
  for (double y = std::ceil(f.y_min / ys) * ys; y <= f.y_max + 1e-9; y += ys) {
    os << "<line x1='" << f.x0 << "' x2='" << f.x1 << "' y1='" << f.sy(y) << "' y2='" << f.sy(y)
       << "' stroke='#ddd'/><text x='" << f.x0 - 5 << "' y='" << f.sy(y) + 4
       << "' text-anchor='end'>" << label(panel.y_log, y) << "</text>\n";
  }
  const double xs = panel.x_log ? std::max(1.0, std::round(niceStep(f.x_max - f.x_min)))
                                : niceStep(f.x_max - f.x_min);
  for (double x = std::ceil(f.x_min / xs) * xs; x <= f.x_max + 1e-9; x += xs) {
    os << "<text x='" << f.sx(x) << "' y='" << f.y0 + 15 << "' text-anchor='middle'>"
       << label(panel.x_log, x) << "</text>\n";
  }
  os << "<text x='" << (f.x0 + f.x1) / 2 << "' y='" << f.y0 + 33 << "' text-anchor='middle'>"
     << esc(panel.x_label) << "</text>\n";
  os << "<text transform='translate(" << ox + 15 << "," << (f.y0 + f.y1) / 2
     << ") rotate(-90)' text-anchor='middle'>" << esc(panel.y_label) << "</text>\n";
}

/// One series: its polyline, interval bars and markers.
void drawSeries(const Frame& f, const LineSeries& s, const char* color, std::ostringstream& os) {
  if (s.line) {
    os << "<polyline fill='none' stroke='" << color << "' stroke-width='1.8'"
       << (s.dashed ? " stroke-dasharray='6,4'" : "") << " points='";
    for (std::size_t k = 0; k < s.x.size() && k < s.y.size(); ++k) {
      if (!f.drawable(s.x[k], s.y[k])) continue;
      os << f.px(s.x[k]) << "," << f.py(s.y[k]) << " ";
    }
    os << "'/>\n";
  }
  for (std::size_t k = 0; k < s.x.size() && k < s.y_lo.size() && k < s.y_hi.size(); ++k) {
    if (!f.drawable(s.x[k], s.y_lo[k]) || !f.drawable(s.x[k], s.y_hi[k])) continue;
    os << "<line x1='" << f.px(s.x[k]) << "' y1='" << f.py(s.y_lo[k]) << "' x2='" << f.px(s.x[k])
       << "' y2='" << f.py(s.y_hi[k]) << "' stroke='" << color << "' stroke-width='1.5'/>\n";
  }
  for (std::size_t k = 0; s.markers && k < s.x.size() && k < s.y.size(); ++k) {
    if (!f.drawable(s.x[k], s.y[k])) continue;
    const bool open = k < s.hollow.size() && s.hollow[k];
    os << "<circle cx='" << f.px(s.x[k]) << "' cy='" << f.py(s.y[k]) << "' r='3' fill='"
       << (open ? "white" : color) << "' stroke='" << color << "' stroke-width='1.5'/>\n";
  }
}

/// The legend on top of the lines, on a translucent box as wide as its longest label (about
/// 6.5 px per character at font size 12), within the panel.
void drawLegend(const Frame& f, std::ostringstream& os) {
  const LinePanel& panel = f.panel;
  std::size_t longest = 0;
  for (const auto& s : panel.series) longest = std::max(longest, s.label.size());
  const double lw = std::min(f.x1 - f.x0 - 10, std::max(150.0, 32 + 6.5 * double(longest)));
  const double lx = f.x1 - lw - 5;
  os << "<rect x='" << lx << "' y='" << f.y1 + 3 << "' width='" << lw << "' height='"
     << 15 * panel.series.size() + 6 << "' fill='white' fill-opacity='0.85' stroke='#ccc'/>\n";
  for (std::size_t i = 0; i < panel.series.size(); ++i) {
    const auto& s = panel.series[i];
    const char* color = seriesColor(s, i);
    const double ly = f.y1 + 14 + 15 * static_cast<double>(i);
    os << "<line x1='" << lx + 5 << "' x2='" << lx + 25 << "' y1='" << ly - 4 << "' y2='" << ly - 4
       << "' stroke='" << color << "' stroke-width='2'"
       << (s.dashed ? " stroke-dasharray='6,4'" : "") << "/><text x='" << lx + 30 << "' y='" << ly
       << "'>" << esc(s.label) << "</text>\n";
  }
}

}  // namespace

std::string renderSvg(const std::vector<LinePanel>& panels, const std::string& title,
                      const std::vector<std::string>& notes) {
  // As wide as the panels, and as their title and notes (about 8 and 6.5 px per character).
  double width = kPanelW * static_cast<double>(std::max<std::size_t>(panels.size(), 1));
  width = std::max(width, 20 + 8.0 * static_cast<double>(title.size()));
  for (const auto& note : notes)
    width = std::max(width, 20 + 6.5 * static_cast<double>(note.size()));
  const double height =
      kPanelH + 30 + 15 * static_cast<double>(notes.size()) + (notes.empty() ? 0 : 6);
  std::ostringstream os;
  os.precision(6);
  os << "<svg xmlns='http://www.w3.org/2000/svg' width='" << width << "' height='" << height
     << "' font-family='sans-serif' font-size='12'>\n"
     << "<rect width='100%' height='100%' fill='white'/>\n"
     << "<text x='" << width / 2 << "' y='20' text-anchor='middle' font-size='15'>" << esc(title)
     << "</text>\n";
  for (std::size_t p = 0; p < panels.size(); ++p) {
    const double ox = kPanelW * static_cast<double>(p);
    const Frame f = frameOf(panels[p], ox);
    drawAxes(f, ox, os);
    for (std::size_t i = 0; i < panels[p].series.size(); ++i)
      drawSeries(f, panels[p].series[i], seriesColor(panels[p].series[i], i), os);
    drawLegend(f, os);
  }
  for (std::size_t i = 0; i < notes.size(); ++i)
    os << "<text x='10' y='" << kPanelH + 30 + 15 * static_cast<double>(i) << "'>" << esc(notes[i])
       << "</text>\n";
  os << "</svg>\n";
  return os.str();
}

}  // namespace covnav::scenarios::detail
