#include "metrics/patterns.hpp"

#include "metrics/kinetic_features.hpp"
#include "util/error.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <string>

namespace groovenet::metrics {

std::size_t pattern_feature_count(std::size_t joints) { return 3 * joints + 4 * (joints - 1) + 2; }

Eigen::VectorXd pattern_features(const JointPositions& window, std::size_t root) {
  window.require(3, "pattern features");
  if (root >= window.joints) throw Error("pattern features: root joint " + std::to_string(root) + " of " + std::to_string(window.joints));
  const std::size_t joints = window.joints;
  Eigen::VectorXd out(Eigen::Index(pattern_feature_count(joints)));
  out.head(Eigen::Index(3 * joints)) = kinetic_features(window);
  Eigen::Index at = Eigen::Index(3 * joints);
  const double n = double(window.frames);
  auto mean_std = [&](const std::function<double(std::size_t)>& value) {
    double sum = 0, squares = 0;
    for (std::size_t t = 0; t < window.frames; ++t) {
      const double x = value(t);
      sum += x;
      squares += x * x;
    }
    const double mean = sum / n;
    out[at++] = mean;
    out[at++] = std::sqrt(std::max(0.0, squares / n - mean * mean));
  };
  for (std::size_t j = 0; j < joints; ++j) {
    if (j == root) continue;
    mean_std([&](std::size_t t) { return window.at(t, j).y() - window.at(t, root).y(); });
    mean_std([&](std::size_t t) {
      const Eigen::Vector3d d = window.at(t, j) - window.at(t, root);
      return std::hypot(d.x(), d.z());
    });
  }
  mean_std([&](std::size_t t) { return window.at(t, root).y(); });
  return out;
}

std::vector<FrameWindow> sliding_windows(std::size_t begin, std::size_t end, std::size_t length, std::size_t hop) {
  if (length == 0 || hop == 0) throw Error("sliding windows: the length and the hop must be positive");
  std::vector<FrameWindow> windows;
  for (std::size_t first = begin; first + length <= end; first += hop) windows.push_back({first, length});
  return windows;
}

Eigen::MatrixXd window_pattern_features(const JointPositions& motion, const std::vector<FrameWindow>& windows, std::size_t root) {
  Eigen::MatrixXd rows(Eigen::Index(windows.size()), Eigen::Index(pattern_feature_count(motion.joints)));
  for (std::size_t i = 0; i < windows.size(); ++i) {
    const FrameWindow& w = windows[i];
    if (w.end() > motion.frames) {
      throw Error("pattern features: window [" + std::to_string(w.first) + ", " + std::to_string(w.end()) + ") is outside the " +
                  std::to_string(motion.frames) + " frames");
    }
    const JointPositions view{motion.xyz + 3 * w.first * motion.joints, w.frames, motion.joints, motion.fps};
    rows.row(Eigen::Index(i)) = pattern_features(view, root).transpose();
  }
  return rows;
}

std::vector<std::size_t> optimal_segmentation(const Eigen::MatrixXd& rows, int segments, int min_rows, double* cost) {
  const Eigen::Index n = rows.rows();
  if (segments < 1 || min_rows < 1) throw Error("segmentation: needs at least one segment of at least one row");
  if (n < Eigen::Index(segments) * min_rows) {
    throw Error("segmentation: " + std::to_string(n) + " rows cannot make " + std::to_string(segments) + " segments of at least " +
                std::to_string(min_rows));
  }
  // Prefix sums: the squared error of rows [i, j) is sum |x|^2 - |sum x|^2 / (j - i).
  Eigen::MatrixXd prefix = Eigen::MatrixXd::Zero(n + 1, rows.cols());
  Eigen::VectorXd squares = Eigen::VectorXd::Zero(n + 1);
  for (Eigen::Index i = 0; i < n; ++i) {
    prefix.row(i + 1) = prefix.row(i) + rows.row(i);
    squares[i + 1] = squares[i] + rows.row(i).squaredNorm();
  }
  auto error = [&](Eigen::Index i, Eigen::Index j) {
    return squares[j] - squares[i] - (prefix.row(j) - prefix.row(i)).squaredNorm() / double(j - i);
  };
  const double inf = std::numeric_limits<double>::infinity();
  // best(k, j): least error of rows [0, j) in k parts; from(k, j): where the last part starts.
  Eigen::MatrixXd best = Eigen::MatrixXd::Constant(segments + 1, n + 1, inf);
  Eigen::MatrixXi from = Eigen::MatrixXi::Zero(segments + 1, n + 1);
  best(0, 0) = 0;
  for (int k = 1; k <= segments; ++k)
    for (Eigen::Index j = Eigen::Index(k) * min_rows; j <= n; ++j)
      for (Eigen::Index i = Eigen::Index(k - 1) * min_rows; i + min_rows <= j; ++i) {
        if (best(k - 1, i) == inf) continue;
        const double e = best(k - 1, i) + error(i, j);
        if (e < best(k, j)) {
          best(k, j) = e;
          from(k, j) = int(i);
        }
      }
  std::vector<std::size_t> bounds(std::size_t(segments) + 1);
  bounds.back() = std::size_t(n);
  for (int k = segments; k >= 1; --k) bounds[std::size_t(k - 1)] = std::size_t(from(k, Eigen::Index(bounds[std::size_t(k)])));
  if (cost) *cost = std::max(0.0, best(segments, n));
  return bounds;
}

NearestCentroid::NearestCentroid(const Eigen::MatrixXd& features, const std::vector<int>& labels, int classes) {
  if (classes < 1) throw Error("nearest centroid: needs at least one class");
  if (Eigen::Index(labels.size()) != features.rows()) {
    throw Error("nearest centroid: " + std::to_string(labels.size()) + " labels for " + std::to_string(features.rows()) + " rows");
  }
  centroids_ = Eigen::MatrixXd::Zero(classes, features.cols());
  std::vector<int> counts(std::size_t(classes), 0);
  for (std::size_t i = 0; i < labels.size(); ++i) {
    if (labels[i] < 0 || labels[i] >= classes) throw Error("nearest centroid: label " + std::to_string(labels[i]) + " of row " + std::to_string(i) + " is outside [0, " + std::to_string(classes) + ")");
    centroids_.row(labels[i]) += features.row(Eigen::Index(i));
    ++counts[std::size_t(labels[i])];
  }
  for (int c = 0; c < classes; ++c) {
    if (counts[std::size_t(c)] == 0) throw Error("nearest centroid: class " + std::to_string(c) + " has no rows");
    centroids_.row(c) /= double(counts[std::size_t(c)]);
  }
}

int NearestCentroid::classify(const Eigen::Ref<const Eigen::RowVectorXd>& x) const {
  if (x.size() != centroids_.cols()) {
    throw Error("nearest centroid: a row of " + std::to_string(x.size()) + " features, the centroids have " + std::to_string(centroids_.cols()));
  }
  Eigen::Index best = 0;
  (centroids_.rowwise() - x).rowwise().squaredNorm().minCoeff(&best);
  return int(best);
}

std::vector<int> NearestCentroid::classify_rows(const Eigen::MatrixXd& rows) const {
  std::vector<int> out;
  for (Eigen::Index i = 0; i < rows.rows(); ++i) out.push_back(classify(rows.row(i)));
  return out;
}

std::vector<int> classify_leaving_overlaps_out(const Eigen::MatrixXd& features, const std::vector<int>& labels, int classes,
                                               const std::vector<FrameWindow>& windows) {
  if (windows.size() != labels.size() || Eigen::Index(labels.size()) != features.rows()) {
    throw Error("leave-out classification: rows, labels and windows differ in number");
  }
  std::vector<int> out;
  for (std::size_t i = 0; i < labels.size(); ++i) {
    Eigen::MatrixXd sums = Eigen::MatrixXd::Zero(classes, features.cols());
    std::vector<int> counts(std::size_t(classes), 0);
    for (std::size_t j = 0; j < labels.size(); ++j) {
      const long gap = long(windows[i].first) - long(windows[j].first);
      if (std::labs(gap) < long(windows[i].frames)) continue;
      sums.row(labels[j]) += features.row(Eigen::Index(j));
      ++counts[std::size_t(labels[j])];
    }
    int best = -1;
    double distance = std::numeric_limits<double>::infinity();
    for (int c = 0; c < classes; ++c) {
      if (counts[std::size_t(c)] == 0) continue;
      const double d = (sums.row(c) / double(counts[std::size_t(c)]) - features.row(Eigen::Index(i))).squaredNorm();
      if (d < distance) {
        distance = d;
        best = c;
      }
    }
    out.push_back(best);
  }
  return out;
}

Eigen::MatrixXi confusion_matrix(const std::vector<int>& truth, const std::vector<int>& predicted, int classes) {
  if (truth.size() != predicted.size()) throw Error("confusion matrix: " + std::to_string(truth.size()) + " truths for " + std::to_string(predicted.size()) + " predictions");
  Eigen::MatrixXi m = Eigen::MatrixXi::Zero(classes, classes);
  for (std::size_t i = 0; i < truth.size(); ++i) {
    if (truth[i] < 0 || truth[i] >= classes || predicted[i] < 0 || predicted[i] >= classes) {
      throw Error("confusion matrix: class outside [0, " + std::to_string(classes) + ") at " + std::to_string(i));
    }
    ++m(truth[i], predicted[i]);
  }
  return m;
}

double accuracy(const Eigen::MatrixXi& confusion) {
  const int total = confusion.sum();
  return total ? double(confusion.trace()) / total : 0.0;
}

std::vector<int> all_changes_order(int classes) {
  if (classes < 1) throw Error("label order: needs at least one class");
  // Hierholzer's algorithm on the complete directed graph; next[a] is a's next unused target.
  std::vector<int> next(std::size_t(classes), 0);
  auto advance = [&](int a) {
    while (next[std::size_t(a)] < classes && next[std::size_t(a)] == a) ++next[std::size_t(a)];
  };
  std::vector<int> stack{0}, circuit;
  while (!stack.empty()) {
    const int a = stack.back();
    advance(a);
    if (next[std::size_t(a)] < classes) {
      stack.push_back(next[std::size_t(a)]++);
    } else {
      circuit.push_back(a);
      stack.pop_back();
    }
  }
  std::reverse(circuit.begin(), circuit.end());
  return circuit;
}

std::vector<int> label_schedule(const std::vector<int>& order, std::size_t hold_frames) {
  std::vector<int> schedule;
  for (int label : order) schedule.insert(schedule.end(), hold_frames, label);
  return schedule;
}

int held_label(const std::vector<int>& schedule, const FrameWindow& window) {
  if (window.first >= schedule.size() || window.end() > schedule.size()) throw Error("held label: the window runs past the schedule");
  const int label = schedule[window.first];
  for (std::size_t t = window.first; t < window.end(); ++t)
    if (schedule[t] != label) return -1;
  return label;
}

SwitchLatency switch_latency(const std::vector<int>& schedule, const std::vector<FrameWindow>& windows, const std::vector<int>& predicted,
                             double fps, std::size_t confirm_frames) {
  if (windows.size() != predicted.size()) throw Error("switch latency: windows and predictions differ in number");
  if (!(fps > 0)) throw Error("switch latency: the frame rate must be positive");
  SwitchLatency out;
  for (std::size_t c = 1; c < schedule.size(); ++c) {
    if (schedule[c] == schedule[c - 1]) continue;
    ++out.changes;
    const int label = schedule[c];
    std::size_t n = c + 1;
    while (n < schedule.size() && schedule[n] == label) ++n;
    bool found = false;
    for (std::size_t i = 0; i < windows.size() && !found; ++i) {
      const std::size_t end = windows[i].end();
      if (end <= c || end > n || predicted[i] != label) continue;
      bool stays = true;
      for (std::size_t j = 0; j < windows.size() && stays; ++j) {
        const std::size_t e = windows[j].end();
        if (e > end && e <= std::min(n, end + confirm_frames) && predicted[j] != label) stays = false;
      }
      if (stays) {
        out.seconds.push_back(double(end - c) / fps);
        found = true;
      }
    }
    if (!found) ++out.never;
  }
  return out;
}

}  // namespace groovenet::metrics
