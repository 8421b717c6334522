// A minimal SVG line-plot writer for the CLI's figures: panels stacked vertically over a shared
// x axis, each with polylines, "nice" ticks, a legend and optional vertical markers. No
// dependency beyond the standard library.
#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace swingfree::cli {

struct PlotSeries {
  std::string label;
  std::string color;  // any SVG color, e.g. "#1f77b4"
  std::vector<double> x;
  std::vector<double> y;  // same length as x
  bool dashed{false};
};

struct PlotPanel {
  std::string title;
  std::string y_label;  // with its unit, e.g. "acceleration (deg/s^2)"
  std::vector<PlotSeries> series;
  std::vector<double> markers_x;  // vertical dotted lines, e.g. the command end tf
};

struct PlotFigure {
  std::string title;
  std::string x_label;
  std::vector<PlotPanel> panels;
};

// Writes a standalone SVG document. Non-finite points are skipped.
void write_svg(std::ostream& out, const PlotFigure& figure);

}  // namespace swingfree::cli
