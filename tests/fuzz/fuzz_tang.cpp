// libFuzzer target: the Tang importer (core/dataset/tang.*). The input is config.json, a NUL
// byte, then skeletons.json (no NUL: all of it is skeletons.json with a fixed config). Bad
// input may only throw groovenet::Error. A take that parses and is short is also fitted: the
// fitter must give finite rotations or a clear error, never NaN.
#include "dataset/tang.hpp"
#include "util/error.hpp"

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  std::string_view config = R"({"start_position": 10, "end_position": 200})";
  std::string_view skeletons = input;
  if (const std::size_t nul = input.find('\0'); nul != std::string_view::npos) {
    config = input.substr(0, nul);
    skeletons = input.substr(nul + 1);
  }
  using namespace groovenet::dataset;
  TangTake take;
  try {
    take = parse_tang_take(skeletons, config, "DANCE_FUZZ");
  } catch (const groovenet::Error&) {
    return 0;
  }
  if (take.frame_count() <= 0 || !take.points.allFinite()) std::abort();  // the parser promises both
  if (take.frame_count() > 8) return 0;
  try {
    const TangFitter fitter = TangFitter::build({&take}, 1);
    const groovenet::motion::Motion motion = fitter.fit(take, 1);
    if (!motion.frames.allFinite()) std::abort();
    (void)fitter.error(take, motion);
  } catch (const groovenet::Error&) {
  }
  return 0;
}
