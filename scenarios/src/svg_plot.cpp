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
}  // namespace

std::string renderSvg(const std::vector<LinePanel>& panels, const std::string& title,
                      const std::vector<std::string>& notes) {
  const double pw = 440, ph = 330, ml = 60, mr = 20, mt = 50, mb = 50;
  // As wide as the panels, and as their title and notes (about 8 and 6.5 px per character).
  double width = pw * static_cast<double>(std::max<std::size_t>(panels.size(), 1));
  width = std::max(width, 20 + 8.0 * static_cast<double>(title.size()));
  for (const auto& note : notes)
    width = std::max(width, 20 + 6.5 * static_cast<double>(note.size()));
  const double height = ph + 30 + 15 * static_cast<double>(notes.size()) + (notes.empty() ? 0 : 6);
  std::ostringstream os;
  os.precision(6);
  os << "<svg xmlns='http://www.w3.org/2000/svg' width='" << width << "' height='" << height
     << "' font-family='sans-serif' font-size='12'>\n"
     << "<rect width='100%' height='100%' fill='white'/>\n"
     << "<text x='" << width / 2 << "' y='20' text-anchor='middle' font-size='15'>" << esc(title)
     << "</text>\n";
  for (std::size_t p = 0; p < panels.size(); ++p) {
    const auto& panel = panels[p];
    const double ox = pw * static_cast<double>(p);
    // On a log axis every coordinate below is log10 of the value.
    auto tx = [&](double x) { return panel.x_log ? std::log10(x) : x; };
    auto ty = [&](double y) { return panel.y_log ? std::log10(y) : y; };
    auto drawable = [&](double x, double y) {
      return (!panel.x_log || x > 0) && (!panel.y_log || y > 0) && std::isfinite(x) &&
             std::isfinite(y);
    };
    double x_min = panel.x_fixed ? tx(panel.x_min) : 1e300;
    double x_max = panel.x_fixed ? tx(panel.x_max) : -1e300;
    double y_min = ty(panel.y_min), y_max = ty(panel.y_max);
    if (panel.y_auto) {
      y_min = 1e300;
      y_max = -1e300;
    }
    for (const auto& s : panel.series) {
      for (std::size_t k = 0; k < s.x.size() && k < s.y.size(); ++k) {
        if (!drawable(s.x[k], s.y[k])) continue;
        if (!panel.x_fixed)
          x_min = std::min(x_min, tx(s.x[k])), x_max = std::max(x_max, tx(s.x[k]));
        if (panel.y_auto) y_min = std::min(y_min, ty(s.y[k])), y_max = std::max(y_max, ty(s.y[k]));
      }
    }
    if (!(x_max > x_min)) x_min = 0, x_max = 1;
    if (!(y_max > y_min)) y_max = y_min + 1;
    if (panel.y_auto) {
      const double pad = 0.05 * (y_max - y_min);
      y_min -= pad;
      y_max += pad;
    }
    const double x0 = ox + ml, x1 = ox + pw - mr, y0 = mt + ph - mb - 20, y1 = mt;
    auto sx = [&](double x) { return x0 + (x - x_min) / (x_max - x_min) * (x1 - x0); };
    auto sy = [&](double y) { return y0 - (y - y_min) / (y_max - y_min) * (y0 - y1); };
    os << "<text x='" << (x0 + x1) / 2 << "' y='" << y1 - 10
       << "' text-anchor='middle' font-size='13'>" << esc(panel.title) << "</text>\n";
    os << "<rect x='" << x0 << "' y='" << y1 << "' width='" << x1 - x0 << "' height='" << y0 - y1
       << "' fill='none' stroke='black'/>\n";
    auto label = [](bool log, double v) {  // decade ticks read 10^v
      std::ostringstream l;
      l << (log ? std::pow(10.0, v) : v);
      return l.str();
    };
    const double ys =
        panel.y_log ? std::max(1.0, std::round(niceStep(y_max - y_min))) : niceStep(y_max - y_min);
    for (double y = std::ceil(y_min / ys) * ys; y <= y_max + 1e-9; y += ys) {
      os << "<line x1='" << x0 << "' x2='" << x1 << "' y1='" << sy(y) << "' y2='" << sy(y)
         << "' stroke='#ddd'/><text x='" << x0 - 5 << "' y='" << sy(y) + 4 << "' text-anchor='end'>"
         << label(panel.y_log, y) << "</text>\n";
    }
    const double xs =
        panel.x_log ? std::max(1.0, std::round(niceStep(x_max - x_min))) : niceStep(x_max - x_min);
    for (double x = std::ceil(x_min / xs) * xs; x <= x_max + 1e-9; x += xs) {
      os << "<text x='" << sx(x) << "' y='" << y0 + 15 << "' text-anchor='middle'>"
         << label(panel.x_log, x) << "</text>\n";
    }
    os << "<text x='" << (x0 + x1) / 2 << "' y='" << y0 + 33 << "' text-anchor='middle'>"
       << esc(panel.x_label) << "</text>\n";
    os << "<text transform='translate(" << ox + 15 << "," << (y0 + y1) / 2
       << ") rotate(-90)' text-anchor='middle'>" << esc(panel.y_label) << "</text>\n";
    for (std::size_t i = 0; i < panel.series.size(); ++i) {
      const auto& s = panel.series[i];
      const char* color = seriesColor(s, i);
      const auto px = [&](std::size_t k) { return sx(std::clamp(tx(s.x[k]), x_min, x_max)); };
      const auto py = [&](double y) { return sy(std::clamp(ty(y), y_min, y_max)); };
      if (s.line) {
        os << "<polyline fill='none' stroke='" << color << "' stroke-width='1.8'"
           << (s.dashed ? " stroke-dasharray='6,4'" : "") << " points='";
        for (std::size_t k = 0; k < s.x.size() && k < s.y.size(); ++k) {
          if (!drawable(s.x[k], s.y[k])) continue;
          os << px(k) << "," << py(s.y[k]) << " ";
        }
        os << "'/>\n";
      }
      for (std::size_t k = 0; k < s.x.size() && k < s.y_lo.size() && k < s.y_hi.size(); ++k) {
        if (!drawable(s.x[k], s.y_lo[k]) || !drawable(s.x[k], s.y_hi[k])) continue;
        os << "<line x1='" << px(k) << "' y1='" << py(s.y_lo[k]) << "' x2='" << px(k) << "' y2='"
           << py(s.y_hi[k]) << "' stroke='" << color << "' stroke-width='1.5'/>\n";
      }
      for (std::size_t k = 0; s.markers && k < s.x.size() && k < s.y.size(); ++k) {
        if (!drawable(s.x[k], s.y[k])) continue;
        const bool open = k < s.hollow.size() && s.hollow[k];
        os << "<circle cx='" << px(k) << "' cy='" << py(s.y[k]) << "' r='3' fill='"
           << (open ? "white" : color) << "' stroke='" << color << "' stroke-width='1.5'/>\n";
      }
    }
    // Legend on top of the lines, on a translucent box as wide as its longest label (about 6.5
    // px per character at font size 12), within the panel.
    std::size_t longest = 0;
    for (const auto& s : panel.series) longest = std::max(longest, s.label.size());
    const double lw = std::min(x1 - x0 - 10, std::max(150.0, 32 + 6.5 * double(longest)));
    const double lx = x1 - lw - 5;
    os << "<rect x='" << lx << "' y='" << y1 + 3 << "' width='" << lw << "' height='"
       << 15 * panel.series.size() + 6 << "' fill='white' fill-opacity='0.85' stroke='#ccc'/>\n";
    for (std::size_t i = 0; i < panel.series.size(); ++i) {
      const auto& s = panel.series[i];
      const char* color = seriesColor(s, i);
      const double ly = y1 + 14 + 15 * static_cast<double>(i);
      os << "<line x1='" << lx + 5 << "' x2='" << lx + 25 << "' y1='" << ly - 4 << "' y2='"
         << ly - 4 << "' stroke='" << color << "' stroke-width='2'"
         << (s.dashed ? " stroke-dasharray='6,4'" : "") << "/><text x='" << lx + 30 << "' y='" << ly
         << "'>" << esc(s.label) << "</text>\n";
    }
  }
  for (std::size_t i = 0; i < notes.size(); ++i)
    os << "<text x='10' y='" << ph + 30 + 15 * static_cast<double>(i) << "'>" << esc(notes[i])
       << "</text>\n";
  os << "</svg>\n";
  return os.str();
}

}  // namespace covnav::scenarios::detail
