#include "svg_plot.hpp"

#include "util/error.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace groovenet::cli {

void write_descriptor_svg(const DescriptorTable& table, const std::vector<std::string>& names,
                          const std::string& path) {
  const auto all = DescriptorConfig::names();
  std::vector<std::size_t> columns;
  for (const auto& name : names) {
    const auto it = std::find(all.begin(), all.end(), name);
    if (it == all.end()) throw Error("--plot-descriptors: unknown descriptor '" + name + "'");
    columns.push_back(std::size_t(it - all.begin()));
  }
  const double width = 1200, panel = 120, left = 170, right = 20;
  const std::size_t frames = table.frame_count();
  // At most ~2 points per pixel: long files are decimated by taking each bucket's min and max.
  const std::size_t buckets = std::max<std::size_t>(1, std::min<std::size_t>(frames, 1000));
  std::ostringstream svg;
  svg << "<svg xmlns='http://www.w3.org/2000/svg' width='" << width << "' height='"
      << panel * double(columns.size()) + 30 << "' font-family='sans-serif' font-size='12'>\n"
      << "<rect width='100%' height='100%' fill='white'/>\n";
  for (std::size_t p = 0; p < columns.size(); ++p) {
    const std::size_t d = columns[p];
    float lo = INFINITY, hi = -INFINITY;
    for (std::size_t k = 0; k < frames; ++k) {
      lo = std::min(lo, table.frames[k * table.dimension() + d]);
      hi = std::max(hi, table.frames[k * table.dimension() + d]);
    }
    if (!(hi > lo)) hi = lo + 1;
    const double top = double(p) * panel + 10, h = panel - 25;
    char label[160];
    std::snprintf(label, sizeof label, "%s [%.4g, %.4g]", all[d].c_str(), double(lo), double(hi));
    svg << "<text x='5' y='" << top + h / 2 << "'>" << label << "</text>\n"
        << "<rect x='" << left << "' y='" << top << "' width='" << width - left - right << "' height='" << h
        << "' fill='none' stroke='#ccc'/>\n<polyline fill='none' stroke='#1f5fa8' stroke-width='1' points='";
    for (std::size_t b = 0; b < buckets && frames > 0; ++b) {
      const std::size_t begin = b * frames / buckets, end = std::max(begin + 1, (b + 1) * frames / buckets);
      float bmin = INFINITY, bmax = -INFINITY;
      for (std::size_t k = begin; k < end; ++k) {
        bmin = std::min(bmin, table.frames[k * table.dimension() + d]);
        bmax = std::max(bmax, table.frames[k * table.dimension() + d]);
      }
      const double x = left + (width - left - right) * double(b) / double(std::max<std::size_t>(1, buckets - 1));
      for (float v : {bmin, bmax}) {
        const double y = top + h - h * (double(v) - lo) / (double(hi) - lo);
        svg << x << ',' << y << ' ';
      }
    }
    svg << "'/>\n";
  }
  char footer[128];
  std::snprintf(footer, sizeof footer, "%zu frames at %g fps (%.1f s)", frames, table.config.fps,
                double(frames) / table.config.fps);
  svg << "<text x='" << left << "' y='" << panel * double(columns.size()) + 20 << "'>" << footer << "</text>\n</svg>\n";

  const std::string temp = path + ".tmp";
  {
    std::ofstream out(temp, std::ios::trunc);
    if (!out) throw Error(path + ": cannot open for writing");
    out << svg.str();
    if (!out.flush()) {
      std::remove(temp.c_str());
      throw Error(path + ": write failed");
    }
  }
  std::error_code error;
  std::filesystem::rename(temp, path, error);
  if (error) throw Error(path + ": cannot move the written file into place: " + error.message());
}

}  // namespace groovenet::cli
