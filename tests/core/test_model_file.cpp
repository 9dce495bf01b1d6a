// The model file: a round trip keeps every value, and every kind of damage gives a precise error.
#include "model/model_file.hpp"
#include "training_helpers.hpp"
#include "util/error.hpp"

#include <doctest/doctest.h>

#include <cstring>
#include <functional>

namespace {
using namespace groovenet;
using nlohmann::json;
using Bytes = std::vector<std::uint8_t>;

ModelFile sample_file(int labels = 0, bool training = false) {
  ModelFile file;
  file.model = Fcrbm::initialised(FcrbmDims{3, 5, 4, 6, 7, 2, 2, labels}, 12, 0.5f);
  file.model.params.a(1, 0) = -1.25f;
  file.metadata.fps = 25.0;
  file.metadata.descriptor_layout = {"rms", "spectral_centroid"};
  file.metadata.motion = {{0.1f, 0.2f, 0.3f}, {1.0f, 2.0f, 3.0f}};
  file.metadata.audio = {{-0.5f, 0.5f}, {0.25f, 4.0f}};
  file.metadata.skeleton = json{{"joints", json::array({"hips", "spine"})}, {"offsets", json::array({0.0, 1.5})}};
  file.metadata.provenance = {{"trained_on", "synthetic"}, {"epochs", 3}};
  if (labels == 3) file.metadata.label_names = {"cha-cha", "rumba", "waltz"};
  if (training) {
    TrainingState state;
    state.epochs_done = 7;
    state.options.seed = 18446744073709551557ull;  // beyond double precision: stored as a string
    state.options.cd_steps = 3;
    state.options.self_feeding.self_fed = 4;
    state.options.self_feeding.true_fed = 9;
    state.increments = Fcrbm::initialised(file.model.dims, 99, 0.001f).params;
    file.training = state;
  }
  return file;
}

ModelFile decode(const Bytes& bytes) { return decode_model_file(bytes.data(), bytes.size(), "m.gnm"); }

std::uint32_t u32(const Bytes& b, std::size_t at) {
  return std::uint32_t(b[at]) | std::uint32_t(b[at + 1]) << 8 | std::uint32_t(b[at + 2]) << 16 | std::uint32_t(b[at + 3]) << 24;
}

// Re-assembles a file with an edited header (the tensor data is carried over unchanged).
Bytes with_header(const Bytes& bytes, const std::function<void(json&)>& edit) {
  const std::size_t header_bytes = u32(bytes, 12);
  json header = json::parse(bytes.begin() + 16, bytes.begin() + 16 + long(header_bytes));
  const std::size_t old_start = (16 + header_bytes + 63) / 64 * 64;
  edit(header);
  const std::string text = header.dump();
  const std::size_t new_start = (16 + text.size() + 63) / 64 * 64;
  Bytes out(new_start, 0);
  std::copy(bytes.begin(), bytes.begin() + 16, out.begin());
  for (int i = 0; i < 4; ++i) out[12 + i] = std::uint8_t(text.size() >> (8 * i));
  std::memcpy(out.data() + 16, text.data(), text.size());
  out.insert(out.end(), bytes.begin() + long(old_start), bytes.end());
  return out;
}

json& tensor_entry(json& header, const std::string& name) {
  for (json& t : header["tensors"])
    if (t["name"] == name) return t;
  throw std::runtime_error("no tensor " + name);
}
}  // namespace

TEST_CASE("model file: the layout is magic, version, header length, JSON, 64-byte aligned float32 LE row-major") {
  const ModelFile file = sample_file();
  const Bytes bytes = encode_model_file(file);
  CHECK(std::string(bytes.begin(), bytes.begin() + 8) == "GRVNFCRB");
  CHECK(u32(bytes, 8) == 1);
  const std::size_t header_bytes = u32(bytes, 12);
  const json header = json::parse(bytes.begin() + 16, bytes.begin() + 16 + long(header_bytes));
  CHECK(header["dims"]["hidden"] == 5);
  CHECK(header["descriptor_layout"][1] == "spectral_centroid");
  const std::size_t data_start = (16 + header_bytes + 63) / 64 * 64;
  CHECK(bytes.size() == data_start + header["data_bytes"].get<std::size_t>());
  for (const json& t : header["tensors"]) CHECK(t["offset"].get<std::size_t>() % 64 == 0);
  // Wv is [3,4] row-major: element (1,2) is the 7th float; a is [3].
  const json& wv = tensor_entry(const_cast<json&>(header), "Wv");
  CHECK(wv["shape"] == json::array({3, 4}));
  CHECK(tensor_entry(const_cast<json&>(header), "a")["shape"] == json::array({3}));
  const std::uint32_t bits = u32(bytes, data_start + wv["offset"].get<std::size_t>() + 4 * (1 * 4 + 2));
  float value;
  std::memcpy(&value, &bits, 4);
  CHECK(value == file.model.params.Wv(1, 2));
}

TEST_CASE("model file: a round trip keeps dims, tensors, metadata and the training state exactly") {
  for (int labels : {0, 3}) {
    const ModelFile file = sample_file(labels, labels > 0);
    const ModelFile back = decode(encode_model_file(file));
    CHECK(back.model.dims == file.model.dims);
    CHECK(test::same_params(back.model.params, file.model.params));
    CHECK(back.metadata.fps == 25.0);
    CHECK(back.metadata.descriptor_layout == file.metadata.descriptor_layout);
    CHECK(back.metadata.motion.mean == file.metadata.motion.mean);
    CHECK(back.metadata.audio.std == file.metadata.audio.std);
    CHECK(back.metadata.skeleton == file.metadata.skeleton);
    CHECK(back.metadata.provenance == file.metadata.provenance);
    CHECK(back.metadata.label_names == file.metadata.label_names);
    CHECK(back.training.has_value() == (labels > 0));
    if (back.training) {
      CHECK(back.training->epochs_done == 7);
      CHECK(back.training->options.seed == 18446744073709551557ull);
      CHECK(back.training->options.cd_steps == 3);
      CHECK(back.training->options.self_feeding.self_fed == 4);
      CHECK(back.training->options.self_feeding.true_fed == 9);
      CHECK(test::same_params(back.training->increments, file.training->increments));
    }
    CHECK(encode_model_file(back) == encode_model_file(file));
  }
}

TEST_CASE("model file: every truncation and foreign bytes give a clear error, never a crash") {
  const Bytes bytes = encode_model_file(sample_file(0, true));
  for (std::size_t n = 0; n < bytes.size(); n += (n < 200 ? 1 : 37)) {
    const Bytes cut(bytes.begin(), bytes.begin() + long(n));
    CHECK_THROWS_AS(decode(cut), Error);
  }
  CHECK_THROWS_WITH_AS(decode(Bytes(bytes.begin(), bytes.begin() + 10)),
                       "m.gnm: truncated: 10 bytes, shorter than the 16-byte preamble of a model file", Error);
  CHECK_THROWS_WITH_AS(decode(Bytes(bytes.begin(), bytes.end() - 1)),
                       doctest::Contains("m.gnm: truncated: the tensor data needs"), Error);
  Bytes foreign(bytes);
  std::memcpy(foreign.data(), "RIFF\x24\x00\x00\x00", 8);
  CHECK_THROWS_WITH_AS(decode(foreign), "m.gnm: not a GrooveNet model file (the magic bytes are not \"GRVNFCRB\")", Error);
  Bytes future(bytes);
  future[8] = 2;
  CHECK_THROWS_WITH_AS(decode(future), "m.gnm: format version 2 is not supported (this build reads version 1)", Error);
  Bytes garbage(bytes);
  garbage[16] = '#';
  CHECK_THROWS_WITH_AS(decode(garbage), doctest::Contains("m.gnm: the header is not valid JSON"), Error);
  Bytes trailing(bytes);
  trailing.push_back(0);
  CHECK_THROWS_WITH_AS(decode(trailing), "m.gnm: 1 unexpected bytes after the tensor data", Error);
}

TEST_CASE("model file: wrong names, shapes, offsets and values are reported precisely") {
  const Bytes bytes = encode_model_file(sample_file());
  CHECK_THROWS_WITH_AS(decode(with_header(bytes, [](json& h) { tensor_entry(h, "Wh")["shape"] = {5, 3}; })),
                       "m.gnm: tensor 'Wh' has shape [5,3], expected [5,4]", Error);
  CHECK_THROWS_WITH_AS(decode(with_header(bytes, [](json& h) { tensor_entry(h, "b")["shape"] = {5, 1}; })),
                       "m.gnm: tensor 'b' has shape [5,1], expected [5]", Error);
  CHECK_THROWS_WITH_AS(decode(with_header(bytes, [](json& h) { tensor_entry(h, "Ay")["name"] = "Ax"; })),
                       "m.gnm: tensor 'Ax' is not part of a model with these dims", Error);
  CHECK_THROWS_WITH_AS(decode(with_header(bytes, [](json& h) { h["tensors"].erase(3); })),
                       "m.gnm: tensor 'Wh' is missing", Error);
  CHECK_THROWS_WITH_AS(decode(with_header(bytes, [](json& h) { tensor_entry(h, "Wv")["offset"] = 65; })),
                       "m.gnm: tensor 'Wv' offset 65 is not 64-byte aligned", Error);
  CHECK_THROWS_WITH_AS(decode(with_header(bytes, [](json& h) { tensor_entry(h, "b")["offset"] = 0; })),
                       "m.gnm: tensor 'b' overlaps tensor 'a'", Error);
  CHECK_THROWS_WITH_AS(decode(with_header(bytes, [](json& h) { tensor_entry(h, "Bh")["offset"] = h["data_bytes"]; })),
                       doctest::Contains("m.gnm: tensor 'Bh' (offset"), Error);
  CHECK_THROWS_WITH_AS(decode(with_header(bytes, [](json& h) { h["dims"]["hidden"] = 6; })),
                       "m.gnm: tensor 'b' has shape [5], expected [6]", Error);
  CHECK_THROWS_WITH_AS(decode(with_header(bytes, [](json& h) { h["dims"]["hidden"] = 500000; })),
                       "m.gnm: truncated: dims {\"context\":2,\"factors\":4,\"factors_a\":6,\"factors_b\":7,\"hidden\":500000,"
                       "\"labels\":0,\"order\":2,\"visible\":3} need at least 22000568 bytes of tensors, the file has 2176",
                       Error);
  CHECK_THROWS_WITH_AS(decode(with_header(bytes, [](json& h) { h["dims"].erase("order"); })),
                       "m.gnm: header field 'dims.order' is missing", Error);
  CHECK_THROWS_WITH_AS(decode(with_header(bytes, [](json& h) { h["dims"]["order"] = "two"; })),
                       "m.gnm: header field 'dims.order' must be an integer, got \"two\"", Error);
  CHECK_THROWS_WITH_AS(decode(with_header(bytes, [](json& h) { h["descriptor_layout"] = {"rms"}; })),
                       "m.gnm: descriptor_layout names 1 descriptors, the model has 2 context units", Error);
  CHECK_THROWS_WITH_AS(decode(with_header(bytes, [](json& h) { h["normalizer"]["motion"]["std"] = {1, 2}; })),
                       "m.gnm: header field 'normalizer.motion.std' has 2 values, expected 3", Error);
  CHECK_THROWS_WITH_AS(decode(with_header(bytes, [](json& h) { h["format"] = "gguf"; })),
                       "m.gnm: header field 'format' is \"gguf\", expected \"groovenet-fcrbm\"", Error);
  // A NaN in the data section, at Wv[2,1].
  const std::size_t header_bytes = u32(bytes, 12);
  const json header = json::parse(bytes.begin() + 16, bytes.begin() + 16 + long(header_bytes));
  Bytes nan_file(bytes);
  const std::size_t at = (16 + header_bytes + 63) / 64 * 64 + tensor_entry(const_cast<json&>(header), "Wv")["offset"].get<std::size_t>() + 4 * (2 * 4 + 1);
  nan_file[at] = 0x00; nan_file[at + 1] = 0x00; nan_file[at + 2] = 0xC0; nan_file[at + 3] = 0x7F;
  CHECK_THROWS_WITH_AS(decode(nan_file), "m.gnm: tensor 'Wv' holds a non-finite value at [2,1]", Error);
}

TEST_CASE("model file: label names are optional, and must name every label") {
  const Bytes bytes = encode_model_file(sample_file(3));
  CHECK(decode(bytes).metadata.label_names == std::vector<std::string>{"cha-cha", "rumba", "waltz"});
  CHECK(decode(with_header(bytes, [](json& h) { h.erase("label_names"); })).metadata.label_names.empty());
  CHECK_THROWS_WITH_AS(decode(with_header(bytes, [](json& h) { h["label_names"] = {"a", "b"}; })),
                       "m.gnm: label_names names 2 labels, the model has 3", Error);
  CHECK_THROWS_WITH_AS(decode(with_header(bytes, [](json& h) { h["label_names"] = {"a", 2, "c"}; })),
                       "m.gnm: header field 'label_names' holds a non-string: 2", Error);
}

TEST_CASE("model file: encoding refuses a model whose tensors do not match its dims") {
  ModelFile file = sample_file();
  file.model.params.Wh.resize(5, 3);
  CHECK_THROWS_WITH_AS(encode_model_file(file), "model: tensor 'Wh' has shape [5,3], expected [5,4]", Error);
}
