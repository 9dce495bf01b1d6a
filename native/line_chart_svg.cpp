#include "line_chart_svg.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace groovenet::cli {
namespace {
std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", value);
  return text;
}

std::string escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '<') out += "&lt;"; else if (c == '>') out += "&gt;"; else if (c == '&') out += "&amp;"; else out += c;
  }
  return out;
}
}  // namespace

std::string line_chart_svg(const std::string& title, const std::string& x_label, const std::vector<ChartSeries>& series) {
  const int width = 720, panel = 150, left = 70, right = 20, top = 40;
  const int height = top + int(series.size()) * (panel + 30) + 30;
  std::string svg = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + std::to_string(width) + "\" height=\"" +
                    std::to_string(height) + "\" font-family=\"sans-serif\" font-size=\"12\">\n";
  svg += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  svg += "<text x=\"" + std::to_string(left) + "\" y=\"24\" font-size=\"16\">" + escape(title) + "</text>\n";
  for (std::size_t s = 0; s < series.size(); ++s) {
    const ChartSeries& line = series[s];
    const int y0 = top + int(s) * (panel + 30) + 10;
    double xmin = 0, xmax = 1, ymin = 0, ymax = 1;
    bool any = false;
    for (std::size_t i = 0; i < line.x.size() && i < line.y.size(); ++i) {
      if (!std::isfinite(line.y[i])) continue;
      if (!any) { xmin = xmax = line.x[i]; ymin = ymax = line.y[i]; any = true; }
      xmin = std::min(xmin, line.x[i]); xmax = std::max(xmax, line.x[i]);
      ymin = std::min(ymin, line.y[i]); ymax = std::max(ymax, line.y[i]);
    }
    if (xmax <= xmin) xmax = xmin + 1;
    if (ymax <= ymin) { ymax += 0.5 * std::max(1e-9, std::abs(ymax)); ymin -= 0.5 * std::max(1e-9, std::abs(ymin)); }
    const double plot_w = width - left - right;
    auto px = [&](double x) { return left + (x - xmin) / (xmax - xmin) * plot_w; };
    auto py = [&](double y) { return y0 + panel - (y - ymin) / (ymax - ymin) * panel; };
    svg += "<rect x=\"" + std::to_string(left) + "\" y=\"" + std::to_string(y0) + "\" width=\"" + number(plot_w) + "\" height=\"" +
           std::to_string(panel) + "\" fill=\"none\" stroke=\"#999\"/>\n";
    const std::string last = line.y.empty() ? "" : " (last " + number(line.y.back()) + ")";
    svg += "<text x=\"" + std::to_string(left + 6) + "\" y=\"" + std::to_string(y0 + 16) + "\">" + escape(line.name + last) + "</text>\n";
    svg += "<text x=\"" + std::to_string(left - 6) + "\" y=\"" + std::to_string(y0 + 10) + "\" text-anchor=\"end\">" + number(ymax) + "</text>\n";
    svg += "<text x=\"" + std::to_string(left - 6) + "\" y=\"" + std::to_string(y0 + panel) + "\" text-anchor=\"end\">" + number(ymin) + "</text>\n";
    svg += "<text x=\"" + std::to_string(left) + "\" y=\"" + std::to_string(y0 + panel + 16) + "\">" + number(xmin) + "</text>\n";
    svg += "<text x=\"" + std::to_string(width - right) + "\" y=\"" + std::to_string(y0 + panel + 16) + "\" text-anchor=\"end\">" +
           number(xmax) + " " + escape(x_label) + "</text>\n";
    std::string points;
    for (std::size_t i = 0; i < line.x.size() && i < line.y.size(); ++i) {
      if (!std::isfinite(line.y[i])) continue;
      points += number(px(line.x[i])) + "," + number(py(line.y[i])) + " ";
    }
    svg += "<polyline fill=\"none\" stroke=\"#1769aa\" stroke-width=\"1.5\" points=\"" + points + "\"/>\n";
  }
  svg += "</svg>\n";
  return svg;
}

}  // namespace groovenet::cli
