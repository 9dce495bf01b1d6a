#include "motion/bvh.hpp"
#include "motion/kinematics.hpp"
#include "util/error.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <fstream>
#include <sstream>

using namespace groovenet::motion;

namespace {
// A two-joint arm plus a leg with a different channel order and a position channel on a child.
const char* const kSmallBvh = R"(HIERARCHY
ROOT Hips
{
	OFFSET 0 0 0
	CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
	JOINT Arm
	{
		OFFSET 10 0 0
		CHANNELS 3 Xrotation Yrotation Zrotation
		End Site
		{
			OFFSET 0 5 0
		}
	}
	JOINT Leg
	{
		OFFSET 0 -20 0
		CHANNELS 2 Yposition Zrotation
		End Site
		{
			OFFSET 0 -30 0
		}
	}
}
MOTION
Frames: 2
Frame Time: 0.04
0 100 0 0 0 0 0 0 0 -20 0
1 100 2 90 0 0 0 90 0 -25 90
)";

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return {};
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

Eigen::Vector3d position(const Eigen::Matrix3Xd& pose, const Skeleton& s, const char* name) {
  return pose.col(s.find(name));
}
}  // namespace

TEST_CASE("bvh: a synthetic hierarchy parses, and known rotations give known positions") {
  const Motion m = parse_bvh(kSmallBvh, "small.bvh");
  const Skeleton& s = m.skeleton;
  REQUIRE(s.joint_count() == 5);
  CHECK(s.channel_count() == 11);
  CHECK(m.frame_time == doctest::Approx(0.04));
  CHECK(s.joint(s.find("Arm_End")).end_site);
  CHECK(s.joint(s.find("Leg")).parent == 0);
  CHECK(to_string(s.rotation_order(0)) == "ZXY");
  CHECK(to_string(s.rotation_order(s.find("Leg"))) == "ZXY");  // Z listed, X and Y completed

  Eigen::Matrix3Xd pose(3, 5);
  forward_kinematics(s, m.frames.row(0).data(), pose);
  CHECK((position(pose, s, "Hips") - Eigen::Vector3d(0, 100, 0)).norm() < 1e-12);
  CHECK((position(pose, s, "Arm_End") - Eigen::Vector3d(10, 105, 0)).norm() < 1e-12);
  CHECK((position(pose, s, "Leg_End") - Eigen::Vector3d(0, 50, 0)).norm() < 1e-12);  // Yposition -20 replaces the offset

  // Frame 1: hips at (1,100,2) turned 90 degrees about Z (X -> Y); the arm turned 90 about Y
  // locally; the leg moved down to -25 and turned 90 about Z.
  forward_kinematics(s, m.frames.row(1).data(), pose);
  // Arm joint: hips + Rz(90) * (10,0,0) = (1, 110, 2).
  CHECK((position(pose, s, "Arm") - Eigen::Vector3d(1, 110, 2)).norm() < 1e-12);
  // Arm end: arm + Rz(90) Ry(90) (0,5,0) = arm + Rz(90) (0,5,0) = arm + (-5,0,0).
  CHECK((position(pose, s, "Arm_End") - Eigen::Vector3d(-4, 110, 2)).norm() < 1e-12);
  // Leg: hips + Rz(90) (0,-25,0) = (1 + 25, 100, 2); end: + Rz(180) (0,-30,0) = (0, 30, 0).
  CHECK((position(pose, s, "Leg") - Eigen::Vector3d(26, 100, 2)).norm() < 1e-12);
  CHECK((position(pose, s, "Leg_End") - Eigen::Vector3d(26, 130, 2)).norm() < 1e-12);
}

TEST_CASE("bvh: read -> write -> read is exact to 1e-6 on a synthetic file") {
  const Motion a = parse_bvh(kSmallBvh, "small.bvh");
  const Motion b = parse_bvh(write_bvh(a), "written.bvh");
  REQUIRE(b.skeleton.joint_count() == a.skeleton.joint_count());
  for (std::size_t j = 0; j < a.skeleton.joint_count(); ++j) {
    CHECK(b.skeleton.joint(j).name == a.skeleton.joint(j).name);
    CHECK(b.skeleton.joint(j).parent == a.skeleton.joint(j).parent);
    CHECK(b.skeleton.joint(j).channels == a.skeleton.joint(j).channels);
    CHECK((b.skeleton.joint(j).offset - a.skeleton.joint(j).offset).norm() < 1e-12);
  }
  CHECK((b.frames - a.frames).cwiseAbs().maxCoeff() < 1e-6);
  CHECK(b.frame_time == doctest::Approx(a.frame_time));
}

TEST_CASE("bvh: bad input gives errors that name the source and the line") {
  auto replaced = [](std::string from, std::string to) {
    std::string text = kSmallBvh;
    text.replace(text.find(from), from.size(), to);
    return text;
  };
  CHECK_THROWS_WITH(parse_bvh(replaced("Xrotation Yrotation Zrotation", "Xrotation Qrotation Zrotation"), "bad.bvh"),
                    doctest::Contains("bad.bvh:9: joint 'Arm': unknown channel name 'Qrotation'"));
  CHECK_THROWS_WITH(parse_bvh(replaced("1 100 2 90", "1 100 2 nan"), "nan.bvh"),
                    doctest::Contains("nan.bvh:29: frame value: 'nan' is not a finite number"));
  CHECK_THROWS_WITH(parse_bvh(replaced("1 100 2 90 0 0 0 90 0 -25 90", "1 100 2 90 0 0 0 0 90 -25"), "short.bvh"),
                    doctest::Contains("short.bvh:29: frame 1 has 10 values, expected 11"));
  CHECK_THROWS_WITH(parse_bvh(replaced("Frames: 2", "Frames: 3"), "count.bvh"),
                    doctest::Contains("count.bvh:30: file ends after 2 frames, the header says 3"));
  CHECK_THROWS_WITH(parse_bvh(replaced("Frames: 2", "Frames: 1"), "extra.bvh"),
                    doctest::Contains("extra.bvh:29: more frames than the header's 1"));
  CHECK_THROWS_WITH(parse_bvh(replaced("Frames: 2", "Frames: 0"), "zero.bvh"),
                    doctest::Contains("zero.bvh:26: the file has zero frames"));
  CHECK_THROWS_WITH(parse_bvh(std::string(kSmallBvh).substr(0, 200), "cut.bvh"),
                    doctest::Contains("cut.bvh:"));
  CHECK_THROWS_WITH(parse_bvh(replaced("OFFSET 10 0 0", "OFFSET 10 zero 0"), "offset.bvh"),
                    doctest::Contains("offset.bvh:8: OFFSET value: 'zero' is not a number"));
  CHECK_THROWS_WITH(parse_bvh("", "empty.bvh"), doctest::Contains("empty.bvh:1: file ends where 'HIERARCHY' was expected"));
}

TEST_CASE("bvh: the Bandai clip reads, round-trips to 1e-6 and stands upright") {
  const std::string path = std::string(GROOVENET_SHARED_DATA_DIR) + "/bandai/dataset-1_dance-short_normal_001.bvh";
  const std::string text = read_text(path);
  if (text.empty()) {
    MESSAGE("skipped: " << path << " is not present (../shared/data holds the test data)");
    return;
  }
  const Motion m = parse_bvh(text, path);
  CHECK(m.frames.rows() == 1901);
  CHECK(m.frame_time == doctest::Approx(1.0 / 30).epsilon(1e-5));
  int real_joints = 0;
  for (const Joint& j : m.skeleton.joints()) real_joints += j.end_site ? 0 : 1;
  CHECK(real_joints == 22);
  CHECK(m.skeleton.channel_count() == 22 * 6);
  CHECK(m.frames(0, 6) == doctest::Approx(1.70155));
  CHECK(m.frames(1900, m.frames.cols() - 1) == doctest::Approx(-16.5734).epsilon(1e-3));

  const Motion again = parse_bvh(write_bvh(m), "written.bvh");
  CHECK((again.frames - m.frames).cwiseAbs().maxCoeff() < 1e-6);

  // Y is up: the head is about a metre and a half above the lowest toe in the first frame.
  Eigen::Matrix3Xd pose(3, m.skeleton.joint_count());
  forward_kinematics(m.skeleton, m.frames.row(0).data(), pose);
  const double head = position(pose, m.skeleton, "Head").y();
  const double toe = std::min(position(pose, m.skeleton, "Toes_L").y(), position(pose, m.skeleton, "Toes_R").y());
  MESSAGE("Bandai frame 0: head height above the toes " << head - toe);
  CHECK(head - toe > 130);
  CHECK(head - toe < 190);
}
