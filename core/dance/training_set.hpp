#pragma once
// From dance takes (motion on one skeleton, and descriptor frames of the music aligned with it)
// to what the FCRBM trains on: the motion representation fitted to the training takes, z-score
// statistics for motion and audio (the audio's over the whole training set, as the Performer
// applies them to any song), and z-scored training and validation sequences.
#include "dance/motion_block.hpp"
#include "model/model_file.hpp"
#include "model/training_data.hpp"
#include "motion/skeleton.hpp"

#include <string>
#include <vector>

namespace groovenet::dance {

struct DanceTake {
  std::string name;
  motion::Motion motion;
  // Row-major frames x K raw descriptors; row i belongs to motion frame i. At least as many
  // rows as motion frames.
  std::vector<float> descriptors;
  std::size_t descriptor_dimension = 0;
  // Where the motion starts in its song, in frames: row 0 of the descriptors is song frame
  // song_offset_frames (the evaluation cuts the same span out of the audio).
  std::size_t song_offset_frames = 0;
};

struct TrainingSetOptions {
  std::vector<int> foot_joints;
  double units_per_metre = 100.0;
  // How many of the last descriptor values of a frame pass into the context as they are (mean 0,
  // std 1 in the statistics): the style units' probabilities (style_units.hpp).
  std::size_t raw_rows = 0;
};

struct TrainingSet {
  MotionBlock motion_block;  // representation, seed history, units, feet
  Normalizer motion, audio;  // z-score statistics stored in the model (audio: K + 1, the constant last)
  std::vector<TrainingSequence> train, validation;
  std::size_t train_frames = 0, validation_frames = 0;
};

// `order` is the model's history length: the seed history is the first `order` frames of the
// first training take after `seed_offset_frames`.
TrainingSet build_training_set(const std::vector<DanceTake>& train, const std::vector<DanceTake>& validation, int order,
                               const TrainingSetOptions& options = {}, int seed_offset_frames = 50);

}  // namespace groovenet::dance
