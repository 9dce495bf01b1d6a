#pragma once
// Fitting the style classifier (style_classifier.hpp): the running features of each training
// song, sampled every so often after the settle time, and a multinomial logistic regression on
// them, standardised, with every style weighing the same however many songs it has (and every
// song of a style the same however long it is), and an L2 penalty on the weights.
#include "dance/style_model.hpp"

#include <Eigen/Core>

#include <vector>

namespace groovenet::dance {

struct StyleTrainingSettings {
  double fps = 25.0;
  double window_seconds = 4.0;
  double settle_seconds = 6.0;
  double sample_seconds = 0.5;  // one feature row per this much music
  double ridge = 0.05;          // L2 penalty on the standardised weights (the loss is a mean)
};

// The features a classifier has after each sample_seconds of a song, from its settle time on
// (rows x StyleFeatures::size()); descriptors are frames x DescriptorConfig::size().
Eigen::MatrixXf style_feature_rows(const std::vector<float>& descriptors, const StyleTrainingSettings& settings);

// One matrix of rows per song with its style (0..kStyleCount-1). A style without songs gets a
// bias far below the others: the classifier never names it. Throws groovenet::Error for no rows.
StyleModel fit_style_model(const std::vector<Eigen::MatrixXf>& rows, const std::vector<int>& styles,
                           const StyleTrainingSettings& settings);

}  // namespace groovenet::dance
