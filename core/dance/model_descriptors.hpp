#pragma once
// The descriptor extractor settings a model was trained with, from its header: the same frame
// rate, window and low-pass, and a check that the model's descriptor layout is the one this
// build computes. Training, `generate` and the page all build their extractor from this.
#include "audio/descriptor_config.hpp"
#include "model/model_file.hpp"

#include <string>

namespace groovenet::dance {

// sample_rate is left for the caller to set. Throws groovenet::Error naming `source` when the
// model's layout differs from DescriptorConfig::names().
DescriptorConfig descriptor_config_for(const ModelFile& file, const std::string& source);

// Stores the settings in the provenance header entry (the inverse of the above).
void store_descriptor_config(const DescriptorConfig& config, ModelFile& file);

}  // namespace groovenet::dance
