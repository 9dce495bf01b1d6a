#pragma once
// The geometry of the descriptor plot of `groovenet features --plot`: one panel per chosen
// descriptor, each scaled to its own range, long files decimated to each bucket's min and max.
// Computed once here and drawn by two renderers (svg_plot: text, png_plot: cairo), so that the
// SVG and the PNG of a file show the same chart.
#include "file_descriptors.hpp"

#include <string>
#include <utility>
#include <vector>

namespace groovenet::cli {

struct ChartPanel {
  std::string label;                               // "name [lo, hi]"
  double label_x = 0, label_y = 0;                 // text baseline start
  double x = 0, y = 0, width = 0, height = 0;      // the frame; y grows downwards
  std::vector<std::pair<double, double>> points;   // the polyline, in chart pixels
};

struct DescriptorChart {
  double width = 0, height = 0;
  std::vector<ChartPanel> panels;
  std::string footer;  // frames, rate and duration
  double footer_x = 0, footer_y = 0;
  double font_size = 12;
};

// names: descriptor names from DescriptorConfig::names(); throws naming an unknown one.
DescriptorChart layout_descriptor_chart(const DescriptorTable& table, const std::vector<std::string>& names);

}  // namespace groovenet::cli
