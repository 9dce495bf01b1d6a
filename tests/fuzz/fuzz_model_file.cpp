// libFuzzer target: the model-file loader (core/model/model_file.*) on arbitrary bytes. Bad
// input may only throw groovenet::Error. A file that loads must re-encode to a file that loads
// to the same bytes again, and (when its skeleton and sizes fit) must dance a few frames with
// finite output.
#include "dance/performer.hpp"
#include "model/model_file.hpp"
#include "util/error.hpp"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace groovenet;
  ModelFile file;
  try {
    file = decode_model_file(data, size, "fuzz.gnm");
  } catch (const Error&) {
    return 0;
  }
  const std::vector<std::uint8_t> encoded = encode_model_file(file);
  const ModelFile again = decode_model_file(encoded.data(), encoded.size(), "fuzz-reencoded.gnm");
  if (encode_model_file(again) != encoded) std::abort();
  try {
    DancerOptions options;
    options.gibbs_iterations = 1;
    dance::Performer performer(file, "fuzz.gnm", options);
    std::vector<float> descriptors(performer.descriptor_dimension(), 0.5f);
    for (int t = 0; t < 3; ++t) {
      const float* positions = performer.label_count() > 0 ? performer.step_label(t % performer.label_count())
                                                           : performer.step(descriptors.data());
      for (std::size_t i = 0; i < 3 * performer.joint_count(); ++i)
        if (!std::isfinite(positions[i])) std::abort();
    }
  } catch (const Error&) {
  }
  return 0;
}
