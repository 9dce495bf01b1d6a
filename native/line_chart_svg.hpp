#pragma once
// A small SVG line chart (training curves, evaluation plots): one panel per series, each scaled
// to its own range, with its name, its last value and a labelled x axis.
#include <string>
#include <vector>

namespace groovenet::cli {

struct ChartSeries {
  std::string name;
  std::vector<double> x, y;
};

// Returns the SVG text; the caller writes it (atomically).
std::string line_chart_svg(const std::string& title, const std::string& x_label, const std::vector<ChartSeries>& series);

}  // namespace groovenet::cli
