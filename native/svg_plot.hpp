#pragma once
// A plain SVG of chosen descriptors over time, one panel per descriptor, each scaled to its own
// range: for a person to look at, not a plotting library.
#include "file_descriptors.hpp"

#include <string>
#include <vector>

namespace groovenet::cli {

// names: descriptor names from DescriptorConfig::names(); throws naming an unknown one.
void write_descriptor_svg(const DescriptorTable& table, const std::vector<std::string>& names,
                          const std::string& path);

}  // namespace groovenet::cli
