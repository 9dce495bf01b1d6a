#include "metrics/patterns.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <set>
#include <utility>
#include <vector>

using namespace groovenet::metrics;

TEST_CASE("optimal segmentation finds the parts of a piecewise-constant sequence") {
  Eigen::MatrixXd rows(9, 2);
  rows << 0, 0, 0, 0, 0, 0, 5, 1, 5, 1, 5, 1, 5, 1, 2, 2, 2, 2;
  double cost = -1;
  CHECK(optimal_segmentation(rows, 3, 1, &cost) == std::vector<std::size_t>{0, 3, 7, 9});
  CHECK(cost == doctest::Approx(0.0));
  // Two parts: the last two rows join the middle ones (mean (4, 1.286)) or the first three.
  // Rows [0,3) then [3,9): error of [3,9) = 6 rows around (4, 1.333): 4*(1,-1/3)^2.. computed below.
  const std::vector<std::size_t> two = optimal_segmentation(rows, 2, 1, &cost);
  CHECK(two == std::vector<std::size_t>{0, 3, 9});
  // Rows 3..8: x = 5,5,5,5,2,2 (mean 4, squares 4*1 + 2*4 = 12); y = 1,1,1,1,2,2 (mean 4/3,
  // squares 4/9*4... = 4*(1/9) + 2*(4/9) = 12/9).
  CHECK(cost == doctest::Approx(12.0 + 12.0 / 9.0));
  // A minimum length of 4 rows forbids the 3-row first part and the 2-row last part.
  CHECK(optimal_segmentation(rows, 2, 4) == std::vector<std::size_t>{0, 4, 9});
  CHECK(optimal_segmentation(rows, 1, 1, &cost) == std::vector<std::size_t>{0, 9});
  CHECK_THROWS_WITH(optimal_segmentation(rows, 3, 4), "segmentation: 9 rows cannot make 3 segments of at least 4");
}

TEST_CASE("optimal segmentation of noisy parts") {
  // Three parts of 20 rows around 0, 3 and -2 with a deterministic wiggle of +-0.5.
  Eigen::MatrixXd rows(60, 1);
  for (int i = 0; i < 60; ++i) rows(i, 0) = (i < 20 ? 0.0 : i < 40 ? 3.0 : -2.0) + 0.5 * std::sin(1.7 * i);
  CHECK(optimal_segmentation(rows, 3, 5) == std::vector<std::size_t>{0, 20, 40, 60});
}

TEST_CASE("nearest centroid classification, confusion and accuracy") {
  Eigen::MatrixXd x(6, 2);
  x << 0, 0, 0, 2, 10, 0, 10, 2, 0, 10, 2, 10;
  const std::vector<int> labels{0, 0, 1, 1, 2, 2};
  const NearestCentroid classifier(x, labels, 3);
  CHECK(classifier.centroids()(0, 1) == doctest::Approx(1.0));
  CHECK(classifier.centroids()(1, 0) == doctest::Approx(10.0));
  CHECK(classifier.centroids()(2, 0) == doctest::Approx(1.0));
  CHECK(classifier.classify(Eigen::RowVector2d(1, 1)) == 0);
  CHECK(classifier.classify(Eigen::RowVector2d(8, 3)) == 1);
  CHECK(classifier.classify(Eigen::RowVector2d(1, 7)) == 2);
  CHECK(classifier.classify_rows(x) == labels);
  CHECK_THROWS_WITH(NearestCentroid(x, {0, 0, 0, 0, 2, 2}, 3), "nearest centroid: class 1 has no rows");
  CHECK_THROWS_WITH(classifier.classify(Eigen::RowVector3d(1, 1, 1)), "nearest centroid: a row of 3 features, the centroids have 2");

  const Eigen::MatrixXi confusion = confusion_matrix({0, 0, 1, 1, 2, 2}, {0, 1, 1, 1, 2, 0}, 3);
  CHECK(confusion(0, 0) == 1);
  CHECK(confusion(0, 1) == 1);
  CHECK(confusion(1, 1) == 2);
  CHECK(confusion(2, 0) == 1);
  CHECK(confusion.sum() == 6);
  CHECK(accuracy(confusion) == doctest::Approx(4.0 / 6.0));
  CHECK(accuracy(Eigen::MatrixXi::Zero(2, 2)) == 0.0);
}

TEST_CASE("leave-overlaps-out classification never scores a window against itself") {
  // Four windows of 10 frames: two of class 0 (rows 0 and 1, overlapping each other), two of
  // class 1 far apart. Row 0 left out with its overlapping neighbour leaves class 0 no
  // centroid, so it falls to class 1; rows 2 and 3 keep each other.
  Eigen::MatrixXd x(4, 1);
  x << 0, 0.2, 5, 5.4;
  const std::vector<FrameWindow> windows{{0, 10}, {5, 10}, {40, 10}, {80, 10}};
  const std::vector<int> out = classify_leaving_overlaps_out(x, {0, 0, 1, 1}, 2, windows);
  CHECK(out == std::vector<int>{1, 1, 1, 1});
  // With a third class-0 window that overlaps neither, rows 0 and 1 find class 0 again.
  Eigen::MatrixXd y(5, 1);
  y << 0, 0.2, 5, 5.4, 0.1;
  const std::vector<FrameWindow> more{{0, 10}, {5, 10}, {40, 10}, {80, 10}, {20, 10}};
  CHECK(classify_leaving_overlaps_out(y, {0, 0, 1, 1, 0}, 2, more) == std::vector<int>{0, 0, 1, 1, 0});
}

TEST_CASE("sliding windows lie inside the span") {
  const std::vector<FrameWindow> w = sliding_windows(10, 40, 10, 5);
  REQUIRE(w.size() == 5);
  CHECK(w.front().first == 10);
  CHECK(w.back().first == 30);
  CHECK(w.back().end() == 40);
  CHECK(sliding_windows(0, 9, 10, 5).empty());
}

TEST_CASE("the all-changes label order makes every change exactly once") {
  CHECK(all_changes_order(1) == std::vector<int>{0});
  CHECK(all_changes_order(2) == std::vector<int>{0, 1, 0});
  CHECK(all_changes_order(3) == std::vector<int>{0, 1, 0, 2, 1, 2, 0});
  for (int k = 2; k <= 6; ++k) {
    const std::vector<int> order = all_changes_order(k);
    REQUIRE(order.size() == std::size_t(k * (k - 1) + 1));
    CHECK(order.front() == 0);
    CHECK(order.back() == 0);
    std::set<std::pair<int, int>> changes;
    for (std::size_t i = 1; i < order.size(); ++i) {
      CHECK(order[i] != order[i - 1]);
      changes.insert({order[i - 1], order[i]});
    }
    CHECK(changes.size() == std::size_t(k * (k - 1)));
  }
}

TEST_CASE("switch latency from classified windows") {
  // 25 fps: label 0 for 100 frames, 1 for 100, then 0 for 100. Windows of 50 frames every 25.
  std::vector<int> schedule(300, 0);
  for (int t = 100; t < 200; ++t) schedule[std::size_t(t)] = 1;
  const std::vector<FrameWindow> windows = sliding_windows(0, 300, 50, 25);  // ends 50, 75, ..., 300
  REQUIRE(windows.size() == 11);
  // The window ending at 125 still says 0, the one ending at 150 says 1, at 175 a relapse to
  // 0, then 1 from the one ending at 200. Back to 0: the window ending at 250 says 0 and stays.
  //                         50 75 100 125 150 175 200 225 250 275 300
  const std::vector<int> predicted{0, 0, 0, 0, 1, 0, 1, 1, 0, 0, 0};
  SwitchLatency latency = switch_latency(schedule, windows, predicted, 25.0, 25);
  CHECK(latency.changes == 2);
  CHECK(latency.never == 0);
  REQUIRE(latency.seconds.size() == 2);
  // The relapse at 175 rules out 150 (confirm: 1 s = 25 frames); 200 is the first that holds.
  CHECK(latency.seconds[0] == doctest::Approx(100.0 / 25.0));
  // The window ending at 225 is still 1; the one ending at 250 is 0: 50 frames after 200.
  CHECK(latency.seconds[1] == doctest::Approx(50.0 / 25.0));
  // A model that never leaves label 0 never confirms the first change.
  latency = switch_latency(schedule, windows, std::vector<int>(11, 0), 25.0, 25);
  CHECK(latency.changes == 2);
  CHECK(latency.never == 1);
  REQUIRE(latency.seconds.size() == 1);
  CHECK(latency.seconds[0] == doctest::Approx(25.0 / 25.0));  // the window ending at 225
}

TEST_CASE("pattern features do not depend on the dancer's place or heading") {
  // Two joints: the root at height 1 bobbing 0.1 m, and an arm point circling it at 0.5 m.
  const double fps = 25;
  auto motion = [&](double yaw, double dx, double dz) {
    std::vector<float> xyz;
    for (int t = 0; t < 50; ++t) {
      const double root_y = 1.0 + 0.1 * std::sin(0.3 * t), angle = 0.2 * t + yaw;
      const double rx = dx + 0.01 * t * std::cos(yaw), rz = dz + 0.01 * t * std::sin(yaw);
      xyz.insert(xyz.end(), {float(rx), float(root_y), float(rz)});
      xyz.insert(xyz.end(), {float(rx + 0.5 * std::cos(angle)), float(root_y + 0.3), float(rz + 0.5 * std::sin(angle))});
    }
    return xyz;
  };
  const std::vector<float> a = motion(0, 0, 0), b = motion(1.1, 3.0, -2.0);
  const Eigen::VectorXd fa = pattern_features({a.data(), 50, 2, fps}), fb = pattern_features({b.data(), 50, 2, fps});
  REQUIRE(fa.size() == Eigen::Index(pattern_feature_count(2)));
  REQUIRE(fa.size() == 12);
  CHECK((fa - fb).cwiseAbs().maxCoeff() < 1e-4);
  // The arm point: height above the root 0.3 (no spread), horizontal distance 0.5 (no spread).
  CHECK(fa(6) == doctest::Approx(0.3).epsilon(1e-5));
  CHECK(fa(7) == doctest::Approx(0.0).epsilon(1e-3));
  CHECK(fa(8) == doctest::Approx(0.5).epsilon(1e-5));
  CHECK(fa(9) == doctest::Approx(0.0).epsilon(1e-3));
  // The root's mean height is about 1.
  CHECK(fa(10) == doctest::Approx(1.0).epsilon(0.02));
  CHECK(fa(11) > 0.05);
  // A window matrix of two windows gives the same rows.
  const Eigen::MatrixXd rows = window_pattern_features({a.data(), 50, 2, fps}, {{0, 25}, {25, 25}});
  CHECK(rows.rows() == 2);
  CHECK_THROWS_WITH(window_pattern_features({a.data(), 50, 2, fps}, {{40, 25}}), "pattern features: window [40, 65) is outside the 50 frames");
}

TEST_CASE("a schedule holds each label of its order, and a window is held only inside one label") {
  const std::vector<int> schedule = label_schedule({2, 0, 1}, 4);
  CHECK(schedule == std::vector<int>{2, 2, 2, 2, 0, 0, 0, 0, 1, 1, 1, 1});
  CHECK(held_label(schedule, {0, 4}) == 2);
  CHECK(held_label(schedule, {4, 4}) == 0);
  CHECK(held_label(schedule, {5, 3}) == 0);
  CHECK(held_label(schedule, {3, 2}) == -1);   // straddles the change at frame 4
  CHECK(held_label(schedule, {1, 11}) == -1);  // to the end, across both changes
  CHECK(held_label(schedule, {8, 4}) == 1);    // the last frames
  CHECK_THROWS_WITH(held_label(schedule, {9, 4}), "held label: the window runs past the schedule");
  CHECK(label_schedule({0, 1}, 0).empty());
}
