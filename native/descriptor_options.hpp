#pragma once
// The descriptor extractor's oversampling, one option for every command that builds its own
// extractor (train, features, bench-features, descriptor-stability); eval, generate and the page
// take it from the model.
#include "audio/descriptor_config.hpp"

#include <CLI/CLI.hpp>

#include <cstddef>

namespace groovenet::cli {

inline CLI::Option* add_oversampling_option(CLI::App* command, std::size_t* oversampling) {
  return command
      ->add_option("--oversampling", *oversampling,
                   "analysis windows per descriptor frame: above 1 the 5 Hz low-pass runs at that many times the frame "
                   "rate, so the descriptors do not depend on where the hop grid falls on the music (audio/descriptor_config.hpp; "
                   "1: one window per frame, the paper's)")
      ->check(CLI::Range(std::size_t(1), DescriptorConfig::kMaxOversampling))
      ->capture_default_str();
}

}  // namespace groovenet::cli
