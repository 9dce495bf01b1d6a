#include "dance/training_set.hpp"

#include "motion/normaliser.hpp"
#include "util/error.hpp"

#include <algorithm>
#include <cmath>

namespace groovenet::dance {
namespace {
using RowFrames = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

Eigen::Map<const Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> descriptor_rows(const DanceTake& take,
                                                                                                          Eigen::Index frames) {
  return {take.descriptors.data(), frames, Eigen::Index(take.descriptor_dimension)};
}

void check_take(const DanceTake& take, std::size_t dimension) {
  const std::size_t frames = std::size_t(take.motion.frames.rows());
  if (take.descriptor_dimension != dimension) {
    throw Error(take.name + ": descriptors have " + std::to_string(take.descriptor_dimension) + " values a frame, expected " +
                std::to_string(dimension));
  }
  if (take.descriptors.size() < frames * dimension) {
    throw Error(take.name + ": " + std::to_string(take.descriptors.size() / std::max<std::size_t>(dimension, 1)) +
                " descriptor frames for " + std::to_string(frames) + " motion frames");
  }
}

Normalizer to_normalizer(const Eigen::VectorXd& mean, const Eigen::VectorXd& deviation) {
  Normalizer n;
  for (Eigen::Index i = 0; i < mean.size(); ++i) {
    n.mean.push_back(float(mean[i]));
    n.std.push_back(float(deviation[i]));
  }
  return n;
}

// Mean and standard deviation of rows, a tiny std replaced by 1 (the dimension is constant).
void row_statistics(const RowFrames& rows, Eigen::VectorXd& mean, Eigen::VectorXd& deviation) {
  mean = rows.colwise().mean().transpose();
  deviation = ((rows.rowwise() - mean.transpose()).array().square().colwise().sum() / double(std::max<Eigen::Index>(rows.rows() - 1, 1)))
                  .sqrt()
                  .transpose();
  for (Eigen::Index i = 0; i < deviation.size(); ++i) {
    if (!(deviation[i] > 1e-8)) deviation[i] = 1.0;
  }
}
}  // namespace

TrainingSet build_training_set(const std::vector<DanceTake>& train, const std::vector<DanceTake>& validation, int order,
                               const TrainingSetOptions& options, int seed_offset_frames) {
  if (train.empty()) throw Error("training set: no training takes");
  const std::size_t dimension = train.front().descriptor_dimension;
  for (const auto* takes : {&train, &validation})
    for (const DanceTake& take : *takes) check_take(take, dimension);

  TrainingSet set;
  std::vector<const motion::Motion*> clips;
  for (const DanceTake& take : train) clips.push_back(&take.motion);
  set.motion_block.representation = motion::MotionRepresentation::fit(train.front().motion.skeleton, clips);
  set.motion_block.units_per_metre = options.units_per_metre;
  set.motion_block.foot_joints = options.foot_joints;
  const auto& representation = set.motion_block.representation;

  // Encode every take; statistics come from the training takes only.
  auto encode = [&](const std::vector<DanceTake>& takes) {
    std::vector<RowFrames> encoded;
    for (const DanceTake& take : takes) encoded.push_back(representation.encode(take.motion).frames);
    return encoded;
  };
  const std::vector<RowFrames> train_motion = encode(train), validation_motion = encode(validation);
  Eigen::Index total = 0;
  for (const RowFrames& frames : train_motion) total += frames.rows();
  RowFrames all_motion(total, Eigen::Index(representation.dimension()));
  RowFrames all_audio(total, Eigen::Index(dimension));
  Eigen::Index row = 0;
  for (std::size_t i = 0; i < train.size(); ++i) {
    const Eigen::Index frames = train_motion[i].rows();
    all_motion.middleRows(row, frames) = train_motion[i];
    all_audio.middleRows(row, frames) = descriptor_rows(train[i], frames).cast<double>();
    row += frames;
  }
  Eigen::VectorXd motion_mean, motion_std, audio_mean, audio_std;
  row_statistics(all_motion, motion_mean, motion_std);
  row_statistics(all_audio, audio_mean, audio_std);
  if (options.raw_rows > dimension) throw Error("training set: more raw context rows than descriptor values");
  audio_mean.tail(Eigen::Index(options.raw_rows)).setZero();
  audio_std.tail(Eigen::Index(options.raw_rows)).setOnes();
  set.motion = to_normalizer(motion_mean, motion_std);
  set.audio = to_normalizer(audio_mean, audio_std);
  // The model file holds one statistic per context unit: the constant unit passes as it is.
  set.audio.mean.push_back(0.0f);
  set.audio.std.push_back(1.0f);

  auto sequences = [&](const std::vector<DanceTake>& takes, const std::vector<RowFrames>& encoded, std::size_t& frame_total) {
    std::vector<TrainingSequence> out;
    for (std::size_t i = 0; i < takes.size(); ++i) {
      const Eigen::Index frames = encoded[i].rows();
      if (frames <= order) continue;  // too short to give a single training frame
      TrainingSequence sequence;
      sequence.motion = ((encoded[i].rowwise() - motion_mean.transpose()).array().rowwise() / motion_std.transpose().array())
                            .matrix()
                            .transpose()
                            .cast<float>();
      const RowFrames audio = descriptor_rows(takes[i], frames).cast<double>();
      // The descriptors, z-scored, then the constant unit (model_descriptors.hpp says why).
      sequence.context.resize(Eigen::Index(dimension) + 1, frames);
      sequence.context.topRows(Eigen::Index(dimension)) =
          ((audio.rowwise() - audio_mean.transpose()).array().rowwise() / audio_std.transpose().array()).matrix().transpose().cast<float>();
      sequence.context.row(Eigen::Index(dimension)).setOnes();
      frame_total += std::size_t(frames);
      out.push_back(std::move(sequence));
    }
    return out;
  };
  set.train = sequences(train, train_motion, set.train_frames);
  set.validation = sequences(validation, validation_motion, set.validation_frames);
  if (set.train.empty()) throw Error("training set: every training take is shorter than the model's order");

  const TrainingSequence& first = set.train.front();
  const int start = std::min<int>(seed_offset_frames, int(first.motion.cols()) - order);
  set.motion_block.seed_history = first.motion.middleCols(start, order);
  return set;
}

}  // namespace groovenet::dance
