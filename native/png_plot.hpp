#pragma once
// The descriptor plot of svg_plot as a PNG (cairo): the same chart, as pixels, for viewers and
// tools that do not read SVG.
#include "file_descriptors.hpp"

#include <string>
#include <vector>

namespace groovenet::cli {

// names: descriptor names from DescriptorConfig::names(); throws naming an unknown one. The file
// is written atomically: a failure names `path` and leaves no file behind.
void write_descriptor_png(const DescriptorTable& table, const std::vector<std::string>& names,
                          const std::string& path);

}  // namespace groovenet::cli
