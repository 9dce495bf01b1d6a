#pragma once
// A judge of dance style built only on real motion: a few kinetic features of a clip of joint
// positions (how fast the body and each of its parts move, how far the root travels, how wide
// the pose is, how high the hands are, how sharply it accelerates), standardised by the real
// clips' statistics, and a vote of the k nearest real clips. It reads nothing but positions, so
// it judges real motion, the model's dances and the baselines the same way. The motion's
// dominant period is left out: its peak jumps between a beat and a bar from clip to clip, and
// with it the judge recognised fewer of the validation takes' clips, not more.
#include "metrics/joint_positions.hpp"

#include <Eigen/Core>

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace groovenet::metrics {

// Joints of each part, by index into the positions' joints; a part holding several joints is
// their mean.
struct BodyParts {
  std::size_t pelvis = 0;
  std::vector<std::size_t> head, hands, feet;
};

// The features, in this order (speeds in m/s, lengths in m).
enum StyleFeature : int {
  kBodySpeed,     // mean joint speed over all joints
  kHandSpeed,
  kFootSpeed,
  kHeadSpeed,
  kPelvisRise,    // mean vertical speed of the pelvis (rise and fall)
  kFloorSpeed,    // the pelvis's speed on the floor plane (travel)
  kExtent,        // RMS distance of the joints from their centroid (the pose's spread)
  kHandHeight,    // hands' height above the pelvis
  kAcceleration,  // mean joint acceleration, m/s^2
  kStyleFeatureCount
};
const char* style_feature_name(int feature);

// Velocities are central differences over +-1 frame, which halves the mocap's frame-to-frame
// jitter without the lag of a longer filter. Throws groovenet::Error under 3 frames, or when a
// part's joint is not one of the positions'.
Eigen::VectorXd style_features(const JointPositions& clip, const BodyParts& parts);

// Views of consecutive clips of window_s seconds starting every hop_s seconds (the last one
// ending at or before the end). None when the positions are shorter than one window.
std::vector<JointPositions> style_windows(const JointPositions& positions, double window_s, double hop_s);

struct StyleExample {
  std::string style;  // e.g. "C"
  std::string take;   // the clips of one take share it
  Eigen::VectorXd features;
};

struct StyleVerdict {
  std::string style;
  double confidence = 0;  // the winner's share of the vote, in (0, 1]
};

// The k nearest reference clips by Euclidean distance of standardised features vote, each with
// weight 1 / (takes of its style x clips of its take): every style casts the same total weight
// over its clips and every take of a style the same share of it. The kNN estimate of a style's
// density is (its neighbours' count) / (its clips), so this is the vote of a uniform prior over
// the styles, as the songs judged are (one per style and take, not one per clip); an unweighted
// vote would hand a clip between styles to waltz, the style with the most takes. Ties go to the
// nearer neighbours' order, so the verdict is deterministic.
class StyleJudge {
 public:
  // Throws groovenet::Error without references, with k < 1, or with features of different sizes.
  StyleJudge(std::vector<StyleExample> references, int k);
  StyleVerdict judge(const Eigen::VectorXd& features) const;
  // The features scaled as the judge compares them: the references' mean removed, over their
  // standard deviation.
  Eigen::VectorXd standardised(const Eigen::VectorXd& features) const;
  const std::vector<std::string>& styles() const { return styles_; }

 private:
  std::vector<StyleExample> references_;
  std::vector<double> weights_;
  std::vector<std::string> styles_;
  Eigen::MatrixXd scaled_;  // references x features
  Eigen::RowVectorXd mean_, deviation_;
  int k_;
};

// Counts of clips and takes judged, per true style; a take is judged by its clips' majority.
struct StyleAccuracy {
  std::string style;
  int clips = 0, clips_correct = 0;
  int takes = 0, takes_correct = 0;
  std::vector<int> judged_as;  // clips judged as each style of StyleCrossValidation::styles
};
struct StyleCrossValidation {
  std::vector<std::string> styles;   // sorted
  std::vector<StyleAccuracy> per_style;
  int clips = 0, clips_correct = 0, takes = 0, takes_correct = 0;
  // A take's style that no reference holds cannot be recognised: such takes are counted (in
  // per_style and the totals), and named here.
  std::vector<std::string> takes_without_reference;
};

// Each take's clips judged against the clips of every other take.
StyleCrossValidation leave_one_take_out(const std::vector<StyleExample>& clips, int k);
// The clips of `held_out` judged against `references`.
StyleCrossValidation judge_held_out(const std::vector<StyleExample>& references, const std::vector<StyleExample>& held_out, int k);

// The style most windows were judged (ties: the first of them in sorted order); empty for none.
std::string majority_style(const std::vector<std::string>& labels);

// Seconds after `join_s` at which the judged style becomes `target` and stays on it: the first
// window ending after the join that is judged `target` and from which `target` holds more than
// half of the windows at every later point, its end time minus join_s. A run of `target` that
// gives way again does not count, while a lone window judged otherwise later on (the judge's own
// noise on real motion) does not undo the switch. None ("never") when no window qualifies, and
// when most windows ending by the join were judged `target` already: a dance judged the second
// style all along did not switch to it. window_end_s rises; one label per window.
std::optional<double> style_switch_seconds(const std::vector<double>& window_end_s, const std::vector<std::string>& labels,
                                           double join_s, const std::string& target);

}  // namespace groovenet::metrics
