#pragma once
// The pattern experiment of GrooveNet (Alemi et al. 2017; ../shared/notes/references.md): one
// dance cut into contiguous parts, one label per part, a label-mode FCRBM trained on it, and a
// measure of whether the model holds each part's pattern while its label is held and switches
// when it changes. This file has the pieces that do not depend on files or models:
//
// - window features of motion that do not depend on where the dancer stands or which way it
//   faces (kinetic features and root-relative pose statistics);
// - the optimal segmentation of a sequence of feature rows into K contiguous parts (least
//   within-part sum of squares, by dynamic programming: k-means with a contiguity constraint);
// - a nearest-centroid classifier, the confusion matrix, and the switch latency of a label
//   schedule;
// - a label order that makes every ordered change between two labels exactly once.
#include "metrics/joint_positions.hpp"

#include <Eigen/Core>

#include <cstddef>
#include <vector>

namespace groovenet::metrics {

// Per window of motion, with `root` the root joint (its position is the dancer's place):
//   kinetic_features (3 per joint: horizontal and vertical kinetic energy, energy expenditure),
//   then per joint other than the root: mean and std of its height above the root, mean and std
//   of its horizontal distance from the root; then the root's mean and std height.
// 3 J + 4 (J - 1) + 2 values. Invariant to translation on the floor and to rotation about the
// vertical axis. Needs at least 3 frames.
Eigen::VectorXd pattern_features(const JointPositions& window, std::size_t root = 0);
std::size_t pattern_feature_count(std::size_t joints);

struct FrameWindow {
  std::size_t first = 0;   // first frame
  std::size_t frames = 0;  // length
  std::size_t end() const { return first + frames; }
};

// Windows of `length` frames every `hop` frames that lie wholly inside [begin, end).
std::vector<FrameWindow> sliding_windows(std::size_t begin, std::size_t end, std::size_t length, std::size_t hop);

// One row of pattern_features per window (windows must lie inside the motion).
Eigen::MatrixXd window_pattern_features(const JointPositions& motion, const std::vector<FrameWindow>& windows, std::size_t root = 0);

// The split of rows 0..n-1 into `segments` contiguous parts of at least `min_rows` rows each
// that minimises the summed squared distance of every row to its part's mean. Returns the
// segments + 1 boundaries: 0 = b_0 < b_1 < ... < b_K = n, part k being rows [b_k, b_{k+1}).
// Exact (dynamic programming, O(K n^2)). Throws groovenet::Error when n < segments * min_rows.
std::vector<std::size_t> optimal_segmentation(const Eigen::MatrixXd& rows, int segments, int min_rows = 1, double* cost = nullptr);

class NearestCentroid {
 public:
  // Rows of `features` with their classes in [0, classes); every class needs a row.
  NearestCentroid(const Eigen::MatrixXd& features, const std::vector<int>& labels, int classes);
  int classify(const Eigen::Ref<const Eigen::RowVectorXd>& x) const;
  std::vector<int> classify_rows(const Eigen::MatrixXd& rows) const;
  const Eigen::MatrixXd& centroids() const { return centroids_; }
  int classes() const { return int(centroids_.rows()); }

 private:
  Eigen::MatrixXd centroids_;
};

// Classifies every row with the centroids of all *other* rows that do not overlap it: row i is
// left out together with every row j with |first_i - first_j| < frames_i (windows that share
// frames with it). The ceiling of the classification on real data without scoring a window
// against a centroid built from itself. A class left with no rows gets no centroid.
std::vector<int> classify_leaving_overlaps_out(const Eigen::MatrixXd& features, const std::vector<int>& labels, int classes,
                                               const std::vector<FrameWindow>& windows);

// confusion(truth, predicted): rows are the true classes, columns the predicted ones.
Eigen::MatrixXi confusion_matrix(const std::vector<int>& truth, const std::vector<int>& predicted, int classes);
double accuracy(const Eigen::MatrixXi& confusion);  // trace / sum (0 when empty)

// A label order starting and ending at label 0 that has every ordered change (a -> b, a != b)
// exactly once: an Euler circuit of the complete directed graph, classes (classes - 1) + 1
// entries (just {0} for one class).
std::vector<int> all_changes_order(int classes);

// The frame-by-frame labels of a schedule: each label of `order` held for `hold_frames` frames.
std::vector<int> label_schedule(const std::vector<int>& order, std::size_t hold_frames);
// The label held over every frame of `window` in `schedule`, or -1 where it changes inside the
// window (a window that straddles a change is neither label's). Throws groovenet::Error when the
// window runs past the schedule.
int held_label(const std::vector<int>& schedule, const FrameWindow& window);

struct SwitchLatency {
  std::vector<double> seconds;  // one per change that the windows confirmed
  int changes = 0;              // label changes in the schedule
  int never = 0;                // changes not confirmed before the next change (or the end)
};

// `schedule` holds the label of every frame. `windows` are classified as `predicted`. For each
// change at frame c to label b (held until frame n), the latency is the time from c to the end
// of the first window ending in (c, n] that is classified b and after which every window ending
// within `confirm_frames` frames (and by n) is classified b too.
SwitchLatency switch_latency(const std::vector<int>& schedule, const std::vector<FrameWindow>& windows, const std::vector<int>& predicted,
                             double fps, std::size_t confirm_frames);

}  // namespace groovenet::metrics
