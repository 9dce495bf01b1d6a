// Foot-contact clean-up: a foot sliding on the floor is held where it was, a foot in the air is
// left alone, a turn on planted feet is the dancer's, and a foot only touching the floor is held
// in proportion.
#include "allocation_counter.hpp"
#include "dance/foot_contact.hpp"
#include "util/error.hpp"

#include <doctest/doctest.h>

#include <cmath>

using groovenet::dance::FloorMove;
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

Eigen::Vector2d floor_point(const Eigen::Matrix3Xd& p, int joint) { return {p(0, joint), p(2, joint)}; }
}  // namespace

TEST_CASE("foot contact: a foot on the floor is held while the body slides, a foot in the air is not") {
  FootContactCleanup cleanup;
  cleanup.configure({1, 2}, 2.5, 3);
  // The right foot is 30 cm up; the left is on the floor while the whole body slides 1 cm a frame.
  CHECK(cleanup.move_for(pose(0, 0, 30)).is_identity());
  for (int t = 1; t < 20; ++t) {
    const Eigen::Matrix3Xd p = pose(t, 0, 30);
    const FloorMove move = cleanup.move_for(p);
    CHECK(move.turn == 0.0);
    const Eigen::Vector2d left = move.apply(floor_point(p, 1));
    CHECK(left.x() == doctest::Approx(-10.0));
    CHECK(left.y() == doctest::Approx(0.0));
    CHECK(move.apply(floor_point(p, 0)).x() == doctest::Approx(0.0));  // the body is shifted with it
  }
  // Both feet well above the floor (held weight 0 from 2 contact heights up): nothing moves.
  for (int t = 20; t < 25; ++t) CHECK(cleanup.move_for(pose(t, 10, 30)).is_identity());
}

TEST_CASE("foot contact: two planted feet hold the body against sliding apart, and a turn on them is left alone") {
  FootContactCleanup cleanup;
  cleanup.configure({1, 2}, 2.0, 3);
  cleanup.move_for(pose(0, 0, 0));
  // The right foot alone slides 2 cm: the best shift moves the body back by the mean, 1 cm.
  const FloorMove apart = cleanup.move_for(pose(0, 0, 0, 2));
  CHECK(apart.turn == 0.0);
  CHECK(apart.apply(Eigen::Vector2d(5, 0)).x() == doctest::Approx(4.0));

  // The body turns 0.1 rad about its root with both feet down: only the feet's centre is held.
  FootContactCleanup shifting;
  shifting.configure({1, 2}, 2.0, 3);
  shifting.move_for(pose(0, 0, 0));
  Eigen::Matrix3Xd turned = pose(0, 0, 0);
  const double c = std::cos(0.1), s = std::sin(0.1);
  for (int j = 0; j < 3; ++j) {
    const double x = turned(0, j), z = turned(2, j);
    turned(0, j) = c * x + s * z;
    turned(2, j) = -s * x + c * z;
  }
  const FloorMove shift = shifting.move_for(turned);
  CHECK(shift.turn == 0.0);
  CHECK(shift.apply(Eigen::Vector2d(0, 0)).isApprox(Eigen::Vector2d(0, 0)));
}

TEST_CASE("foot contact: a foot only touching the floor is held in proportion") {
  FootContactCleanup lifted;
  lifted.configure({1, 2}, 2.0, 3);
  lifted.move_for(pose(0, 0, 40));  // sets the floor at 0
  // At 3 cm, half-way through the release band [2, 4] cm: weight 0.5, held by half its 3 cm slide.
  lifted.move_for(pose(0, 3, 40));
  const FloorMove half = lifted.move_for(pose(3, 3, 40));
  CHECK(half.apply(Eigen::Vector2d(0, 0)).x() == doctest::Approx(-1.5));
}

TEST_CASE("foot contact: off, reset and bad settings") {
  FootContactCleanup off;
  off.configure({1, 2}, 0, 3);
  CHECK_FALSE(off.enabled());
  off.move_for(pose(0, 0, 30));
  CHECK(off.move_for(pose(5, 0, 30)).is_identity());

  FootContactCleanup cleanup;
  cleanup.configure({1}, 2.5, 3);
  cleanup.move_for(pose(0, 0, 30));
  cleanup.reset();
  CHECK(cleanup.move_for(pose(50, 0, 30)).is_identity());  // after a reset nothing is held from before
  {
    const Eigen::Matrix3Xd next = pose(51, 0, 30);
    const std::size_t before = groovenet::testing::allocation_count();
    const FloorMove move = cleanup.move_for(next);
    CHECK(groovenet::testing::allocation_count() == before);
    CHECK(move.offset.x() == doctest::Approx(-1.0));
  }
  CHECK_THROWS_WITH_AS(cleanup.configure({}, 2.5, 3), "foot-contact clean-up: the skeleton names no foot joints", groovenet::Error);
  CHECK_THROWS_WITH_AS(cleanup.configure({1}, -1, 3), "foot-contact clean-up: the contact height must be >= 0, got -1.000000", groovenet::Error);
  CHECK_THROWS_WITH_AS(cleanup.configure({3}, 2.5, 3), "foot-contact clean-up: foot joint 3 is not a joint", groovenet::Error);
}
