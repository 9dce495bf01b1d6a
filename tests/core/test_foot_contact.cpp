// Foot-contact clean-up: a foot sliding on the floor is held where it was, a foot in the air is
// left alone, two feet down share the hold, and a partly lifted foot is held in proportion.
#include "allocation_counter.hpp"
#include "dance/foot_contact.hpp"
#include "util/error.hpp"

#include <doctest/doctest.h>

#include <cmath>

using groovenet::dance::FootContactCleanup;

namespace {
// Joints: 0 the root, 1 and 2 the feet; centimetres, y up.
Eigen::Matrix3Xd pose(double x, double left_height, double right_height, double right_offset = 0) {
  Eigen::Matrix3Xd p(3, 3);
  p.col(0) << x, 90, 0;
  p.col(1) << x - 10, left_height, 0;
  p.col(2) << x + 10 + right_offset, right_height, 0;
  return p;
}
}  // namespace

TEST_CASE("foot contact: a foot on the floor is held while the body slides; a foot in the air is not") {
  FootContactCleanup cleanup;
  cleanup.configure({1, 2}, 2.5);
  // The right foot is 30 cm up; the left is on the floor while the whole body slides 1 cm a frame.
  CHECK(cleanup.shift_for(pose(0, 0, 30)).isZero());
  double shown_left = -10;
  for (int t = 1; t < 20; ++t) {
    const Eigen::Vector2d shift = cleanup.shift_for(pose(t, 0, 30));
    shown_left = (t - 10) + shift.x();
    CHECK(shown_left == doctest::Approx(-10.0));
    CHECK(shift.y() == doctest::Approx(0.0));
  }
  // Both feet lifted above the contact height (the floor stays at 0): nothing is shifted.
  for (int t = 20; t < 25; ++t) CHECK(cleanup.shift_for(pose(t, 10, 30)).isZero());
}

TEST_CASE("foot contact: two feet down share the hold; a half-lifted foot is held in proportion") {
  FootContactCleanup cleanup;
  cleanup.configure({1, 2}, 2.0);
  cleanup.shift_for(pose(0, 0, 0));
  // Both on the floor; the right foot alone slides 2 cm: the body moves back by the mean, 1 cm.
  CHECK(cleanup.shift_for(pose(0, 0, 0, 2)).x() == doctest::Approx(-1.0));

  FootContactCleanup lifted;
  lifted.configure({1, 2}, 2.0);
  lifted.shift_for(pose(0, 0, 40));  // sets the floor at 0
  // The left foot at h = 1 cm of 2: weight 2 - 2^0.5 = 0.586, held by that share of its 3 cm slide.
  lifted.shift_for(pose(0, 1, 40));
  CHECK(lifted.shift_for(pose(3, 1, 40)).x() == doctest::Approx(-3.0 * (2.0 - std::sqrt(2.0))));
}

TEST_CASE("foot contact: off, reset and bad settings") {
  FootContactCleanup off;
  off.configure({1, 2}, 0);
  CHECK_FALSE(off.enabled());
  off.shift_for(pose(0, 0, 30));
  CHECK(off.shift_for(pose(5, 0, 30)).isZero());

  FootContactCleanup cleanup;
  cleanup.configure({1}, 2.5);
  cleanup.shift_for(pose(0, 0, 30));
  cleanup.reset();
  CHECK(cleanup.shift_for(pose(50, 0, 30)).isZero());  // after a reset nothing is held from before
  {
    const Eigen::Matrix3Xd next = pose(51, 0, 30);
    const std::size_t before = groovenet::testing::allocation_count();
    const Eigen::Vector2d shift = cleanup.shift_for(next);
    CHECK(groovenet::testing::allocation_count() == before);
    CHECK(shift.x() == doctest::Approx(-1.0));
  }
  CHECK_THROWS_WITH_AS(cleanup.configure({}, 2.5), "foot-contact clean-up: the skeleton names no foot joints", groovenet::Error);
  CHECK_THROWS_WITH_AS(cleanup.configure({1}, -1), "foot-contact clean-up: the contact height must be >= 0, got -1.000000", groovenet::Error);
}
