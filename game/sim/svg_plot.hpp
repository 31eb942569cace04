#pragma once
// A minimal line-plot writer: a few series against one shared x axis, with labelled axes, tick
// values and a legend, as a standalone SVG document. Enough for the response figures (input and
// output against time, as in the thesis's figures 5.1 and 5.2).

#include <ostream>
#include <string>
#include <vector>

namespace skitter::sim {

struct SvgSeries {
  std::string label;           // shown in the legend
  std::string color;           // any SVG colour, e.g. "#1f77b4"
  std::vector<double> values;  // one per x sample; non-finite values are skipped
};

struct SvgPlot {
  std::string title;
  std::string x_label;
  std::string y_label;
  std::vector<double> x;
  std::vector<SvgSeries> series;
  int width = 800;
  int height = 450;
};

// Writes plot as an SVG document. Text is XML-escaped.
void write_svg_plot(std::ostream& out, const SvgPlot& plot);

}  // namespace skitter::sim
