#pragma once
// BVH (Biovision Hierarchy) text: parse and write. The core works on text handed in; the CLI
// reads and writes the files.
//
// Reading accepts any hierarchy, any channel order on any joint, position channels on any joint,
// and "End Site" blocks. Errors name the source and the line: "clip.bvh:17: unknown channel name
// 'Qrotation' ...", "clip.bvh:140: frame 3 has 131 values, expected 132", NaN values, truncated
// files, frame-count mismatches and zero frames included.
//
// Writing uses the standard layout Blender's importer reads (tabs, "End Site", "Frames:",
// "Frame Time:"), values with 10 significant digits: read -> write -> read agrees to ~1e-9.
#include "motion/skeleton.hpp"

#include <string>
#include <string_view>

namespace groovenet::motion {

// `source` names the input in error messages (usually its file name).
Motion parse_bvh(std::string_view text, const std::string& source);

std::string write_bvh(const Motion& motion);

}  // namespace groovenet::motion
