#pragma once
// Training sequences for the FCRBM and the mini-batches cut from them. A batch holds consecutive
// frames of one sequence only, each with its full N-frame history (Taylor's rule: never straddle
// two sequences).
#include "model/fcrbm.hpp"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace groovenet {

struct TrainingSequence {
  Eigen::MatrixXf motion;   // D x T, z-scored visible frames
  Eigen::MatrixXf context;  // K x T real-valued context (descriptor frames); empty in label mode
  std::vector<int> labels;  // T labels in [0, labels) in label mode; empty otherwise
};

struct BatchRange {
  int sequence = 0;
  int first = 0;  // first target frame (>= order)
  int count = 0;
};

// Throws groovenet::Error naming the sequence and the problem (wrong rows, lengths, labels).
void validate_sequences(const std::vector<TrainingSequence>& sequences, const FcrbmDims& dims, const std::string& what);

// Consecutive runs of at most batch_size target frames, in sequence order.
std::vector<BatchRange> make_batches(const std::vector<TrainingSequence>& sequences, const FcrbmDims& dims,
                                     int batch_size);

// Gathers targets V (D x B), pasts P (ND x B) and contexts Y (K x B, label features in label
// mode) of frames [first + begin, first + end) of a batch. Outputs are resized (training-time
// code, not the real-time path). The pasts come from `history` (D x T) when given, else from the
// sequence's own motion.
void gather_batch(const TrainingSequence& sequence, const FcrbmParams& params, const FcrbmDims& dims, int first,
                  int count, Eigen::MatrixXf& v, Eigen::MatrixXf& past, Eigen::MatrixXf& context,
                  std::vector<int>& labels, const Eigen::MatrixXf* history = nullptr);

}  // namespace groovenet
