#include "dance/context_selection.hpp"

#include "util/error.hpp"

#include <algorithm>
#include <string>

namespace groovenet::dance {

ContextProjection leave_out_context_rows(int full_rows, int descriptor_rows, const std::vector<int>& left_out, int clock_rows) {
  if (descriptor_rows < 0 || clock_rows < 0 || descriptor_rows + clock_rows >= full_rows) {
    throw Error("context selection: " + std::to_string(descriptor_rows) + " descriptor rows and " + std::to_string(clock_rows) +
                " clock rows in a context of " + std::to_string(full_rows));
  }
  const int leavable = descriptor_rows + clock_rows;
  std::vector<bool> dropped(std::size_t(leavable), false);
  int dropped_descriptors = 0;
  for (const int row : left_out) {
    if (row < 0 || row >= leavable) {
      throw Error("context selection: row " + std::to_string(row) + " is not one of the " + std::to_string(descriptor_rows) + " descriptors" +
                  (clock_rows > 0 ? " or the " + std::to_string(clock_rows) + " clock outputs" : std::string()));
    }
    if (dropped[std::size_t(row)]) throw Error("context selection: row " + std::to_string(row) + " is named twice");
    dropped[std::size_t(row)] = true;
    dropped_descriptors += row < descriptor_rows ? 1 : 0;
  }
  const int kept_descriptors = descriptor_rows - dropped_descriptors;
  if (kept_descriptors == 0) throw Error("context selection: every descriptor would be left out");

  ContextProjection projection;
  projection.components = kept_descriptors;
  projection.q = Eigen::MatrixXf::Zero(full_rows - int(left_out.size()), full_rows);
  Eigen::Index out = 0;
  for (int row = 0; row < full_rows; ++row) {
    if (row < leavable && dropped[std::size_t(row)]) continue;
    projection.q(out++, row) = 1.0f;
  }
  return projection;
}

std::vector<int> descriptor_indices(const std::vector<std::string>& names, const std::vector<std::string>& all_names) {
  std::vector<int> indices;
  for (const std::string& name : names) {
    const auto found = std::find(all_names.begin(), all_names.end(), name);
    if (found == all_names.end()) throw Error("context selection: no descriptor is called '" + name + "'");
    const int index = int(found - all_names.begin());
    if (std::find(indices.begin(), indices.end(), index) != indices.end()) throw Error("context selection: '" + name + "' is named twice");
    indices.push_back(index);
  }
  return indices;
}

}  // namespace groovenet::dance
