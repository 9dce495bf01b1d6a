// The cache of fitted takes gives back exactly what was stored: a run from the cache must train
// as a run that fitted the takes itself. The skeleton travels as BVH text, which rounds offsets
// to 10 digits, so offsets and the frame time are checked bit for bit on values that text rounds.
#include "tang_take_cache.hpp"
#include "temporary_folder.hpp"
#include "text_files.hpp"

#include <doctest/doctest.h>

#include <cstring>
#include <cmath>
#include <filesystem>
#include <string>

using namespace groovenet;
namespace fs = std::filesystem;

namespace {
using motion::Channel;

dance::DanceTake take_named(const std::string& name, double scale) {
  std::vector<motion::Joint> joints(3);
  joints[0] = {"Hips", -1, Eigen::Vector3d(0.1 * scale, 1.0 / 3.0, 0.0),
               {Channel::x_position, Channel::y_position, Channel::z_position, Channel::z_rotation, Channel::x_rotation,
                Channel::y_rotation}, false};
  joints[1] = {"Spine", 0, Eigen::Vector3d(2.0 / 7.0, scale / 3.0, -1.0 / 9.0),
               {Channel::z_rotation, Channel::x_rotation, Channel::y_rotation}, false};
  joints[2] = {"Spine_End", 1, Eigen::Vector3d(0.0, 1.0 / 11.0, std::sqrt(2.0)), {}, true};
  dance::DanceTake take;
  take.name = name;
  take.motion.skeleton = motion::Skeleton(joints);
  take.motion.frame_time = 1.0 / 30.0;
  take.motion.frames.resize(4, 9);
  for (Eigen::Index i = 0; i < take.motion.frames.size(); ++i) take.motion.frames.data()[i] = scale * double(i) / 7.0;
  take.descriptor_dimension = 2;
  take.descriptors = {0.1f, 1.0f / 3.0f, -2.5f, 7.0f / 9.0f, 0.0f, 1e-7f, 3.0f, 4.0f, 5.0f, 6.0f};
  take.song_offset_frames = 17;
  return take;
}

bool same_bits(const void* a, const void* b, std::size_t bytes) { return std::memcmp(a, b, bytes) == 0; }

void check_same_take(const dance::DanceTake& got, const dance::DanceTake& want) {
  CHECK(got.name == want.name);
  REQUIRE(got.motion.skeleton.joint_count() == want.motion.skeleton.joint_count());
  for (std::size_t j = 0; j < want.motion.skeleton.joint_count(); ++j) {
    CHECK(got.motion.skeleton.joint(j).name == want.motion.skeleton.joint(j).name);
    CHECK(got.motion.skeleton.joint(j).parent == want.motion.skeleton.joint(j).parent);
    CHECK(got.motion.skeleton.joint(j).channels == want.motion.skeleton.joint(j).channels);
    CHECK(same_bits(got.motion.skeleton.joint(j).offset.data(), want.motion.skeleton.joint(j).offset.data(), 3 * sizeof(double)));
  }
  CHECK(same_bits(&got.motion.frame_time, &want.motion.frame_time, sizeof(double)));
  REQUIRE(got.motion.frames.rows() == want.motion.frames.rows());
  REQUIRE(got.motion.frames.cols() == want.motion.frames.cols());
  CHECK(same_bits(got.motion.frames.data(), want.motion.frames.data(), std::size_t(want.motion.frames.size()) * sizeof(double)));
  CHECK(got.descriptor_dimension == want.descriptor_dimension);
  CHECK(got.descriptors == want.descriptors);
  CHECK(got.song_offset_frames == want.song_offset_frames);
}
}  // namespace

TEST_CASE("the take cache gives back offsets, frame time, frames and descriptors bit for bit, and the split") {
  test::TemporaryFolder folder("groovenet-cache-test");
  cli::LoadedTakes stored;
  stored.train = {take_named("DANCE_C_1", 1.0), take_named("DANCE_W_3", 1.7)};
  stored.validation = {take_named("DANCE_T_2", 0.9)};
  stored.foot_joints = {2, 1};
  const std::string path = (folder.path / "tang.cbor").string();
  cli::write_tang_cache(path, stored);

  std::string why;
  const auto loaded = cli::read_tang_cache(path, &why);
  REQUIRE_MESSAGE(loaded.has_value(), why);
  CHECK(loaded->foot_joints == stored.foot_joints);
  REQUIRE(loaded->train.size() == 2);
  REQUIRE(loaded->validation.size() == 1);
  check_same_take(loaded->train[0], stored.train[0]);
  check_same_take(loaded->train[1], stored.train[1]);
  check_same_take(loaded->validation[0], stored.validation[0]);
}

TEST_CASE("a damaged or absent take cache is not trusted, and says why") {
  test::TemporaryFolder folder("groovenet-cache-test");
  const std::string path = (folder.path / "tang.cbor").string();
  std::string why;
  CHECK_FALSE(cli::read_tang_cache(path, &why).has_value());
  CHECK(why == "no cache yet");

  cli::LoadedTakes stored;
  stored.train = {take_named("DANCE_C_1", 1.0)};
  cli::write_tang_cache(path, stored);
  std::string bytes = cli::read_text_file(path);
  bytes.resize(bytes.size() / 2);
  cli::write_file_atomically(path, bytes.data(), bytes.size());
  CHECK_FALSE(cli::read_tang_cache(path, &why).has_value());
  CHECK(why.find("unreadable (") == 0);
  CHECK(why.find("rebuilding it") != std::string::npos);
}
