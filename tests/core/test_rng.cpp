// Mt19937 must give std::mt19937's stream exactly (the Rng's promise that native and WASM draw
// the same numbers rests on the standard's definition of that stream), and Rng::fill_uniform the
// same values as calls of uniform(), whatever the runs' lengths and where they meet the state's
// regeneration.
#include "model/mt19937.hpp"
#include "model/rng.hpp"

#include <doctest/doctest.h>

#include <random>
#include <vector>

using namespace groovenet;

TEST_CASE("Mt19937 gives std::mt19937's stream, after construction and after seed()") {
  for (std::uint32_t seed : {0u, 1u, 5489u, 77u, 0xFFFFFFFFu}) {
    Mt19937 ours(seed);
    std::mt19937 standard(seed);
    bool same = true;
    for (int i = 0; i < 5000; ++i) same = same && ours() == standard();
    ours.seed(seed + 3);
    standard.seed(seed + 3);
    for (int i = 0; i < 2000; ++i) same = same && ours() == standard();
    INFO("seed " << seed);
    CHECK(same);
  }
  Mt19937 default_seeded;
  std::mt19937 standard_default;
  CHECK(default_seeded() == standard_default());
}

TEST_CASE("Rng::fill_uniform gives the values of as many calls of uniform(), interleaved with single draws") {
  Rng bulk(42), single(42);
  std::vector<float> values(1500);
  bool same = true;
  // Run lengths chosen to start and end runs on both sides of the 624-word regenerations.
  for (std::size_t n : {1u, 623u, 624u, 5u, 1500u, 0u, 700u, 1u}) {
    bulk.fill_uniform(values.data(), n);
    for (std::size_t i = 0; i < n; ++i) same = same && values[i] == single.uniform();
    same = same && bulk.uniform() == single.uniform();
    same = same && bulk.normal() == single.normal();
  }
  CHECK(same);
  for (std::size_t i = 0; i < 1500; ++i) CHECK((values[i] >= 0.0f && values[i] < 1.0f));
}
