#include "svg_plot.hpp"

#include "descriptor_chart.hpp"
#include "text_files.hpp"

#include <sstream>

namespace groovenet::cli {

void write_descriptor_svg(const DescriptorTable& table, const std::vector<std::string>& names,
                          const std::string& path) {
  const DescriptorChart chart = layout_descriptor_chart(table, names);
  std::ostringstream svg;
  svg << "<svg xmlns='http://www.w3.org/2000/svg' width='" << chart.width << "' height='" << chart.height
      << "' font-family='sans-serif' font-size='" << chart.font_size << "'>\n"
      << "<rect width='100%' height='100%' fill='white'/>\n";
  for (const ChartPanel& panel : chart.panels) {
    svg << "<text x='" << panel.label_x << "' y='" << panel.label_y << "'>" << panel.label << "</text>\n"
        << "<rect x='" << panel.x << "' y='" << panel.y << "' width='" << panel.width << "' height='" << panel.height
        << "' fill='none' stroke='#ccc'/>\n<polyline fill='none' stroke='#1f5fa8' stroke-width='1' points='";
    for (const auto& [x, y] : panel.points) svg << x << ',' << y << ' ';
    svg << "'/>\n";
  }
  svg << "<text x='" << chart.footer_x << "' y='" << chart.footer_y << "'>" << chart.footer << "</text>\n</svg>\n";
  write_file_atomically(path, svg.str());
}

}  // namespace groovenet::cli
