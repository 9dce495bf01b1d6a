#include "png_plot.hpp"

#include "descriptor_chart.hpp"
#include "text_files.hpp"
#include "util/error.hpp"

#include <cairo.h>

#include <cmath>
#include <memory>

namespace groovenet::cli {
namespace {
using Surface = std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)>;
using Context = std::unique_ptr<cairo_t, decltype(&cairo_destroy)>;

void set_colour(cairo_t* cr, unsigned rgb) {
  cairo_set_source_rgb(cr, double((rgb >> 16) & 0xff) / 255.0, double((rgb >> 8) & 0xff) / 255.0,
                       double(rgb & 0xff) / 255.0);
}

// cairo hands the encoded PNG over in pieces; they are collected so that the file can be
// written in one atomic step.
cairo_status_t append_bytes(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

void draw(cairo_t* cr, const DescriptorChart& chart) {
  set_colour(cr, 0xffffff);
  cairo_paint(cr);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, chart.font_size);
  cairo_set_line_width(cr, 1.0);
  for (const ChartPanel& panel : chart.panels) {
    set_colour(cr, 0x000000);
    cairo_move_to(cr, panel.label_x, panel.label_y);
    cairo_show_text(cr, panel.label.c_str());
    // Half-pixel offsets put a 1-pixel frame on whole pixels instead of smearing it over two.
    set_colour(cr, 0xcccccc);
    cairo_rectangle(cr, std::floor(panel.x) + 0.5, std::floor(panel.y) + 0.5, std::round(panel.width),
                    std::round(panel.height));
    cairo_stroke(cr);
    set_colour(cr, 0x1f5fa8);
    for (std::size_t i = 0; i < panel.points.size(); ++i) {
      const auto [x, y] = panel.points[i];
      if (i == 0) cairo_move_to(cr, x, y);
      else cairo_line_to(cr, x, y);
    }
    cairo_stroke(cr);
  }
  set_colour(cr, 0x000000);
  cairo_move_to(cr, chart.footer_x, chart.footer_y);
  cairo_show_text(cr, chart.footer.c_str());
}
}  // namespace

void write_descriptor_png(const DescriptorTable& table, const std::vector<std::string>& names,
                          const std::string& path) {
  const DescriptorChart chart = layout_descriptor_chart(table, names);
  Surface surface(cairo_image_surface_create(CAIRO_FORMAT_RGB24, int(std::ceil(chart.width)),
                                             int(std::ceil(chart.height))),
                  cairo_surface_destroy);
  if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS) {
    throw Error(path + ": cannot make the image: " + cairo_status_to_string(cairo_surface_status(surface.get())));
  }
  {
    Context cr(cairo_create(surface.get()), cairo_destroy);
    draw(cr.get(), chart);
    if (cairo_status(cr.get()) != CAIRO_STATUS_SUCCESS) {
      throw Error(path + ": drawing failed: " + cairo_status_to_string(cairo_status(cr.get())));
    }
  }
  std::string png;
  const cairo_status_t status = cairo_surface_write_to_png_stream(surface.get(), append_bytes, &png);
  if (status != CAIRO_STATUS_SUCCESS) throw Error(path + ": PNG encoding failed: " + cairo_status_to_string(status));
  write_file_atomically(path, png);
}

}  // namespace groovenet::cli
