// Leaving descriptors (and beat clock outputs) out of the context: the rows named go, the others
// (the constant unit too) pass unchanged and in order, a model trained on the smaller context dances on the full
// one exactly as it does on the rows kept (with zero weights on the rows left out), and bad
// requests are refused with the reason.
#include "dance/context_selection.hpp"
#include "model/rng.hpp"
#include "unfolded_dance.hpp"
#include "util/error.hpp"

#include <doctest/doctest.h>

namespace {
using namespace groovenet;

// Contexts of 5 descriptors, one clock row and the constant unit.
TrainingSequence sequence_of(int frames, std::uint64_t seed) {
  Rng rng(seed);
  TrainingSequence s;
  s.motion = Eigen::MatrixXf::Zero(3, frames);
  s.context.resize(7, frames);
  for (int t = 0; t < frames; ++t) {
    for (int r = 0; r < 6; ++r) s.context(r, t) = rng.normal();
    s.context(6, t) = 1.0f;
  }
  return s;
}
}  // namespace

TEST_CASE("context selection: the rows left out go, the rest pass in order") {
  const dance::ContextProjection projection = dance::leave_out_context_rows(7, 5, {3, 1});
  REQUIRE(projection.q.rows() == 5);
  REQUIRE(projection.q.cols() == 7);
  CHECK(projection.components == 3);
  const auto projected = dance::project_contexts({sequence_of(20, 2)}, projection);
  const TrainingSequence original = sequence_of(20, 2);
  const int kept[] = {0, 2, 4, 5, 6};
  for (int r = 0; r < 5; ++r) CHECK(projected[0].context.row(r) == original.context.row(kept[r]));
  CHECK((projected[0].context.row(4).array() == 1.0f).all());

  CHECK(dance::leave_out_context_rows(7, 5, {}).q.isIdentity());
}

TEST_CASE("context selection: a beat clock row may be left out beside descriptors; the constant unit stays") {
  // Row 5 is the clock's; leaving it and descriptor 0 out keeps 4 descriptors and the constant.
  const dance::ContextProjection projection = dance::leave_out_context_rows(7, 5, {5, 0}, 1);
  REQUIRE(projection.q.rows() == 5);
  CHECK(projection.components == 4);
  const auto projected = dance::project_contexts({sequence_of(20, 3)}, projection);
  const TrainingSequence original = sequence_of(20, 3);
  const int kept[] = {1, 2, 3, 4, 6};
  for (int r = 0; r < 5; ++r) CHECK(projected[0].context.row(r) == original.context.row(kept[r]));
  CHECK((projected[0].context.row(4).array() == 1.0f).all());
  // Leaving out only the clock's row keeps every descriptor.
  CHECK(dance::leave_out_context_rows(7, 5, {5}, 1).components == 5);
  CHECK_THROWS_WITH_AS(dance::leave_out_context_rows(7, 5, {6}, 1),
                       "context selection: row 6 is not one of the 5 descriptors or the 1 clock outputs", Error);

  // A model trained without the clock's row ignores it on the full context.
  const FcrbmDims dims{3, 16, 12, 10, 10, 4, int(projection.q.rows()), 0};
  const Fcrbm reduced = Fcrbm::initialised(dims, 6, 0.3f);
  const Fcrbm full = dance::unfold_context(reduced, projection);
  CHECK(full.params.Wy.row(5).isZero());
  TrainingSequence song = sequence_of(40, 9);
  song.context.row(5).setConstant(40.0f);
  CHECK(test::largest_unfolded_difference(reduced, full, song, projection, 40) < 1e-4f);
}

TEST_CASE("context selection: an unfolded model ignores the rows left out and dances as the smaller one") {
  const dance::ContextProjection projection = dance::leave_out_context_rows(7, 5, {0, 4});
  const FcrbmDims dims{3, 16, 12, 10, 10, 4, int(projection.q.rows()), 0};
  const Fcrbm reduced = Fcrbm::initialised(dims, 5, 0.3f);
  const Fcrbm full = dance::unfold_context(reduced, projection);
  REQUIRE(full.dims.context == 7);
  CHECK(full.params.Wy.row(0).isZero());
  CHECK(full.params.Wy.row(4).isZero());
  CHECK(full.params.Wy.row(1) == reduced.params.Wy.row(0));

  TrainingSequence song = sequence_of(40, 8);
  song.context.row(0).setConstant(50.0f);  // what is left out may be anything
  song.context.row(4).setConstant(-50.0f);
  const float largest = test::largest_unfolded_difference(reduced, full, song, projection, 40);
  CHECK(largest < 1e-4f);

  // A checkpoint is saved unfolded and resumes folded: the round trip gives the reduced weights.
  const FcrbmParams back = dance::fold_context_weights(full.params, projection);
  CHECK(back.Wy.isApprox(reduced.params.Wy, 1e-5f));
  CHECK(back.Ay.isApprox(reduced.params.Ay, 1e-5f));
  CHECK(back.By.isApprox(reduced.params.By, 1e-5f));
  CHECK(back.Wv == reduced.params.Wv);
  const Fcrbm wrong = Fcrbm::initialised(FcrbmDims{3, 4, 4, 4, 4, 2, 6, 0}, 1);
  CHECK_THROWS_WITH_AS(dance::unfold_context(wrong, projection), "context projection: the model has 6 context units, the projection 5", Error);
  CHECK_THROWS_WITH_AS(dance::fold_context_weights(wrong.params, projection), "context projection: the full model has 6 context units, the projection 7", Error);
}

TEST_CASE("context selection: descriptor names map to their rows; bad requests are refused with the reason") {
  const std::vector<std::string> names = {"rms", "bark_00", "tristimulus_1", "dissonance"};
  CHECK(dance::descriptor_indices({"dissonance", "rms"}, names) == std::vector<int>{3, 0});
  CHECK_THROWS_WITH_AS(dance::descriptor_indices({"rms", "loudness"}, names), "context selection: no descriptor is called 'loudness'", Error);
  CHECK_THROWS_WITH_AS(dance::descriptor_indices({"rms", "rms"}, names), "context selection: 'rms' is named twice", Error);
  CHECK_THROWS_WITH_AS(dance::leave_out_context_rows(7, 5, {5}), "context selection: row 5 is not one of the 5 descriptors", Error);
  CHECK_THROWS_WITH_AS(dance::leave_out_context_rows(7, 5, {2, 2}), "context selection: row 2 is named twice", Error);
  CHECK_THROWS_WITH_AS(dance::leave_out_context_rows(7, 2, {0, 1}),
                       "context selection: every descriptor would be left out", Error);
  CHECK_THROWS_WITH_AS(dance::leave_out_context_rows(7, 7, {}), "context selection: 7 descriptor rows and 0 clock rows in a context of 7", Error);
}
