#include "dance/output_smoother.hpp"

#include "util/error.hpp"

#include <string>

namespace groovenet::dance {

void validate_output_smoothing(const OutputSmoothing& smoothing, const char* who) {
  if (!(smoothing.amount >= 0.0f && smoothing.amount < 1.0f))
    throw Error(std::string(who) + ": output smoothing must be in [0, 1), got " + std::to_string(smoothing.amount));
  if (smoothing.order < 1 || smoothing.order > OutputSmoothing::kMaxOrder)
    throw Error(std::string(who) + ": the output smoothing order must be 1 to " + std::to_string(OutputSmoothing::kMaxOrder) + ", got " +
                std::to_string(smoothing.order));
}

void OutputSmoother::resize(Eigen::Index dimension) {
  sections_.assign(std::size_t(OutputSmoothing::kMaxOrder), Eigen::VectorXd::Zero(dimension));
  primed_ = false;
}

void OutputSmoother::configure(const OutputSmoothing& smoothing) {
  validate_output_smoothing(smoothing, "performer");
  // A section added while running starts from the last output, so the change does not jump.
  if (primed_)
    for (int k = settings_.order; k < smoothing.order; ++k) sections_[std::size_t(k)] = sections_[std::size_t(settings_.order - 1)];
  settings_ = smoothing;
}

const Eigen::VectorXd& OutputSmoother::filter(const Eigen::VectorXd& frame) {
  const int order = settings_.order;
  if (!primed_ || settings_.amount == 0.0f) {
    for (int k = 0; k < order; ++k) sections_[std::size_t(k)] = frame;
    primed_ = true;
    return sections_[std::size_t(order - 1)];
  }
  const double gain = 1.0 - double(settings_.amount);
  const Eigen::VectorXd* input = &frame;
  for (int k = 0; k < order; ++k) {
    Eigen::VectorXd& y = sections_[std::size_t(k)];
    y += gain * (*input - y);
    input = &y;
  }
  return sections_[std::size_t(order - 1)];
}

}  // namespace groovenet::dance
