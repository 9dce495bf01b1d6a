#include "descriptor_chart.hpp"

#include "util/error.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace groovenet::cli {

DescriptorChart layout_descriptor_chart(const DescriptorTable& table, const std::vector<std::string>& names) {
  const auto all = DescriptorConfig::names();
  std::vector<std::size_t> columns;
  for (const auto& name : names) {
    const auto it = std::find(all.begin(), all.end(), name);
    if (it == all.end()) throw Error("--plot-descriptors: unknown descriptor '" + name + "'");
    columns.push_back(std::size_t(it - all.begin()));
  }
  const double panel = 120, left = 170, right = 20;
  DescriptorChart chart;
  chart.width = 1200;
  chart.height = panel * double(columns.size()) + 30;
  const std::size_t frames = table.frame_count();
  const std::size_t dim = table.dimension();
  // At most ~2 points per pixel: long files are decimated by taking each bucket's min and max.
  const std::size_t buckets = std::max<std::size_t>(1, std::min<std::size_t>(frames, 1000));
  for (std::size_t p = 0; p < columns.size(); ++p) {
    const std::size_t d = columns[p];
    float lo = INFINITY, hi = -INFINITY;
    for (std::size_t k = 0; k < frames; ++k) {
      lo = std::min(lo, table.frames[k * dim + d]);
      hi = std::max(hi, table.frames[k * dim + d]);
    }
    if (!(hi > lo)) hi = lo + 1;  // a constant (or empty) series sits on the panel's floor
    ChartPanel out;
    out.x = left;
    out.y = double(p) * panel + 10;
    out.width = chart.width - left - right;
    out.height = panel - 25;
    out.label_x = 5;
    out.label_y = out.y + out.height / 2;
    char label[160];
    std::snprintf(label, sizeof label, "%s [%.4g, %.4g]", all[d].c_str(), double(lo), double(hi));
    out.label = label;
    for (std::size_t b = 0; b < buckets && frames > 0; ++b) {
      const std::size_t begin = b * frames / buckets, end = std::max(begin + 1, (b + 1) * frames / buckets);
      float bmin = INFINITY, bmax = -INFINITY;
      for (std::size_t k = begin; k < end; ++k) {
        bmin = std::min(bmin, table.frames[k * dim + d]);
        bmax = std::max(bmax, table.frames[k * dim + d]);
      }
      const double x = out.x + out.width * double(b) / double(std::max<std::size_t>(1, buckets - 1));
      for (float v : {bmin, bmax}) {
        out.points.emplace_back(x, out.y + out.height - out.height * (double(v) - lo) / (double(hi) - lo));
      }
    }
    chart.panels.push_back(std::move(out));
  }
  char footer[128];
  std::snprintf(footer, sizeof footer, "%zu frames at %g fps (%.1f s)", frames, table.config.fps,
                double(frames) / table.config.fps);
  chart.footer = footer;
  chart.footer_x = left;
  chart.footer_y = panel * double(columns.size()) + 20;
  return chart;
}

}  // namespace groovenet::cli
