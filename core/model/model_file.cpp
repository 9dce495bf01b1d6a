#include "model/model_file.hpp"

#include "util/error.hpp"

#include <cmath>
#include <cstring>
#include <map>

namespace groovenet {
namespace {
using nlohmann::json;
constexpr char kMagic[8] = {'G', 'R', 'V', 'N', 'F', 'C', 'R', 'B'};
constexpr std::size_t kPreamble = 16;

std::size_t align_up(std::size_t n) { return (n + kModelTensorAlignment - 1) / kModelTensorAlignment * kModelTensorAlignment; }

void put_u32(std::vector<std::uint8_t>& out, std::size_t at, std::uint32_t value) {
  for (int i = 0; i < 4; ++i) out[at + i] = std::uint8_t(value >> (8 * i));
}
std::uint32_t get_u32(const std::uint8_t* p) {
  return std::uint32_t(p[0]) | std::uint32_t(p[1]) << 8 | std::uint32_t(p[2]) << 16 | std::uint32_t(p[3]) << 24;
}

struct NamedTensor {
  std::string name;
  FcrbmParams::Matrix* matrix;
  bool is_vector;
};

// The tensors a file with these dims (and optional training state) must hold, in file order.
std::vector<NamedTensor> expected_tensors(FcrbmParams& params, FcrbmParams* increments) {
  std::vector<NamedTensor> out;
  params.for_each([&](const char* name, FcrbmParams::Matrix& m, TensorGroup, bool v) { out.push_back({name, &m, v}); });
  if (increments)
    increments->for_each([&](const char* name, FcrbmParams::Matrix& m, TensorGroup, bool v) {
      out.push_back({std::string("increment.") + name, &m, v});
    });
  return out;
}

json dims_to_json(const FcrbmDims& d) {
  return {{"visible", d.visible}, {"hidden", d.hidden}, {"factors", d.factors}, {"factors_a", d.factors_a},
          {"factors_b", d.factors_b}, {"order", d.order}, {"context", d.context}, {"labels", d.labels}};
}

// Field access that names the missing or mistyped field.
class Reader {
 public:
  Reader(const json& root, std::string source) : root_(root), source_(std::move(source)) {}
  const json& field(const json& object, const std::string& path, const char* key) const {
    if (!object.is_object() || !object.contains(key)) fail("header field '" + path + "' is missing");
    return object.at(key);
  }
  int integer(const json& object, const std::string& prefix, const char* key) const {
    const std::string path = prefix + key;
    const json& value = field(object, path, key);
    if (!value.is_number_integer()) fail("header field '" + path + "' must be an integer, got " + value.dump());
    return value.get<int>();
  }
  double number(const json& object, const std::string& prefix, const char* key) const {
    const std::string path = prefix + key;
    const json& value = field(object, path, key);
    if (!value.is_number()) fail("header field '" + path + "' must be a number, got " + value.dump());
    return value.get<double>();
  }
  std::vector<float> floats(const json& value, const std::string& path, std::size_t expected) const {
    if (!value.is_array()) fail("header field '" + path + "' must be an array of numbers");
    if (value.size() != expected)
      fail("header field '" + path + "' has " + std::to_string(value.size()) + " values, expected " + std::to_string(expected));
    std::vector<float> out;
    for (const json& v : value) {
      if (!v.is_number()) fail("header field '" + path + "' holds a non-number: " + v.dump());
      out.push_back(v.get<float>());
    }
    return out;
  }
  [[noreturn]] void fail(const std::string& message) const { throw Error(source_ + ": " + message); }
  const json& root() const { return root_; }

 private:
  const json& root_;
  std::string source_;
};

json normalizer_to_json(const Normalizer& n) { return {{"mean", n.mean}, {"std", n.std}}; }

Normalizer normalizer_from_json(const Reader& r, const json& parent, const std::string& name, std::size_t dimension) {
  Normalizer n;
  if (!parent.contains(name)) return n;
  const json& object = parent.at(name);
  const std::string path = "normalizer." + name + ".";
  const json& mean = r.field(object, path + "mean", "mean");
  const json& std = r.field(object, path + "std", "std");
  if (mean.is_array() && mean.empty() && std.is_array() && std.empty()) return n;
  n.mean = r.floats(mean, path + "mean", dimension);
  n.std = r.floats(std, path + "std", dimension);
  for (std::size_t i = 0; i < n.std.size(); ++i)
    if (!(n.std[i] > 0.0f) || !std::isfinite(n.std[i]))
      r.fail("header field '" + path + "std' value " + std::to_string(i) + " must be positive and finite");
  return n;
}

void check_metadata(const ModelFile& file, const std::string& where) {
  const FcrbmDims& d = file.model.dims;
  const ModelMetadata& m = file.metadata;
  auto check_normalizer = [&](const Normalizer& n, const char* name, int dimension) {
    if (n.mean.size() != n.std.size() || (!n.mean.empty() && int(n.mean.size()) != dimension))
      throw Error(where + ": normalizer." + name + " must hold " + std::to_string(dimension) + " means and stds, has " +
                  std::to_string(n.mean.size()) + " and " + std::to_string(n.std.size()));
  };
  check_normalizer(m.motion, "motion", d.visible);
  check_normalizer(m.audio, "audio", d.context);
  if (!m.descriptor_layout.empty() && int(m.descriptor_layout.size()) != d.context)
    throw Error(where + ": descriptor_layout names " + std::to_string(m.descriptor_layout.size()) +
                " descriptors, the model has " + std::to_string(d.context) + " context units");
  // One name per label, or per pattern of a pattern model whose labels are patterns times the
  // phase bins of its beat (dance/pattern_clock.hpp checks the bins).
  if (!m.label_names.empty() && (d.labels <= 0 || d.labels % int(m.label_names.size()) != 0))
    throw Error(where + ": label_names names " + std::to_string(m.label_names.size()) + " labels, the model has " +
                std::to_string(d.labels));
  if (!(m.fps > 0) || !std::isfinite(m.fps)) throw Error(where + ": fps must be positive");
}
}  // namespace

json training_options_to_json(const TrainingOptions& o) {
  return {{"cd_steps", o.cd_steps}, {"batch_size", o.batch_size}, {"epochs", o.epochs}, {"lr_factors", o.lr_factors},
          {"lr_b_factors", o.lr_b_factors}, {"lr_biases", o.lr_biases}, {"lr_a_factors", o.lr_a_factors},
          {"lr_labels", o.lr_labels}, {"weight_decay", o.weight_decay}, {"momentum", o.momentum},
          {"momentum_delay_epochs", o.momentum_delay_epochs}, {"past_noise", o.past_noise},
          {"max_update_ratio", o.max_update_ratio}, {"lr_decay", o.lr_decay.per_epoch},
          {"lr_decay_from", o.lr_decay.from_epoch}, {"self_fed", o.self_feeding.self_fed},
          {"true_fed", o.self_feeding.true_fed}, {"self_fed_gibbs", o.self_feeding.gibbs_iterations},
          {"self_fed_pose_limit", o.self_feeding.pose_limit},
          {"seed", std::to_string(o.seed)}, {"shards", o.shards}, {"threads", o.threads}};
}

TrainingOptions training_options_from_json(const json& j, const std::string& where) {
  Reader r(j, where);
  const std::string p = "training.options.";
  TrainingOptions o;
  o.cd_steps = r.integer(j, p, "cd_steps");
  o.batch_size = r.integer(j, p, "batch_size");
  o.epochs = r.integer(j, p, "epochs");
  o.lr_factors = float(r.number(j, p, "lr_factors"));
  o.lr_b_factors = float(r.number(j, p, "lr_b_factors"));
  o.lr_biases = float(r.number(j, p, "lr_biases"));
  o.lr_a_factors = float(r.number(j, p, "lr_a_factors"));
  o.lr_labels = float(r.number(j, p, "lr_labels"));
  o.weight_decay = float(r.number(j, p, "weight_decay"));
  o.momentum = float(r.number(j, p, "momentum"));
  o.momentum_delay_epochs = r.integer(j, p, "momentum_delay_epochs");
  o.past_noise = float(r.number(j, p, "past_noise"));
  // Added after the first checkpoints were written: absent means off.
  if (j.contains("max_update_ratio")) o.max_update_ratio = float(r.number(j, p, "max_update_ratio"));
  if (j.contains("lr_decay")) o.lr_decay.per_epoch = float(r.number(j, p, "lr_decay"));
  if (j.contains("lr_decay_from")) o.lr_decay.from_epoch = r.integer(j, p, "lr_decay_from");
  try {
    validate(o.lr_decay);
  } catch (const Error& e) {
    r.fail(std::string("header field '") + p + "lr_decay': " + e.what());
  }
  if (j.contains("self_fed")) o.self_feeding.self_fed = r.integer(j, p, "self_fed");
  if (j.contains("true_fed")) o.self_feeding.true_fed = r.integer(j, p, "true_fed");
  if (j.contains("self_fed_gibbs")) o.self_feeding.gibbs_iterations = r.integer(j, p, "self_fed_gibbs");
  if (j.contains("self_fed_pose_limit")) o.self_feeding.pose_limit = float(r.number(j, p, "self_fed_pose_limit"));
  const json& seed = r.field(j, p + "seed", "seed");
  if (!seed.is_string()) r.fail("header field '" + p + "seed' must be a decimal string");
  try {
    o.seed = std::stoull(seed.get<std::string>());
  } catch (const std::exception&) {
    r.fail("header field '" + p + "seed' is not a decimal number: " + seed.dump());
  }
  o.shards = r.integer(j, p, "shards");
  o.threads = r.integer(j, p, "threads");
  return o;
}

Eigen::VectorXf normaliser_values(const std::vector<float>& values, std::size_t expected, const std::string& what,
                                  const std::string& source, float fallback) {
  if (values.empty()) return Eigen::VectorXf::Constant(Eigen::Index(expected), fallback);
  if (values.size() != expected)
    throw Error(source + ": " + what + " has " + std::to_string(values.size()) + " values, the model has " + std::to_string(expected));
  return Eigen::Map<const Eigen::VectorXf>(values.data(), Eigen::Index(values.size()));
}

std::vector<std::uint8_t> encode_model_file(const ModelFile& file_in) {
  ModelFile file = file_in;  // the tensor list needs mutable matrices; encoding is not real-time
  file.model.validate("model");
  check_metadata(file, "model");
  if (file.training) Fcrbm{file.model.dims, file.training->increments}.validate("checkpoint increments");
  const std::vector<NamedTensor> tensors =
      expected_tensors(file.model.params, file.training ? &file.training->increments : nullptr);

  json header;
  header["format"] = "groovenet-fcrbm";
  header["dims"] = dims_to_json(file.model.dims);
  header["fps"] = file.metadata.fps;
  header["descriptor_layout"] = file.metadata.descriptor_layout;
  header["normalizer"] = {{"motion", normalizer_to_json(file.metadata.motion)}, {"audio", normalizer_to_json(file.metadata.audio)}};
  header["skeleton"] = file.metadata.skeleton;
  if (!file.metadata.playback.is_null()) header["playback"] = file.metadata.playback;
  if (!file.metadata.style.is_null()) header["style"] = file.metadata.style;
  header["provenance"] = file.metadata.provenance;
  if (!file.metadata.label_names.empty()) header["label_names"] = file.metadata.label_names;
  if (file.training) {
    header["training"] = {{"epochs_done", file.training->epochs_done}, {"options", training_options_to_json(file.training->options)}};
  }
  json table = json::array();
  std::size_t offset = 0;
  for (const NamedTensor& t : tensors) {
    const json shape = t.is_vector ? json::array({t.matrix->rows()}) : json::array({t.matrix->rows(), t.matrix->cols()});
    table.push_back({{"name", t.name}, {"shape", shape}, {"offset", offset}});
    offset = align_up(offset + std::size_t(t.matrix->size()) * 4);
  }
  header["tensors"] = table;
  header["data_bytes"] = offset;
  const std::string text = header.dump();

  const std::size_t data_start = align_up(kPreamble + text.size());
  std::vector<std::uint8_t> out(data_start + offset, 0);
  std::memcpy(out.data(), kMagic, 8);
  put_u32(out, 8, kModelFileVersion);
  put_u32(out, 12, std::uint32_t(text.size()));
  std::memcpy(out.data() + kPreamble, text.data(), text.size());
  for (std::size_t i = 0; i < tensors.size(); ++i) {
    const FcrbmParams::Matrix& m = *tensors[i].matrix;
    std::size_t at = data_start + table[i]["offset"].get<std::size_t>();
    for (Eigen::Index r = 0; r < m.rows(); ++r)
      for (Eigen::Index c = 0; c < m.cols(); ++c, at += 4) {
        std::uint32_t bits;
        const float value = m(r, c);
        std::memcpy(&bits, &value, 4);
        put_u32(out, at, bits);
      }
  }
  return out;
}

ModelFile decode_model_file(const std::uint8_t* bytes, std::size_t size, const std::string& source) {
  auto fail = [&](const std::string& message) -> void { throw Error(source + ": " + message); };
  if (bytes == nullptr && size > 0) fail("no data");
  if (size < kPreamble)
    fail("truncated: " + std::to_string(size) + " bytes, shorter than the 16-byte preamble of a model file");
  if (std::memcmp(bytes, kMagic, 8) != 0) fail("not a GrooveNet model file (the magic bytes are not \"GRVNFCRB\")");
  const std::uint32_t version = get_u32(bytes + 8);
  if (version != kModelFileVersion)
    fail("format version " + std::to_string(version) + " is not supported (this build reads version " +
         std::to_string(kModelFileVersion) + ")");
  const std::size_t header_bytes = get_u32(bytes + 12);
  if (header_bytes > size - kPreamble)
    fail("truncated: the header of " + std::to_string(header_bytes) + " bytes runs past the end of the file (" +
         std::to_string(size) + " bytes)");
  json header;
  try {
    header = json::parse(bytes + kPreamble, bytes + kPreamble + header_bytes);
  } catch (const json::exception& error) {
    fail(std::string("the header is not valid JSON: ") + error.what());
  }
  if (!header.is_object()) fail("the header is not a JSON object");
  Reader r(header, source);
  const json& format = r.field(header, "format", "format");
  if (format != "groovenet-fcrbm") fail("header field 'format' is " + format.dump() + ", expected \"groovenet-fcrbm\"");

  ModelFile file;
  const json& dims = r.field(header, "dims", "dims");
  FcrbmDims& d = file.model.dims;
  d.visible = r.integer(dims, "dims.", "visible");
  d.hidden = r.integer(dims, "dims.", "hidden");
  d.factors = r.integer(dims, "dims.", "factors");
  d.factors_a = r.integer(dims, "dims.", "factors_a");
  d.factors_b = r.integer(dims, "dims.", "factors_b");
  d.order = r.integer(dims, "dims.", "order");
  d.context = r.integer(dims, "dims.", "context");
  d.labels = r.integer(dims, "dims.", "labels");
  try {
    d.validate();
  } catch (const Error& error) {
    fail(error.what());
  }
  // Guard against absurd sizes before allocating anything (a foreign or corrupted header).
  const double parameters = double(d.visible) * d.factors + double(d.hidden) * (d.factors + d.factors_b) +
                            double(d.context) * (d.factors + d.factors_a + d.factors_b) +
                            double(d.past()) * (d.factors_a + d.factors_b) + double(d.visible) * d.factors_a +
                            double(d.labels) * d.context;
  if (parameters * 4 > double(size))
    fail("truncated: dims " + dims.dump() + " need at least " + std::to_string((unsigned long long)(parameters * 4)) +
         " bytes of tensors, the file has " + std::to_string(size));

  ModelMetadata& m = file.metadata;
  m.fps = r.number(header, "", "fps");
  const json& layout = r.field(header, "descriptor_layout", "descriptor_layout");
  if (!layout.is_array()) fail("header field 'descriptor_layout' must be an array of strings");
  for (const json& name : layout) {
    if (!name.is_string()) fail("header field 'descriptor_layout' holds a non-string: " + name.dump());
    m.descriptor_layout.push_back(name.get<std::string>());
  }
  const json& normalizer = r.field(header, "normalizer", "normalizer");
  if (!normalizer.is_object()) fail("header field 'normalizer' must be an object");
  m.motion = normalizer_from_json(r, normalizer, "motion", std::size_t(d.visible));
  m.audio = normalizer_from_json(r, normalizer, "audio", std::size_t(d.context));
  m.skeleton = header.contains("skeleton") ? header["skeleton"] : json();
  if (header.contains("playback")) {
    if (!header["playback"].is_object()) fail("header field 'playback' must be an object");
    m.playback = header["playback"];
  }
  if (header.contains("style")) {
    if (!header["style"].is_object()) fail("header field 'style' must be an object");
    m.style = header["style"];
  }
  m.provenance = header.contains("provenance") ? header["provenance"] : json::object();
  if (header.contains("label_names")) {
    const json& names = header["label_names"];
    if (!names.is_array()) fail("header field 'label_names' must be an array of strings");
    for (const json& name : names) {
      if (!name.is_string()) fail("header field 'label_names' holds a non-string: " + name.dump());
      m.label_names.push_back(name.get<std::string>());
    }
  }
  try {
    check_metadata(file, source);
  } catch (const Error& error) {
    throw;
  }

  file.model.params = FcrbmParams::zeros(d);
  if (header.contains("training")) {
    const json& t = header["training"];
    file.training = TrainingState{};
    file.training->epochs_done = r.integer(t, "training.", "epochs_done");
    file.training->options = training_options_from_json(r.field(t, "training.options", "options"), source);
    file.training->increments = FcrbmParams::zeros(d);
  }
  std::vector<NamedTensor> expected =
      expected_tensors(file.model.params, file.training ? &file.training->increments : nullptr);
  std::map<std::string, std::size_t> index;
  for (std::size_t i = 0; i < expected.size(); ++i) index[expected[i].name] = i;

  const std::size_t data_start = align_up(kPreamble + header_bytes);
  const json& data_bytes_json = r.field(header, "data_bytes", "data_bytes");
  if (!data_bytes_json.is_number_unsigned()) fail("header field 'data_bytes' must be a non-negative integer");
  const std::size_t data_bytes = data_bytes_json.get<std::size_t>();
  if (data_start > size || data_bytes > size - data_start)
    fail("truncated: the tensor data needs " + std::to_string(data_bytes) + " bytes from offset " +
         std::to_string(data_start) + ", the file has " + std::to_string(size) + " bytes");
  if (data_start + data_bytes != size)
    fail(std::to_string(size - data_start - data_bytes) + " unexpected bytes after the tensor data");

  const json& table = r.field(header, "tensors", "tensors");
  if (!table.is_array()) fail("header field 'tensors' must be an array");
  std::vector<bool> seen(expected.size(), false);
  std::vector<std::pair<std::size_t, std::size_t>> extents;  // [offset, end) of each tensor read
  std::vector<std::string> extent_names;
  for (std::size_t ti = 0; ti < table.size(); ++ti) {
    const json& entry = table[ti];
    const std::string where = "tensors[" + std::to_string(ti) + "].";
    const json& name_json = r.field(entry, where + "name", "name");
    if (!name_json.is_string()) fail("header field '" + where + "name' must be a string");
    const std::string name = name_json.get<std::string>();
    const auto found = index.find(name);
    if (found == index.end()) fail("tensor '" + name + "' is not part of a model with these dims");
    if (seen[found->second]) fail("tensor '" + name + "' appears twice");
    seen[found->second] = true;
    NamedTensor& target = expected[found->second];
    const json& shape = r.field(entry, where + "shape", "shape");
    std::vector<long long> dims_read;
    if (shape.is_array())
      for (const json& s : shape) dims_read.push_back(s.is_number_integer() ? s.get<long long>() : -1);
    std::string shape_text = "[";
    for (std::size_t i = 0; i < dims_read.size(); ++i) shape_text += (i ? "," : "") + std::to_string(dims_read[i]);
    shape_text += "]";
    const std::string expected_shape = shape_string(target.matrix->rows(), target.matrix->cols(), target.is_vector);
    if (!shape.is_array() || shape_text != expected_shape)
      fail("tensor '" + name + "' has shape " + (shape.is_array() ? shape_text : shape.dump()) + ", expected " + expected_shape);
    const json& offset_json = r.field(entry, where + "offset", "offset");
    if (!offset_json.is_number_unsigned()) fail("tensor '" + name + "' has a non-integer offset " + offset_json.dump());
    const std::size_t offset = offset_json.get<std::size_t>();
    if (offset % kModelTensorAlignment != 0)
      fail("tensor '" + name + "' offset " + std::to_string(offset) + " is not 64-byte aligned");
    const std::size_t length = std::size_t(target.matrix->size()) * 4;
    if (offset > data_bytes || length > data_bytes - offset)
      fail("tensor '" + name + "' (offset " + std::to_string(offset) + ", " + std::to_string(length) +
           " bytes) runs past the end of the tensor data (" + std::to_string(data_bytes) + " bytes)");
    for (std::size_t e = 0; e < extents.size(); ++e)
      if (length > 0 && offset < extents[e].second && extents[e].first < offset + length)
        fail("tensor '" + name + "' overlaps tensor '" + extent_names[e] + "'");
    extents.emplace_back(offset, offset + length);
    extent_names.push_back(name);
    const std::uint8_t* at = bytes + data_start + offset;
    FcrbmParams::Matrix& matrix = *target.matrix;
    for (Eigen::Index row = 0; row < matrix.rows(); ++row)
      for (Eigen::Index col = 0; col < matrix.cols(); ++col, at += 4) {
        const std::uint32_t bits = get_u32(at);
        float value;
        std::memcpy(&value, &bits, 4);
        if (!std::isfinite(value))
          fail("tensor '" + name + "' holds a non-finite value at " +
               (target.is_vector ? "[" + std::to_string(row) + "]" : "[" + std::to_string(row) + "," + std::to_string(col) + "]"));
        // Trained weights are of order 1; values this large overflow the FCRBM (found by fuzzing).
        if (std::fabs(value) > kModelMaxAbsValue)
          fail("tensor '" + name + "' holds " + std::to_string(value) + " at " +
               (target.is_vector ? "[" + std::to_string(row) + "]" : "[" + std::to_string(row) + "," + std::to_string(col) + "]") +
               ", beyond +-1e6: not a trained model");
        matrix(row, col) = value;
      }
  }
  for (std::size_t i = 0; i < expected.size(); ++i)
    if (!seen[i]) fail("tensor '" + expected[i].name + "' is missing");
  return file;
}

}  // namespace groovenet
