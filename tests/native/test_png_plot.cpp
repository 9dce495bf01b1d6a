// `features --plot x.png`: the PNG is a real PNG of the chart's size, read back with cairo; the
// line is drawn where the chart's geometry puts it, the rest of a panel is background; a bad
// path or an unknown descriptor is a clear error that leaves no file behind.
#include "descriptor_chart.hpp"
#include "png_plot.hpp"
#include "svg_plot.hpp"
#include "temporary_folder.hpp"
#include "util/error.hpp"

#include <cairo.h>
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>

namespace {
using namespace groovenet;
using namespace groovenet::cli;
namespace fs = std::filesystem;

constexpr std::size_t kFrames = 200;

// rms rises linearly from 0 to 1 and the spectral centroid falls from 1000 Hz to 0: straight
// lines whose pixels are easy to predict.
DescriptorTable ramps() {
  DescriptorTable table;
  table.config.fps = 60;
  table.frames.assign(kFrames * table.dimension(), 0.0f);
  const auto names = DescriptorConfig::names();
  const std::size_t centroid = std::size_t(std::find(names.begin(), names.end(), "spectral_centroid") - names.begin());
  for (std::size_t k = 0; k < kFrames; ++k) {
    const float u = float(k) / float(kFrames - 1);
    table.frames[k * table.dimension() + 0] = u;  // rms is column 0
    table.frames[k * table.dimension() + centroid] = 1000.0f * (1.0f - u);
  }
  return table;
}

struct TempDir : test::TemporaryFolder {
  TempDir() : TemporaryFolder("groovenet-png") {}
  std::size_t entries() const { return std::size_t(std::distance(fs::directory_iterator(path), fs::directory_iterator())); }
};

struct Image {
  std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> surface{nullptr, cairo_surface_destroy};
  int width() const { return cairo_image_surface_get_width(surface.get()); }
  int height() const { return cairo_image_surface_get_height(surface.get()); }
  std::uint32_t rgb(int x, int y) const {
    const unsigned char* row = cairo_image_surface_get_data(surface.get()) + y * cairo_image_surface_get_stride(surface.get());
    return reinterpret_cast<const std::uint32_t*>(row)[x] & 0xffffffu;
  }
  int brightness(int x, int y) const {
    const std::uint32_t c = rgb(x, y);
    return int((c >> 16) & 0xff) + int((c >> 8) & 0xff) + int(c & 0xff);
  }
};

Image read_png(const fs::path& path) {
  Image image;
  image.surface.reset(cairo_image_surface_create_from_png(path.c_str()));
  REQUIRE(cairo_surface_status(image.surface.get()) == CAIRO_STATUS_SUCCESS);
  cairo_surface_flush(image.surface.get());
  return image;
}

// The darkest row of column x between top and bottom: where a line crosses the column.
int darkest_row(const Image& image, int x, int top, int bottom) {
  int best = top;
  for (int y = top; y <= bottom; ++y)
    if (image.brightness(x, y) < image.brightness(x, best)) best = y;
  return best;
}
}  // namespace

TEST_CASE("the PNG plot is a PNG of the chart's size with each line where the chart puts it") {
  const DescriptorTable table = ramps();
  const std::vector<std::string> names{"rms", "spectral_centroid"};
  TempDir dir;
  const fs::path file = dir.path / "plot.png";
  write_descriptor_png(table, names, file.string());

  std::ifstream in(file, std::ios::binary);
  char signature[8] = {};
  in.read(signature, 8);
  CHECK(std::string(signature, 8) == std::string("\x89PNG\r\n\x1a\n", 8));
  CHECK(dir.entries() == 1);  // no temporary left beside it

  const Image image = read_png(file);
  CHECK(image.width() == 1200);
  CHECK(image.height() == 2 * 120 + 30);
  CHECK(image.rgb(2, 2) == 0xffffffu);

  // Panel p spans rows 10 + 120 p .. 105 + 120 p and columns 170 .. 1180 (descriptor_chart.cpp).
  for (int p = 0; p < 2; ++p) {
    const int top = 10 + 120 * p, bottom = top + 95;
    for (const std::size_t b : {20u, 100u, 180u}) {
      const double x = 170.0 + 1010.0 * double(b) / double(kFrames - 1);
      const double u = double(b) / double(kFrames - 1);
      const double expected_y = p == 0 ? bottom - 95.0 * u : top + 95.0 * u;
      const int column = int(x);
      const int row = darkest_row(image, column, top + 2, bottom - 2);
      INFO("panel " << p << ", bucket " << b << ", column " << column);
      CHECK(std::abs(double(row) + 0.5 - expected_y) < 1.5);
      const std::uint32_t c = image.rgb(column, row);
      CHECK((c & 0xff) > ((c >> 16) & 0xff) + 40);  // the line's blue (#1f5fa8), not grey or black
      // Away from the line the panel is background.
      const int far = expected_y < top + 47 ? bottom - 5 : top + 5;
      CHECK(image.rgb(column, far) == 0xffffffu);
    }
    // The frame: grey along the panel's top edge, between the line's ends.
    CHECK(image.rgb(600, top) == 0xccccccu);
    // The label "name [lo, hi]" is text left of the panel: dark pixels there.
    int dark = 0;
    for (int y = top; y <= bottom; ++y)
      for (int x = 0; x < 165; ++x) dark += image.brightness(x, y) < 300;
    CHECK(dark > 50);
  }
}

TEST_CASE("the PNG and the SVG plot draw the same geometry") {
  const DescriptorTable table = ramps();
  const DescriptorChart chart = layout_descriptor_chart(table, {"rms"});
  REQUIRE(chart.panels.size() == 1);
  REQUIRE(chart.panels[0].points.size() == 2 * kFrames);  // min and max of each one-frame bucket
  CHECK(chart.panels[0].label == "rms [0, 1]");
  CHECK(chart.panels[0].points.front().first == doctest::Approx(170.0));
  CHECK(chart.panels[0].points.front().second == doctest::Approx(105.0));
  CHECK(chart.panels[0].points.back().first == doctest::Approx(1180.0));
  CHECK(chart.panels[0].points.back().second == doctest::Approx(10.0));
  CHECK(chart.footer == "200 frames at 60 fps (3.3 s)");
  TempDir dir;
  write_descriptor_svg(table, {"rms"}, (dir.path / "plot.svg").string());
  std::ifstream in(dir.path / "plot.svg");
  const std::string svg((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  CHECK(svg.find("<polyline fill='none' stroke='#1f5fa8' stroke-width='1' points='170,105 170,105 ") != std::string::npos);
  CHECK(svg.find("rms [0, 1]") != std::string::npos);
}

TEST_CASE("a PNG plot to a bad path or of an unknown descriptor fails by name and leaves no file") {
  const DescriptorTable table = ramps();
  TempDir dir;
  const fs::path nowhere = dir.path / "missing" / "plot.png";
  try {
    write_descriptor_png(table, {"rms"}, nowhere.string());
    FAIL("no error for a path in a missing folder");
  } catch (const Error& e) {
    CHECK(std::string(e.what()).find(nowhere.string()) != std::string::npos);
  }
  CHECK(dir.entries() == 0);

  // A folder where the file should go: the write succeeds, the rename over it fails, and the
  // temporary is removed.
  const fs::path occupied = dir.path / "taken.png";
  fs::create_directory(occupied);
  CHECK_THROWS_WITH_AS(write_descriptor_png(table, {"rms"}, occupied.string()),
                       doctest::Contains(occupied.string().c_str()), Error);
  CHECK(dir.entries() == 1);
  CHECK(fs::is_directory(occupied));

  CHECK_THROWS_WITH_AS(write_descriptor_png(table, {"rms", "loudness"}, (dir.path / "x.png").string()),
                       doctest::Contains("unknown descriptor 'loudness'"), Error);
  CHECK(!fs::exists(dir.path / "x.png"));
}
