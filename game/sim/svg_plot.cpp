#include "svg_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace skitter::sim {
namespace {

std::string escape(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", v);
  return buffer;
}

struct Range {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void include(double v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  // A non-empty, finite span, widened when all values are equal.
  void settle() {
    if (!(lo <= hi)) {
      lo = 0.0;
      hi = 1.0;
    }
    if (hi - lo < 1e-12 * std::max(1.0, std::abs(hi))) {
      lo -= 0.5;
      hi += 0.5;
    }
  }
};

// A "nice" tick step (1, 2 or 5 times a power of ten) giving about five ticks over the range.
double tick_step(const Range& range) {
  const double raw = (range.hi - range.lo) / 5.0;
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  const double m = raw / power;
  return power * (m < 1.5 ? 1.0 : m < 3.5 ? 2.0 : m < 7.5 ? 5.0 : 10.0);
}

}  // namespace

void write_svg_plot(std::ostream& out, const SvgPlot& plot) {
  const double left = 70, right = 150, top = 40, bottom = 55;
  const double w = plot.width, h = plot.height;
  const double plot_w = w - left - right, plot_h = h - top - bottom;

  Range xr, yr;
  for (const double v : plot.x) xr.include(v);
  for (const SvgSeries& s : plot.series) {
    for (const double v : s.values) yr.include(v);
  }
  xr.settle();
  yr.settle();
  const double pad = 0.05 * (yr.hi - yr.lo);
  yr.lo -= pad;
  yr.hi += pad;
  const auto px = [&](double x) { return left + (x - xr.lo) / (xr.hi - xr.lo) * plot_w; };
  const auto py = [&](double y) { return top + (yr.hi - y) / (yr.hi - yr.lo) * plot_h; };

  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << plot.width << "\" height=\""
      << plot.height << "\" viewBox=\"0 0 " << plot.width << " " << plot.height << "\">\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      << "<text x=\"" << number(left + plot_w / 2) << "\" y=\"24\" text-anchor=\"middle\" "
      << "font-family=\"sans-serif\" font-size=\"15\">" << escape(plot.title) << "</text>\n";

  // Grid and tick labels.
  out << "<g font-family=\"sans-serif\" font-size=\"11\" fill=\"#333\">\n";
  const double xs = tick_step(xr);
  for (double t = std::ceil(xr.lo / xs) * xs; t <= xr.hi + 1e-9 * xs; t += xs) {
    out << "<line x1=\"" << number(px(t)) << "\" y1=\"" << number(top) << "\" x2=\""
        << number(px(t)) << "\" y2=\"" << number(top + plot_h) << "\" stroke=\"#e5e5e5\"/>\n"
        << "<text x=\"" << number(px(t)) << "\" y=\"" << number(top + plot_h + 16)
        << "\" text-anchor=\"middle\">" << number(std::abs(t) < 1e-12 * xs ? 0.0 : t)
        << "</text>\n";
  }
  const double ys = tick_step(yr);
  for (double v = std::ceil(yr.lo / ys) * ys; v <= yr.hi + 1e-9 * ys; v += ys) {
    out << "<line x1=\"" << number(left) << "\" y1=\"" << number(py(v)) << "\" x2=\""
        << number(left + plot_w) << "\" y2=\"" << number(py(v)) << "\" stroke=\"#e5e5e5\"/>\n"
        << "<text x=\"" << number(left - 6) << "\" y=\"" << number(py(v) + 4)
        << "\" text-anchor=\"end\">" << number(std::abs(v) < 1e-12 * ys ? 0.0 : v) << "</text>\n";
  }
  out << "</g>\n";

  // Axes and their labels.
  out << "<rect x=\"" << number(left) << "\" y=\"" << number(top) << "\" width=\"" << number(plot_w)
      << "\" height=\"" << number(plot_h) << "\" fill=\"none\" stroke=\"black\"/>\n"
      << "<text class=\"x-label\" x=\"" << number(left + plot_w / 2) << "\" y=\"" << number(h - 12)
      << "\" text-anchor=\"middle\" font-family=\"sans-serif\" "
      << "font-size=\"13\">" << escape(plot.x_label) << "</text>\n"
      << "<text class=\"y-label\" x=\"18\" y=\"" << number(top + plot_h / 2)
      << "\" text-anchor=\"middle\" font-family=\"sans-serif\" font-size=\"13\" "
      << "transform=\"rotate(-90 18 " << number(top + plot_h / 2) << ")\">" << escape(plot.y_label)
      << "</text>\n";

  // Series and legend.
  for (std::size_t k = 0; k < plot.series.size(); ++k) {
    const SvgSeries& s = plot.series[k];
    out << "<polyline fill=\"none\" stroke=\"" << escape(s.color)
        << "\" stroke-width=\"1.5\" points=\"";
    const std::size_t n = std::min(plot.x.size(), s.values.size());
    for (std::size_t i = 0; i < n; ++i) {
      if (!std::isfinite(plot.x[i]) || !std::isfinite(s.values[i])) continue;
      out << number(px(plot.x[i])) << "," << number(py(s.values[i])) << " ";
    }
    out << "\"/>\n";
    const double ly = top + 20 + 20 * static_cast<double>(k);
    out << "<line x1=\"" << number(left + plot_w + 15) << "\" y1=\"" << number(ly) << "\" x2=\""
        << number(left + plot_w + 40) << "\" y2=\"" << number(ly) << "\" stroke=\""
        << escape(s.color) << "\" stroke-width=\"2\"/>\n"
        << "<text x=\"" << number(left + plot_w + 46) << "\" y=\"" << number(ly + 4)
        << "\" font-family=\"sans-serif\" font-size=\"12\">" << escape(s.label) << "</text>\n";
  }
  out << "</svg>\n";
}

}  // namespace skitter::sim
