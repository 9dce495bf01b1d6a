#include "model/fcrbm.hpp"

#include "model/rng.hpp"
#include "util/error.hpp"

#include <string>
#include <utility>
#include <vector>

namespace groovenet {

void FcrbmDims::validate() const {
  const std::pair<const char*, int> sizes[] = {{"visible", visible}, {"hidden", hidden}, {"factors", factors},
                                               {"factors_a", factors_a}, {"factors_b", factors_b},
                                               {"order", order}, {"context", context}};
  for (const auto& [name, value] : sizes)
    if (value <= 0) throw Error("FCRBM size '" + std::string(name) + "' must be positive, got " + std::to_string(value));
  if (labels < 0) throw Error("FCRBM size 'labels' must be 0 (real context) or positive, got " + std::to_string(labels));
}

bool FcrbmDims::operator==(const FcrbmDims& o) const {
  return visible == o.visible && hidden == o.hidden && factors == o.factors && factors_a == o.factors_a &&
         factors_b == o.factors_b && order == o.order && context == o.context && labels == o.labels;
}

template <class Scalar>
FcrbmParamsT<Scalar> FcrbmParamsT<Scalar>::zeros(const FcrbmDims& d) {
  FcrbmParamsT p;
  p.a = Matrix::Zero(d.visible, 1);
  p.b = Matrix::Zero(d.hidden, 1);
  p.Wv = Matrix::Zero(d.visible, d.factors);
  p.Wh = Matrix::Zero(d.hidden, d.factors);
  p.Wy = Matrix::Zero(d.context, d.factors);
  p.Ap = Matrix::Zero(d.past(), d.factors_a);
  p.Ay = Matrix::Zero(d.context, d.factors_a);
  p.Av = Matrix::Zero(d.visible, d.factors_a);
  p.Bp = Matrix::Zero(d.past(), d.factors_b);
  p.By = Matrix::Zero(d.context, d.factors_b);
  p.Bh = Matrix::Zero(d.hidden, d.factors_b);
  p.L = d.label_mode() ? Matrix::Zero(d.labels, d.context) : Matrix();
  return p;
}

template <class Scalar>
std::size_t FcrbmParamsT<Scalar>::parameter_count() const {
  std::size_t n = 0;
  for_each([&](const char*, const Matrix& m, TensorGroup, bool) { n += std::size_t(m.size()); });
  return n;
}

template struct FcrbmParamsT<float>;
template struct FcrbmParamsT<double>;

Fcrbm Fcrbm::initialised(const FcrbmDims& dims, std::uint32_t seed, float scale) {
  dims.validate();
  Fcrbm model{dims, FcrbmParams::zeros(dims)};
  Rng rng(seed);
  model.params.for_each([&](const char*, FcrbmParams::Matrix& m, TensorGroup group, bool) {
    if (group == TensorGroup::bias) return;
    for (Eigen::Index j = 0; j < m.cols(); ++j)
      for (Eigen::Index i = 0; i < m.rows(); ++i) m(i, j) = scale * rng.normal();
  });
  return model;
}

std::string shape_string(Eigen::Index rows, Eigen::Index cols, bool is_vector) {
  return is_vector ? "[" + std::to_string(rows) + "]" : "[" + std::to_string(rows) + "," + std::to_string(cols) + "]";
}

void Fcrbm::validate(const std::string& source) const {
  dims.validate();
  const FcrbmParams expected = FcrbmParams::zeros(dims);
  FcrbmParams& actual = const_cast<FcrbmParams&>(params);
  std::vector<std::pair<std::string, const FcrbmParams::Matrix*>> have;
  actual.for_each([&](const char* name, FcrbmParams::Matrix& m, TensorGroup, bool) { have.emplace_back(name, &m); });
  std::size_t i = 0;
  expected.for_each([&](const char* name, const FcrbmParams::Matrix& e, TensorGroup, bool is_vector) {
    if (i >= have.size()) throw Error(source + ": tensor '" + name + "' is missing");
    const FcrbmParams::Matrix& m = *have[i++].second;
    if (m.rows() != e.rows() || m.cols() != e.cols())
      throw Error(source + ": tensor '" + name + "' has shape " + shape_string(m.rows(), m.cols(), false) +
                  ", expected " + shape_string(e.rows(), e.cols(), is_vector));
  });
  if (i != have.size()) throw Error(source + ": tensor '" + have[i].first + "' is not expected for these dimensions");
}

}  // namespace groovenet
