#include "metrics/style_judge.hpp"

#include "util/error.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

namespace groovenet::metrics {
namespace {

Eigen::Vector3d velocity(const JointPositions& p, std::size_t t, std::size_t joint) {
  const std::size_t a = t == 0 ? 0 : t - 1, b = std::min(t + 1, p.frames - 1);
  return (p.at(b, joint) - p.at(a, joint)) * (p.fps / double(b - a));
}

double mean_speed(const JointPositions& p, const std::vector<std::size_t>& joints) {
  double sum = 0;
  for (std::size_t t = 0; t < p.frames; ++t)
    for (std::size_t j : joints) sum += velocity(p, t, j).norm();
  return sum / double(p.frames * joints.size());
}

void check_part(const std::vector<std::size_t>& joints, std::size_t count, const char* part) {
  if (joints.empty()) throw Error(std::string("style features: the body's ") + part + " has no joints");
  for (std::size_t j : joints)
    if (j >= count)
      throw Error(std::string("style features: joint ") + std::to_string(j) + " of the " + part + " is not one of the clip's " +
                  std::to_string(count));
}

StyleCrossValidation tally(const std::vector<std::string>& styles) {
  StyleCrossValidation out;
  out.styles = styles;
  for (const std::string& s : styles) out.per_style.push_back({s, 0, 0, 0, 0, std::vector<int>(styles.size(), 0)});
  return out;
}

std::size_t index_of(const std::vector<std::string>& names, const std::string& name) {
  return std::size_t(std::find(names.begin(), names.end(), name) - names.begin());
}

// Adds one take's verdicts to the counts (its style is added to `out.styles` if missing).
void add_take(StyleCrossValidation& out, const std::string& style, const std::vector<std::string>& verdicts) {
  if (index_of(out.styles, style) == out.styles.size()) {
    out.styles.push_back(style);
    for (StyleAccuracy& a : out.per_style) a.judged_as.push_back(0);
    out.per_style.push_back({style, 0, 0, 0, 0, std::vector<int>(out.styles.size(), 0)});
  }
  StyleAccuracy& a = out.per_style[index_of(out.styles, style)];
  for (const std::string& v : verdicts) {
    ++a.clips;
    a.clips_correct += v == style ? 1 : 0;
    const std::size_t k = index_of(out.styles, v);
    if (k < a.judged_as.size()) ++a.judged_as[k];
  }
  ++a.takes;
  a.takes_correct += majority_style(verdicts) == style ? 1 : 0;
  out.clips += int(verdicts.size());
  out.clips_correct += int(std::count(verdicts.begin(), verdicts.end(), style));
  ++out.takes;
  out.takes_correct += majority_style(verdicts) == style ? 1 : 0;
}

std::vector<std::string> sorted_styles(const std::vector<StyleExample>& a, const std::vector<StyleExample>& b = {}) {
  std::vector<std::string> styles;
  for (const auto* set : {&a, &b})
    for (const StyleExample& e : *set) styles.push_back(e.style);
  std::sort(styles.begin(), styles.end());
  styles.erase(std::unique(styles.begin(), styles.end()), styles.end());
  return styles;
}

// The takes in the order they first appear, with their clips.
std::vector<std::pair<std::string, std::vector<const StyleExample*>>> by_take(const std::vector<StyleExample>& clips) {
  std::vector<std::pair<std::string, std::vector<const StyleExample*>>> takes;
  for (const StyleExample& e : clips) {
    auto it = std::find_if(takes.begin(), takes.end(), [&](const auto& t) { return t.first == e.take; });
    if (it == takes.end()) {
      takes.push_back({e.take, {}});
      it = takes.end() - 1;
    }
    it->second.push_back(&e);
  }
  return takes;
}

void judge_takes(StyleCrossValidation& out, const StyleJudge& judge, const std::vector<const StyleExample*>& take) {
  std::vector<std::string> verdicts;
  for (const StyleExample* e : take) verdicts.push_back(judge.judge(e->features).style);
  add_take(out, take.front()->style, verdicts);
  if (index_of(judge.styles(), take.front()->style) == judge.styles().size()) out.takes_without_reference.push_back(take.front()->take);
}
}  // namespace

const char* style_feature_name(int feature) {
  static const char* const names[kStyleFeatureCount] = {"body speed (m/s)",       "hand speed (m/s)",     "foot speed (m/s)",
                                                         "head speed (m/s)",       "pelvis rise and fall (m/s)", "floor travel (m/s)",
                                                         "pose extent (m)",        "hand height over the pelvis (m)",
                                                         "acceleration (m/s²)"};
  if (feature < 0 || feature >= kStyleFeatureCount) throw Error("style features: no feature " + std::to_string(feature));
  return names[feature];
}

Eigen::VectorXd style_features(const JointPositions& clip, const BodyParts& parts) {
  clip.require(3, "style features");
  check_part({parts.pelvis}, clip.joints, "pelvis");
  check_part(parts.head, clip.joints, "head");
  check_part(parts.hands, clip.joints, "hands");
  check_part(parts.feet, clip.joints, "feet");
  std::vector<std::size_t> all(clip.joints);
  std::iota(all.begin(), all.end(), std::size_t(0));

  Eigen::VectorXd f = Eigen::VectorXd::Zero(kStyleFeatureCount);
  f(kBodySpeed) = mean_speed(clip, all);
  f(kHandSpeed) = mean_speed(clip, parts.hands);
  f(kFootSpeed) = mean_speed(clip, parts.feet);
  f(kHeadSpeed) = mean_speed(clip, parts.head);
  double rise = 0, floor = 0, extent = 0, hands = 0, acceleration = 0;
  for (std::size_t t = 0; t < clip.frames; ++t) {
    const Eigen::Vector3d v = velocity(clip, t, parts.pelvis);
    rise += std::abs(v.y());
    floor += std::hypot(v.x(), v.z());
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for (std::size_t j = 0; j < clip.joints; ++j) centroid += clip.at(t, j);
    centroid /= double(clip.joints);
    double spread = 0;
    for (std::size_t j = 0; j < clip.joints; ++j) spread += (clip.at(t, j) - centroid).squaredNorm();
    extent += std::sqrt(spread / double(clip.joints));
    for (std::size_t h : parts.hands) hands += (clip.at(t, h).y() - clip.at(t, parts.pelvis).y()) / double(parts.hands.size());
    if (t > 0 && t + 1 < clip.frames)
      for (std::size_t j = 0; j < clip.joints; ++j)
        acceleration += ((clip.at(t + 1, j) - 2 * clip.at(t, j) + clip.at(t - 1, j)) * clip.fps * clip.fps).norm() / double(clip.joints);
  }
  const double n = double(clip.frames);
  f(kPelvisRise) = rise / n;
  f(kFloorSpeed) = floor / n;
  f(kExtent) = extent / n;
  f(kHandHeight) = hands / n;
  f(kAcceleration) = acceleration / (n - 2);
  return f;
}

std::vector<JointPositions> style_windows(const JointPositions& positions, double window_s, double hop_s) {
  if (!(window_s > 0) || !(hop_s > 0) || !(positions.fps > 0))
    throw Error("style windows: the window, the hop and the frame rate must be positive");
  const auto window = std::size_t(std::lround(window_s * positions.fps));
  const auto hop = std::max<std::size_t>(1, std::size_t(std::lround(hop_s * positions.fps)));
  std::vector<JointPositions> out;
  for (std::size_t start = 0; window > 0 && start + window <= positions.frames; start += hop)
    out.push_back({positions.xyz + 3 * start * positions.joints, window, positions.joints, positions.fps});
  return out;
}

StyleJudge::StyleJudge(std::vector<StyleExample> references, int k) : references_(std::move(references)), k_(k) {
  if (references_.empty()) throw Error("style judge: needs at least one reference clip");
  if (k < 1) throw Error("style judge: k must be at least 1, got " + std::to_string(k));
  const Eigen::Index d = references_.front().features.size();
  Eigen::MatrixXd x(Eigen::Index(references_.size()), d);
  for (std::size_t i = 0; i < references_.size(); ++i) {
    if (references_[i].features.size() != d)
      throw Error("style judge: reference clip " + std::to_string(i) + " of " + references_[i].take + " has " +
                  std::to_string(references_[i].features.size()) + " features, the first " + std::to_string(d));
    x.row(Eigen::Index(i)) = references_[i].features.transpose();
  }
  mean_ = x.colwise().mean();
  const Eigen::MatrixXd centred = x.rowwise() - mean_;
  deviation_ = (centred.array().square().colwise().sum() / double(std::max<Eigen::Index>(1, x.rows() - 1))).sqrt();
  for (Eigen::Index i = 0; i < d; ++i)
    if (!(deviation_(i) > 1e-12)) deviation_(i) = 1.0;
  scaled_ = centred.array().rowwise() / deviation_.array();

  std::map<std::string, std::map<std::string, int>> clips;  // style -> take -> clips
  for (const StyleExample& e : references_) ++clips[e.style][e.take];
  for (const auto& [style, takes] : clips) styles_.push_back(style);
  for (const StyleExample& e : references_) weights_.push_back(1.0 / (double(clips[e.style].size()) * clips[e.style][e.take]));
}

Eigen::VectorXd StyleJudge::standardised(const Eigen::VectorXd& features) const {
  if (features.size() != mean_.size())
    throw Error("style judge: a clip has " + std::to_string(features.size()) + " features, the references " + std::to_string(mean_.size()));
  return ((features.transpose() - mean_).array() / deviation_.array()).transpose();
}

StyleVerdict StyleJudge::judge(const Eigen::VectorXd& features) const {
  const Eigen::RowVectorXd x = standardised(features).transpose();
  const Eigen::VectorXd distance = (scaled_.rowwise() - x).rowwise().squaredNorm();
  std::vector<std::size_t> order(references_.size());
  std::iota(order.begin(), order.end(), std::size_t(0));
  const std::size_t k = std::min<std::size_t>(std::size_t(k_), order.size());
  std::partial_sort(order.begin(), order.begin() + std::ptrdiff_t(k), order.end(), [&](std::size_t a, std::size_t b) {
    return distance(Eigen::Index(a)) < distance(Eigen::Index(b)) || (distance(Eigen::Index(a)) == distance(Eigen::Index(b)) && a < b);
  });
  std::vector<std::string> seen;  // styles in the order of their nearest neighbour
  std::vector<double> votes;
  double total = 0;
  for (std::size_t i = 0; i < k; ++i) {
    const StyleExample& e = references_[order[i]];
    std::size_t s = index_of(seen, e.style);
    if (s == seen.size()) {
      seen.push_back(e.style);
      votes.push_back(0);
    }
    votes[s] += weights_[order[i]];
    total += weights_[order[i]];
  }
  const std::size_t best = std::size_t(std::max_element(votes.begin(), votes.end()) - votes.begin());
  return {seen[best], votes[best] / total};
}

StyleCrossValidation leave_one_take_out(const std::vector<StyleExample>& clips, int k) {
  StyleCrossValidation out = tally(sorted_styles(clips));
  for (const auto& [take, members] : by_take(clips)) {
    std::vector<StyleExample> others;
    for (const StyleExample& e : clips)
      if (e.take != take) others.push_back(e);
    if (others.empty()) throw Error("style cross-validation: needs clips of at least two takes");
    judge_takes(out, StyleJudge(std::move(others), k), members);
  }
  return out;
}

StyleCrossValidation judge_held_out(const std::vector<StyleExample>& references, const std::vector<StyleExample>& held_out, int k) {
  StyleCrossValidation out = tally(sorted_styles(references, held_out));
  const StyleJudge judge(references, k);
  for (const auto& [take, members] : by_take(held_out)) judge_takes(out, judge, members);
  return out;
}

std::string majority_style(const std::vector<std::string>& labels) {
  std::map<std::string, int> counts;
  for (const std::string& l : labels) ++counts[l];
  std::string best;
  int most = 0;
  for (const auto& [style, count] : counts)
    if (count > most) {
      best = style;
      most = count;
    }
  return best;
}

std::optional<double> style_switch_seconds(const std::vector<double>& window_end_s, const std::vector<std::string>& labels, double join_s,
                                           const std::string& target) {
  if (window_end_s.size() != labels.size())
    throw Error("style switch: " + std::to_string(window_end_s.size()) + " window times for " + std::to_string(labels.size()) + " labels");
  std::vector<std::string> before;
  for (std::size_t i = 0; i < labels.size(); ++i)
    if (!(window_end_s[i] > join_s)) before.push_back(labels[i]);
  if (!before.empty() && majority_style(before) == target) return std::nullopt;
  for (std::size_t i = 0; i < labels.size(); ++i) {
    if (!(window_end_s[i] > join_s) || labels[i] != target) continue;
    bool holds = true;
    for (std::size_t j = i, count = 0; j < labels.size() && holds; ++j) {
      count += labels[j] == target ? 1 : 0;
      holds = 2 * count > j - i + 1;
    }
    if (holds) return window_end_s[i] - join_s;
  }
  return std::nullopt;
}

}  // namespace groovenet::metrics
