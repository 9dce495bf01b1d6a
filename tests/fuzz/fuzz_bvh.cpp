// libFuzzer target: the BVH reader (core/motion/bvh.*) on arbitrary text. Bad input may only
// throw groovenet::Error; anything else (another exception, a crash, a leak, UB) is a finding.
// What parses must also write and read back.
#include "motion/bvh.hpp"
#include "util/error.hpp"

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  groovenet::motion::Motion motion;
  try {
    motion = groovenet::motion::parse_bvh(text, "fuzz.bvh");
  } catch (const groovenet::Error&) {
    return 0;
  }
  // A parsed clip writes and reads back with the same shape.
  const std::string written = groovenet::motion::write_bvh(motion);
  const groovenet::motion::Motion again = groovenet::motion::parse_bvh(written, "fuzz-roundtrip.bvh");
  if (again.frames.rows() != motion.frames.rows() || again.frames.cols() != motion.frames.cols()) std::abort();
  return 0;
}
