// The PCA context: components carry the variance they should, come out whitened and centred, the
// rows after the descriptors pass unchanged, and a model trained on the reduced context, unfolded,
// dances exactly as the reduced model does on the projected context.
#include "dance/context_pca.hpp"
#include "model/rng.hpp"
#include "unfolded_dance.hpp"
#include "util/error.hpp"

#include <doctest/doctest.h>

namespace {
using namespace groovenet;

// Contexts of 6 descriptors that are mixtures of 2 sources (a rank-2 subspace, offset from zero),
// then one clock row and the constant unit.
std::vector<TrainingSequence> rank_two_sequences() {
  Rng rng(3);
  Eigen::MatrixXf mixing(6, 2);
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 2; ++j) mixing(i, j) = rng.normal();
  std::vector<TrainingSequence> sequences(2);
  for (TrainingSequence& s : sequences) {
    const int frames = 400;
    s.motion = Eigen::MatrixXf::Zero(3, frames);
    s.context.resize(8, frames);
    for (int t = 0; t < frames; ++t) {
      const Eigen::Vector2f sources(3.0f * rng.normal(), 0.5f * rng.normal());
      s.context.col(t).head(6) = mixing * sources + Eigen::VectorXf::Constant(6, 0.7f);
      s.context(6, t) = std::sin(0.1f * float(t));
      s.context(7, t) = 1.0f;
    }
  }
  return sequences;
}
}  // namespace

TEST_CASE("context PCA: two components carry a rank-2 context, whitened and centred, the clock and constant pass") {
  const auto sequences = rank_two_sequences();
  const dance::ContextProjection one = dance::fit_context_pca(sequences, 6, 1);
  const dance::ContextProjection two = dance::fit_context_pca(sequences, 6, 2);
  CHECK(two.explained_fraction == doctest::Approx(1.0).epsilon(1e-5));
  CHECK(one.explained_fraction > 0.9);  // the first source has 36 times the second's variance
  CHECK(one.explained_fraction < 0.999);
  REQUIRE(two.q.rows() == 4);
  REQUIRE(two.q.cols() == 8);

  const auto reduced = dance::project_contexts(sequences, two);
  Eigen::MatrixXf all(4, 800);
  all << reduced[0].context, reduced[1].context;
  for (int c = 0; c < 2; ++c) {
    const float mean = all.row(c).mean();
    CHECK(mean == doctest::Approx(0.0).epsilon(1e-3));
    CHECK((all.row(c).array() - mean).square().mean() == doctest::Approx(1.0).epsilon(1e-3));
  }
  CHECK((all.row(0).array() * all.row(1).array()).mean() == doctest::Approx(0.0).epsilon(1e-3));
  CHECK(reduced[0].context.row(2).isApprox(sequences[0].context.row(6)));
  CHECK((reduced[1].context.row(3).array() == 1.0f).all());
  CHECK(reduced[0].motion.cols() == 400);

  const dance::ContextProjection none = dance::fit_context_pca(sequences, 6, 0);
  CHECK(none.q.rows() == 2);
  CHECK(none.explained_fraction == 0.0);
}

TEST_CASE("context PCA: an unfolded model dances on the full context as the reduced model does on Q y") {
  const auto sequences = rank_two_sequences();
  const dance::ContextProjection projection = dance::fit_context_pca(sequences, 6, 2);
  const FcrbmDims dims{3, 16, 12, 10, 10, 4, int(projection.q.rows()), 0};
  Fcrbm reduced = Fcrbm::initialised(dims, 9, 0.3f);
  const Fcrbm full = dance::unfold_context(reduced, projection);
  CHECK(full.dims.context == 8);
  CHECK_NOTHROW(full.validate());

  const float largest = test::largest_unfolded_difference(reduced, full, sequences[0], projection, 50);
  CHECK(largest < 1e-4f);

  // A checkpoint is saved unfolded and resumes folded: the round trip gives the reduced weights.
  const FcrbmParams back = dance::fold_context_weights(full.params, projection);
  CHECK(back.Wy.isApprox(reduced.params.Wy, 1e-4f));
  CHECK(back.Ay.isApprox(reduced.params.Ay, 1e-4f));
  CHECK(back.By.isApprox(reduced.params.By, 1e-4f));
  CHECK(back.Wv == reduced.params.Wv);
}

TEST_CASE("context PCA: bad requests are refused with the reason") {
  auto sequences = rank_two_sequences();
  CHECK_THROWS_WITH_AS(dance::fit_context_pca(sequences, 6, 7), "context PCA: 7 components asked of 6 descriptors", Error);
  CHECK_THROWS_WITH_AS(dance::fit_context_pca({}, 6, 2), "context PCA: no training sequences", Error);
  sequences[1].context(7, 5) = 0.0f;
  CHECK_THROWS_WITH_AS(dance::fit_context_pca(sequences, 6, 2), "context PCA: sequence 1: the last context row is not the constant 1", Error);
  const dance::ContextProjection projection = dance::fit_context_pca(rank_two_sequences(), 6, 2);
  const Fcrbm wrong = Fcrbm::initialised(FcrbmDims{3, 4, 4, 4, 4, 2, 5, 0}, 1);
  CHECK_THROWS_WITH_AS(dance::unfold_context(wrong, projection), "context projection: the model has 5 context units, the projection 4", Error);
  CHECK_THROWS_WITH_AS(dance::fold_context_weights(wrong.params, projection), "context projection: the full model has 5 context units, the projection 8", Error);
}
