#include "model/training_data.hpp"

#include "util/error.hpp"

namespace groovenet {

void validate_sequences(const std::vector<TrainingSequence>& sequences, const FcrbmDims& dims, const std::string& what) {
  if (sequences.empty()) throw Error(what + ": no sequences");
  for (std::size_t i = 0; i < sequences.size(); ++i) {
    const TrainingSequence& s = sequences[i];
    const std::string name = what + " sequence " + std::to_string(i);
    if (s.motion.rows() != dims.visible)
      throw Error(name + ": motion has " + std::to_string(s.motion.rows()) + " rows, the model has " +
                  std::to_string(dims.visible) + " visible units");
    const Eigen::Index frames = s.motion.cols();
    if (dims.label_mode()) {
      if (Eigen::Index(s.labels.size()) != frames)
        throw Error(name + ": " + std::to_string(s.labels.size()) + " labels for " + std::to_string(frames) + " frames");
      for (std::size_t t = 0; t < s.labels.size(); ++t)
        if (s.labels[t] < 0 || s.labels[t] >= dims.labels)
          throw Error(name + ": label " + std::to_string(s.labels[t]) + " at frame " + std::to_string(t) +
                      " is outside [0, " + std::to_string(dims.labels) + ")");
    } else {
      if (s.context.rows() != dims.context || s.context.cols() != frames)
        throw Error(name + ": context is " + std::to_string(s.context.rows()) + " x " + std::to_string(s.context.cols()) +
                    ", expected " + std::to_string(dims.context) + " x " + std::to_string(frames));
    }
    if (!s.motion.allFinite() || (s.context.size() > 0 && !s.context.allFinite()))
      throw Error(name + ": holds a non-finite value");
  }
}

std::vector<BatchRange> make_batches(const std::vector<TrainingSequence>& sequences, const FcrbmDims& dims,
                                     int batch_size) {
  if (batch_size <= 0) throw Error("training: batch size must be positive, got " + std::to_string(batch_size));
  std::vector<BatchRange> batches;
  for (std::size_t i = 0; i < sequences.size(); ++i) {
    const int frames = int(sequences[i].motion.cols());
    for (int first = dims.order; first < frames; first += batch_size)
      batches.push_back({int(i), first, std::min(batch_size, frames - first)});
  }
  return batches;
}

void gather_batch(const TrainingSequence& s, const FcrbmParams& params, const FcrbmDims& dims, int first, int count,
                  Eigen::MatrixXf& v, Eigen::MatrixXf& past, Eigen::MatrixXf& context, std::vector<int>& labels,
                  const Eigen::MatrixXf* history) {
  const int d = dims.visible, n = dims.order;
  const Eigen::MatrixXf& source = history ? *history : s.motion;
  if (source.rows() != s.motion.rows() || source.cols() != s.motion.cols())
    throw Error("training: the history source is not the shape of its sequence's motion");
  v = s.motion.middleCols(first, count);
  past.resize(dims.past(), count);
  for (int j = 0; j < count; ++j)
    for (int k = 0; k < n; ++k) past.block(k * d, j, d, 1) = source.col(first + j - n + k);
  if (dims.label_mode()) {
    labels.assign(s.labels.begin() + first, s.labels.begin() + first + count);
    context.resize(dims.context, count);
    for (int j = 0; j < count; ++j) context.col(j) = params.L.row(labels[j]).transpose();
  } else {
    labels.clear();
    context = s.context.middleCols(first, count);
  }
}

}  // namespace groovenet
