#include "svg_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace swingfree::cli {

namespace {

constexpr double kWidth = 900.0;
constexpr double kPanelHeight = 260.0;
constexpr double kTitleHeight = 40.0;
constexpr double kLeft = 80.0;    // room for the y ticks and label
constexpr double kRight = 180.0;  // room for the legend
constexpr double kTop = 30.0;     // panel title
constexpr double kBottom = 45.0;  // x ticks and label

struct Interval {
  double lo{std::numeric_limits<double>::infinity()};
  double hi{-std::numeric_limits<double>::infinity()};
  void include(double v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  // A usable span even for empty or constant data.
  void widen() {
    if (!(lo <= hi)) lo = 0.0, hi = 1.0;
    if (hi - lo < 1e-12 * std::max(1.0, std::abs(hi))) lo -= 0.5, hi += 0.5;
  }
};

// A tick step of 1, 2 or 5 times a power of ten giving about `target` ticks over the span.
double nice_step(double span, int target) {
  const double raw = span / target;
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0}) {
    if (m * power >= raw) return m * power;
  }
  return 10.0 * power;
}

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", std::abs(v) < 1e-12 ? 0.0 : v);
  return buf;
}

std::string escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '&': out += "&amp;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

// Maps data coordinates into one panel's plot area.
struct Frame {
  Interval x, y;
  double left, top, width, height;
  double px(double v) const { return left + (v - x.lo) / (x.hi - x.lo) * width; }
  double py(double v) const { return top + (y.hi - v) / (y.hi - y.lo) * height; }
};

void write_axes(std::ostream& out, const Frame& f, const PlotPanel& panel,
                const std::string& x_label) {
  out << "<rect x=\"" << f.left << "\" y=\"" << f.top << "\" width=\"" << f.width
      << "\" height=\"" << f.height << "\" fill=\"none\" stroke=\"#444\"/>\n";
  const double xs = nice_step(f.x.hi - f.x.lo, 10), ys = nice_step(f.y.hi - f.y.lo, 6);
  for (double v = std::ceil(f.x.lo / xs) * xs; v <= f.x.hi + 1e-9 * xs; v += xs) {
    out << "<line x1=\"" << f.px(v) << "\" y1=\"" << f.top << "\" x2=\"" << f.px(v) << "\" y2=\""
        << f.top + f.height << "\" stroke=\"#ddd\"/>\n"
        << "<text x=\"" << f.px(v) << "\" y=\"" << f.top + f.height + 16
        << "\" text-anchor=\"middle\">" << number(v) << "</text>\n";
  }
  for (double v = std::ceil(f.y.lo / ys) * ys; v <= f.y.hi + 1e-9 * ys; v += ys) {
    out << "<line x1=\"" << f.left << "\" y1=\"" << f.py(v) << "\" x2=\"" << f.left + f.width
        << "\" y2=\"" << f.py(v) << "\" stroke=\"#ddd\"/>\n"
        << "<text x=\"" << f.left - 6 << "\" y=\"" << f.py(v) + 4 << "\" text-anchor=\"end\">"
        << number(v) << "</text>\n";
  }
  out << "<text x=\"" << f.left + f.width / 2 << "\" y=\"" << f.top - 10
      << "\" text-anchor=\"middle\" font-weight=\"bold\">" << escape(panel.title) << "</text>\n"
      << "<text x=\"" << f.left + f.width / 2 << "\" y=\"" << f.top + f.height + 34
      << "\" text-anchor=\"middle\">" << escape(x_label) << "</text>\n"
      << "<text transform=\"translate(" << f.left - 55 << "," << f.top + f.height / 2
      << ") rotate(-90)\" text-anchor=\"middle\">" << escape(panel.y_label) << "</text>\n";
}

void write_series(std::ostream& out, const Frame& f, const PlotSeries& s, int index) {
  out << "<polyline fill=\"none\" stroke=\"" << s.color << "\" stroke-width=\"1.5\""
      << (s.dashed ? " stroke-dasharray=\"6,4\"" : "") << " points=\"";
  for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
    if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
    out << number(f.px(s.x[i])) << ',' << number(f.py(s.y[i])) << ' ';
  }
  out << "\"/>\n";
  const double ly = f.top + 14 + 18 * index, lx = f.left + f.width + 12;
  out << "<line x1=\"" << lx << "\" y1=\"" << ly - 4 << "\" x2=\"" << lx + 24 << "\" y2=\""
      << ly - 4 << "\" stroke=\"" << s.color << "\" stroke-width=\"2\""
      << (s.dashed ? " stroke-dasharray=\"6,4\"" : "") << "/>\n"
      << "<text x=\"" << lx + 30 << "\" y=\"" << ly << "\">" << escape(s.label) << "</text>\n";
}

}  // namespace

void write_svg(std::ostream& out, const PlotFigure& figure) {
  Interval x_range;
  for (const PlotPanel& p : figure.panels) {
    for (const PlotSeries& s : p.series) {
      for (double v : s.x) x_range.include(v);
    }
  }
  x_range.widen();
  const double height = kTitleHeight + kPanelHeight * static_cast<double>(figure.panels.size());
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << kWidth << "\" height=\""
      << height << "\" viewBox=\"0 0 " << kWidth << ' ' << height
      << "\" font-family=\"sans-serif\" font-size=\"12\">\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      << "<text x=\"" << kWidth / 2 << "\" y=\"24\" text-anchor=\"middle\" font-size=\"15\">"
      << escape(figure.title) << "</text>\n";
  for (std::size_t k = 0; k < figure.panels.size(); ++k) {
    const PlotPanel& panel = figure.panels[k];
    Frame f;
    f.x = x_range;
    for (const PlotSeries& s : panel.series) {
      for (double v : s.y) f.y.include(v);
    }
    f.y.widen();
    const double pad = 0.05 * (f.y.hi - f.y.lo);
    f.y.lo -= pad;
    f.y.hi += pad;
    f.left = kLeft;
    f.top = kTitleHeight + kPanelHeight * static_cast<double>(k) + kTop;
    f.width = kWidth - kLeft - kRight;
    f.height = kPanelHeight - kTop - kBottom;
    write_axes(out, f, panel, figure.x_label);
    for (double m : panel.markers_x) {
      out << "<line x1=\"" << f.px(m) << "\" y1=\"" << f.top << "\" x2=\"" << f.px(m)
          << "\" y2=\"" << f.top + f.height << "\" stroke=\"#888\" stroke-dasharray=\"2,3\"/>\n";
    }
    for (std::size_t i = 0; i < panel.series.size(); ++i) {
      write_series(out, f, panel.series[i], static_cast<int>(i));
    }
  }
  out << "</svg>\n";
}

}  // namespace swingfree::cli
