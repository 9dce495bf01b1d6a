// Foot-contact clean-up: a foot sliding on the floor is held where it was, a foot in the air is
// left alone, two planted feet that the body turns on are turned back, and a foot only touching
// the floor is held in proportion. With TurnHold::two_feet a dancer may pivot on one foot but is
// turned back on two.
#include "allocation_counter.hpp"
#include "dance/foot_contact.hpp"
#include "util/error.hpp"

#include <doctest/doctest.h>

#include <cmath>

using groovenet::dance::FloorMove;
using groovenet::dance::FootContactCleanup;
using groovenet::dance::TurnHold;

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
  cleanup.configure({1, 2}, {2.5, TurnHold::none});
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

TEST_CASE("foot contact: two planted feet hold the body against sliding apart and against turning") {
  FootContactCleanup cleanup;
  cleanup.configure({1, 2}, {2.0, TurnHold::always});
  cleanup.move_for(pose(0, 0, 0));
  // The right foot alone slides 2 cm: the best rigid hold moves the body back by the mean, 1 cm.
  const FloorMove apart = cleanup.move_for(pose(0, 0, 0, 2));
  CHECK(apart.turn == doctest::Approx(0.0));
  CHECK(apart.apply(Eigen::Vector2d(5, 0)).x() == doctest::Approx(4.0));

  // The body turns 0.1 rad about its root with both feet down: the clean-up turns it back.
  FootContactCleanup turning, shifting;
  turning.configure({1, 2}, {2.0, TurnHold::always});
  shifting.configure({1, 2}, {2.0, TurnHold::none});
  shifting.move_for(pose(0, 0, 0));
  turning.move_for(pose(0, 0, 0));
  Eigen::Matrix3Xd turned = pose(0, 0, 0);
  const double c = std::cos(0.1), s = std::sin(0.1);
  for (int j = 0; j < 3; ++j) {
    const double x = turned(0, j), z = turned(2, j);
    turned(0, j) = c * x + s * z;
    turned(2, j) = -s * x + c * z;
  }
  const FloorMove back = turning.move_for(turned);
  // With TurnHold::none the turn is left to the dancer: only the centre of the feet is held.
  const FloorMove shift = shifting.move_for(turned);
  CHECK(shift.turn == 0.0);
  CHECK(shift.apply(Eigen::Vector2d(0, 0)).isApprox(Eigen::Vector2d(0, 0)));
  CHECK(back.turn == doctest::Approx(-0.1));
  for (int j = 1; j < 3; ++j) {
    CHECK(back.apply(floor_point(turned, j)).x() == doctest::Approx(pose(0, 0, 0)(0, j)));
    CHECK(back.apply(floor_point(turned, j)).y() == doctest::Approx(0.0).epsilon(1e-9));
  }
}

TEST_CASE("foot contact: a foot only touching the floor is held in proportion") {
  FootContactCleanup lifted;
  lifted.configure({1, 2}, {2.0, TurnHold::none});
  lifted.move_for(pose(0, 0, 40));  // sets the floor at 0
  // At 3 cm, half-way through the release band [2, 4] cm: weight 0.5, held by half its 3 cm slide.
  lifted.move_for(pose(0, 3, 40));
  const FloorMove half = lifted.move_for(pose(3, 3, 40));
  CHECK(half.apply(Eigen::Vector2d(0, 0)).x() == doctest::Approx(-1.5));
}

TEST_CASE("foot contact: off, reset and bad settings") {
  FootContactCleanup off;
  off.configure({1, 2}, {0, TurnHold::none});
  CHECK_FALSE(off.enabled());
  off.move_for(pose(0, 0, 30));
  CHECK(off.move_for(pose(5, 0, 30)).is_identity());

  FootContactCleanup cleanup;
  cleanup.configure({1}, {2.5, TurnHold::always});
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
  CHECK_THROWS_WITH_AS(cleanup.configure({}, {2.5, TurnHold::none}), "foot-contact clean-up: the skeleton names no foot joints", groovenet::Error);
  CHECK_THROWS_WITH_AS(cleanup.configure({1}, {-1, TurnHold::none}), "foot-contact clean-up: the contact height must be >= 0, got -1.000000", groovenet::Error);
}

namespace {
// Joints: 0 the root, 1 and 2 the left ankle and toe, 3 and 4 the right ankle and toe; the body
// turned by `turn` about the root, the right foot `right_height` up.
Eigen::Matrix3Xd two_foot_pose(double turn, double right_height) {
  Eigen::Matrix3Xd p(3, 5);
  p.col(0) << 0, 90, 0;
  p.col(1) << -10, 0, 0;
  p.col(2) << -10, 0, 15;
  p.col(3) << 10, right_height, 0;
  p.col(4) << 10, right_height, 15;
  const double c = std::cos(turn), s = std::sin(turn);
  for (int j = 0; j < 5; ++j) {
    const double x = p(0, j), z = p(2, j);
    p(0, j) = c * x + s * z;
    p(2, j) = -s * x + c * z;
  }
  return p;
}

double turn_held(TurnHold turns, double right_height) {
  FootContactCleanup cleanup;
  cleanup.configure({1, 2, 3, 4}, {2.0, turns}, {0, 0, 1, 1});
  cleanup.move_for(two_foot_pose(0, right_height));
  return cleanup.move_for(two_foot_pose(0.1, right_height)).turn;
}
}  // namespace

TEST_CASE("foot contact: with two-feet turns a dancer pivots on one foot but is turned back on two") {
  // Both feet down: turned back as with every turn held.
  CHECK(turn_held(TurnHold::two_feet, 0) == doctest::Approx(-0.1));
  CHECK(turn_held(TurnHold::always, 0) == doctest::Approx(-0.1));
  // The right foot 30 cm up: the left foot's ankle and toe are held, but the turn on it is the
  // dancer's, and only the foot's centre is kept in place.
  CHECK(turn_held(TurnHold::two_feet, 30) == 0.0);
  CHECK(turn_held(TurnHold::always, 30) == doctest::Approx(-0.1));
  // The right foot at 3 cm, half-way through the release band: half the turn is held.
  CHECK(turn_held(TurnHold::two_feet, 3) == doctest::Approx(-0.05));
  CHECK(turn_held(TurnHold::none, 0) == 0.0);

  // Without the foot grouping, the left ankle and toe would count as two feet.
  FootContactCleanup ungrouped;
  ungrouped.configure({1, 2, 3, 4}, {2.0, TurnHold::two_feet});
  ungrouped.move_for(two_foot_pose(0, 30));
  CHECK(ungrouped.move_for(two_foot_pose(0.1, 30)).turn == doctest::Approx(-0.1));
  CHECK_THROWS_WITH_AS(ungrouped.configure({1, 2}, {2.0, TurnHold::two_feet}, {0}),
                       "foot-contact clean-up: 1 feet named for 2 foot joints", groovenet::Error);
}

TEST_CASE("foot contact: the feet are the skeleton's limbs that hold foot joints, and the turn settings are named") {
  // 0 root; 1 left hip, 2 left ankle, 3 left toe, 4 left foot side; 5 right hip, 6 right ankle,
  // 7 right toe, 8 right foot side (the Tang skeleton's shape).
  const std::vector<int> parents = {-1, 0, 1, 2, 2, 0, 5, 6, 6};
  CHECK(groovenet::dance::feet_of({8, 7, 4, 3}, parents) == std::vector<int>{0, 0, 1, 1});
  CHECK(groovenet::dance::feet_of({7, 3}, parents) == std::vector<int>{0, 1});
  CHECK(groovenet::dance::feet_of({1, 3}, parents) == std::vector<int>{0, 0});  // a hip above its toe: one limb
  CHECK(groovenet::dance::feet_of({0, 3}, parents) == std::vector<int>{0, 1});  // the root is a limb of its own
  CHECK_THROWS_WITH_AS(groovenet::dance::feet_of({9}, parents), "foot-contact clean-up: foot joint 9 is not a joint", groovenet::Error);
  for (TurnHold hold : {TurnHold::none, TurnHold::two_feet, TurnHold::always})
    CHECK(groovenet::dance::turn_hold_from_name(groovenet::dance::turn_hold_name(hold)) == hold);
  CHECK(std::string(groovenet::dance::turn_hold_name(TurnHold::two_feet)) == "two-feet");
  CHECK_THROWS_WITH_AS(groovenet::dance::turn_hold_from_name("both"),
                       "foot-contact clean-up: turns must be none, two-feet or always, got 'both'", groovenet::Error);
}
