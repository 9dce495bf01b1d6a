// The FCRBM free-energy gradient (used by CD) against central finite differences, in double.
#include "model/fcrbm.hpp"
#include "model/fcrbm_energy.hpp"
#include "model/rng.hpp"

#include <doctest/doctest.h>

#include <string>
#include <utility>
#include <vector>

namespace {
using namespace groovenet;
using Params = FcrbmParamsT<double>;
using Matrix = Params::Matrix;

Matrix random_matrix(Rng& rng, int rows, int cols, double scale) {
  Matrix m(rows, cols);
  for (int j = 0; j < cols; ++j)
    for (int i = 0; i < rows; ++i) m(i, j) = scale * rng.normal();
  return m;
}

struct Problem {
  FcrbmDims dims;
  Params params;
  Matrix v, past, context;
  std::vector<int> labels;
};

Problem make_problem(int labels) {
  Problem pr;
  pr.dims = FcrbmDims{3, 4, 5, 6, 7, 2, 3, labels};
  Rng rng(42);
  Fcrbm model = Fcrbm::initialised(pr.dims, 7, 0.5f);
  pr.params = model.params.cast<double>();
  pr.params.a = random_matrix(rng, 3, 1, 0.3);
  pr.params.b = random_matrix(rng, 4, 1, 0.3);
  const int batch = 5;
  pr.v = random_matrix(rng, 3, batch, 1.0);
  pr.past = random_matrix(rng, pr.dims.past(), batch, 1.0);
  if (labels > 0) {
    for (int j = 0; j < batch; ++j) pr.labels.push_back(j % labels);
  } else {
    pr.context = random_matrix(rng, 3, batch, 1.0);
  }
  return pr;
}

Matrix context_of(const Problem& pr, const Params& p) {
  if (pr.labels.empty()) return pr.context;
  Matrix y(pr.dims.context, Eigen::Index(pr.labels.size()));
  for (std::size_t j = 0; j < pr.labels.size(); ++j) y.col(Eigen::Index(j)) = p.L.row(pr.labels[j]).transpose();
  return y;
}

double total_free_energy(const Problem& pr, const Params& p) {
  FcrbmConditioning<double> c;
  const Matrix y = context_of(pr, p);
  condition(p, pr.past, y, c);
  return free_energy(p, c, pr.v).sum();
}

void check_gradient(int labels) {
  Problem pr = make_problem(labels);
  FcrbmConditioning<double> c;
  const Matrix y = context_of(pr, pr.params);
  condition(pr.params, pr.past, y, c);
  Matrix s;
  hidden_input(pr.params, c, pr.v, s);
  sigmoid_in_place(s);
  Params grad = Params::zeros(pr.dims);
  accumulate_free_energy_gradient(pr.params, c, pr.past, y, pr.v, s, labels > 0 ? pr.labels.data() : nullptr, 1.0,
                                  grad);

  std::vector<std::pair<std::string, Matrix*>> analytic;
  grad.for_each([&](const char* name, Matrix& m, TensorGroup, bool) { analytic.emplace_back(name, &m); });
  std::size_t t = 0;
  int checked = 0;
  pr.params.for_each([&](const char* name, Matrix& w, TensorGroup, bool) {
    const Matrix& g = *analytic[t++].second;
    CHECK(g.rows() == w.rows());
    for (Eigen::Index i = 0; i < w.size(); ++i) {
      const double saved = w.data()[i];
      const double eps = 1e-5;
      w.data()[i] = saved + eps;
      const double up = total_free_energy(pr, pr.params);
      w.data()[i] = saved - eps;
      const double down = total_free_energy(pr, pr.params);
      w.data()[i] = saved;
      const double numeric = (up - down) / (2 * eps);
      INFO("tensor " << name << " element " << i);
      CHECK(g.data()[i] == doctest::Approx(numeric).epsilon(1e-6).scale(1.0));
      ++checked;
    }
  });
  CHECK(checked == int(pr.params.parameter_count()));
}
}  // namespace

TEST_CASE("FCRBM free-energy gradient matches finite differences (real-valued context)") { check_gradient(0); }

TEST_CASE("FCRBM free-energy gradient matches finite differences (label mode, through L)") { check_gradient(2); }

TEST_CASE("FCRBM free energy has its closed form on a hand-sized model") {
  // D = H = F = FA = FB = N = K = 1: F = 1/2 (v - a_hat)^2 - softplus(x) with
  // a_hat = a + Av*Ap*p*Ay*y and x = b + Bh*Bp*p*By*y + Wh*Wv*v*Wy*y.
  FcrbmDims dims{1, 1, 1, 1, 1, 1, 1, 0};
  Params p = Params::zeros(dims);
  p.a(0, 0) = 0.1; p.b(0, 0) = -0.2;
  p.Wv(0, 0) = 0.5; p.Wh(0, 0) = 2.0; p.Wy(0, 0) = 1.5;
  p.Ap(0, 0) = 0.3; p.Ay(0, 0) = 0.7; p.Av(0, 0) = 1.1;
  p.Bp(0, 0) = -0.4; p.By(0, 0) = 0.9; p.Bh(0, 0) = 0.6;
  Matrix v(1, 1), past(1, 1), y(1, 1);
  v << 0.8; past << -1.2; y << 2.0;
  FcrbmConditioning<double> c;
  condition(p, past, y, c);
  const double a_hat = 0.1 + 1.1 * 0.3 * -1.2 * 0.7 * 2.0;
  const double x = -0.2 + 0.6 * -0.4 * -1.2 * 0.9 * 2.0 + 2.0 * 0.5 * 0.8 * 1.5 * 2.0;
  CHECK(c.a_hat(0, 0) == doctest::Approx(a_hat).epsilon(1e-12));
  CHECK(free_energy(p, c, v)(0) == doctest::Approx(0.5 * (0.8 - a_hat) * (0.8 - a_hat) - std::log1p(std::exp(x))).epsilon(1e-12));
}
