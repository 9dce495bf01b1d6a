#include "motion/bvh.hpp"

#include "util/error.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace groovenet::motion {
namespace {

// Whitespace-separated tokens with the line each one is on.
class Tokens {
 public:
  Tokens(std::string_view text, const std::string& source) : text_(text), source_(source) {}

  bool at_end() {
    skip_space();
    return pos_ >= text_.size();
  }
  std::size_t line() const { return line_; }

  // Next token on any line; throws at the end of the text.
  std::string_view next(const char* expected_what) {
    skip_space();
    if (pos_ >= text_.size()) fail(std::string("file ends where ") + expected_what + " was expected");
    const std::size_t start = pos_;
    while (pos_ < text_.size() && !is_space(text_[pos_])) ++pos_;
    return text_.substr(start, pos_ - start);
  }

  void expect(std::string_view word) {
    const std::string_view got = next(("'" + std::string(word) + "'").c_str());
    if (got != word) fail("expected '" + std::string(word) + "', found '" + std::string(got) + "'");
  }

  double number(const char* what) {
    return parse_number(next(what), what);
  }

  double parse_number(std::string_view token, const char* what) {
    char buffer[64];
    if (token.size() >= sizeof buffer) fail(std::string(what) + ": '" + std::string(token.substr(0, 20)) + "...' is not a number");
    token.copy(buffer, token.size());
    buffer[token.size()] = '\0';
    char* end = nullptr;
    errno = 0;
    const double value = std::strtod(buffer, &end);
    if (end != buffer + token.size() || token.empty()) {
      fail(std::string(what) + ": '" + std::string(token) + "' is not a number");
    }
    if (!std::isfinite(value)) fail(std::string(what) + ": '" + std::string(token) + "' is not a finite number");
    return value;
  }

  // The rest of the current line, split into tokens (for frame rows).
  std::size_t rest_of_line_tokens(std::string_view* out, std::size_t capacity, std::size_t* total) {
    std::size_t n = 0;
    *total = 0;
    while (true) {
      while (pos_ < text_.size() && (text_[pos_] == ' ' || text_[pos_] == '\t' || text_[pos_] == '\r')) ++pos_;
      if (pos_ >= text_.size() || text_[pos_] == '\n') break;
      const std::size_t start = pos_;
      while (pos_ < text_.size() && !is_space(text_[pos_])) ++pos_;
      if (n < capacity) out[n++] = text_.substr(start, pos_ - start);
      ++*total;
    }
    return n;
  }

  // Moves past the end of the current line.
  void end_line() {
    while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
    if (pos_ < text_.size()) {
      ++pos_;
      ++line_;
    }
  }

  // Skips blank lines; true if another non-blank line follows.
  bool next_nonblank_line() {
    while (pos_ < text_.size()) {
      std::size_t p = pos_;
      while (p < text_.size() && (text_[p] == ' ' || text_[p] == '\t' || text_[p] == '\r')) ++p;
      if (p < text_.size() && text_[p] != '\n') {
        pos_ = p;
        return true;
      }
      pos_ = p;
      end_line();
    }
    return false;
  }

  [[noreturn]] void fail(const std::string& message) const {
    throw Error(source_ + ":" + std::to_string(line_) + ": " + message);
  }

 private:
  static bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }
  void skip_space() {
    while (pos_ < text_.size() && is_space(text_[pos_])) {
      if (text_[pos_] == '\n') ++line_;
      ++pos_;
    }
  }

  std::string_view text_;
  const std::string& source_;
  std::size_t pos_ = 0;
  std::size_t line_ = 1;
};

void parse_joint(Tokens& tokens, std::vector<Joint>& joints, int parent, bool end_site, std::string name) {
  const int index = int(joints.size());
  joints.push_back(Joint{});
  joints[index].name = std::move(name);
  joints[index].parent = parent;
  joints[index].end_site = end_site;
  tokens.expect("{");
  tokens.expect("OFFSET");
  for (int a = 0; a < 3; ++a) joints[index].offset[a] = tokens.number("OFFSET value");
  while (true) {
    const std::string_view word = tokens.next("'}', CHANNELS, JOINT or End Site");
    if (word == "}") return;
    if (word == "CHANNELS") {
      if (end_site) tokens.fail("an End Site has no CHANNELS");
      if (!joints[index].channels.empty()) tokens.fail("joint '" + joints[index].name + "' has two CHANNELS lines");
      const double count = tokens.number("channel count");
      if (count < 0 || count > 6 || count != std::floor(count)) tokens.fail("channel count must be 0 to 6");
      for (int c = 0; c < int(count); ++c) {
        const std::string_view channel = tokens.next("a channel name");
        Channel parsed{};
        try {
          parsed = parse_channel(std::string(channel));
        } catch (const Error& error) {
          tokens.fail(std::string("joint '") + joints[index].name + "': " + error.what());
        }
        for (Channel existing : joints[index].channels) {
          if (existing == parsed) tokens.fail("channel " + std::string(channel) + " repeated");
        }
        joints[index].channels.push_back(parsed);
      }
    } else if (word == "JOINT") {
      if (end_site) tokens.fail("an End Site has no children");
      const std::string_view child = tokens.next("a joint name");
      parse_joint(tokens, joints, index, false, std::string(child));
    } else if (word == "End") {
      if (end_site) tokens.fail("an End Site has no children");
      tokens.expect("Site");
      parse_joint(tokens, joints, index, true, joints[index].name + "_End");
    } else {
      tokens.fail("expected '}', CHANNELS, JOINT or End Site, found '" + std::string(word) + "'");
    }
  }
}

}  // namespace

Motion parse_bvh(std::string_view text, const std::string& source) {
  Tokens tokens(text, source);
  tokens.expect("HIERARCHY");
  std::vector<Joint> joints;
  tokens.expect("ROOT");
  parse_joint(tokens, joints, -1, false, std::string(tokens.next("the root joint's name")));
  {
    const std::string_view word = tokens.next("MOTION");
    if (word == "ROOT") tokens.fail("more than one ROOT is not supported");
    if (word != "MOTION") tokens.fail("expected 'MOTION', found '" + std::string(word) + "'");
  }
  Motion motion;
  try {
    motion.skeleton = Skeleton(std::move(joints));
  } catch (const Error& error) {
    throw Error(source + ": " + error.what());
  }
  tokens.expect("Frames:");
  const double frames = tokens.number("frame count");
  if (frames != std::floor(frames) || frames < 0) tokens.fail("frame count must be a whole number");
  if (frames == 0) tokens.fail("the file has zero frames");
  tokens.expect("Frame");
  tokens.expect("Time:");
  motion.frame_time = tokens.number("frame time");
  if (!(motion.frame_time > 0)) tokens.fail("frame time must be positive");
  tokens.end_line();

  const std::size_t frame_count = std::size_t(frames);
  const std::size_t channels = motion.skeleton.channel_count();
  motion.frames.resize(Eigen::Index(frame_count), Eigen::Index(channels));
  std::vector<std::string_view> row(channels);
  for (std::size_t f = 0; f < frame_count; ++f) {
    if (!tokens.next_nonblank_line()) {
      tokens.fail("file ends after " + std::to_string(f) + " frames, the header says " + std::to_string(frame_count));
    }
    std::size_t total = 0;
    tokens.rest_of_line_tokens(row.data(), channels, &total);
    if (total != channels) {
      tokens.fail("frame " + std::to_string(f) + " has " + std::to_string(total) + " values, expected " +
                  std::to_string(channels));
    }
    for (std::size_t c = 0; c < channels; ++c) {
      motion.frames(Eigen::Index(f), Eigen::Index(c)) = tokens.parse_number(row[c], "frame value");
    }
    tokens.end_line();
  }
  if (tokens.next_nonblank_line()) {
    tokens.fail("more frames than the header's " + std::to_string(frame_count));
  }
  return motion;
}

namespace {
void append_number(std::string& out, double value) {
  char buffer[32];
  const int n = std::snprintf(buffer, sizeof buffer, "%.10g", value == 0 ? 0.0 : value);
  out.append(buffer, std::size_t(n));
}

void write_joint(const Skeleton& skeleton, std::size_t index, int depth, std::string& out) {
  const Joint& joint = skeleton.joint(index);
  const std::string indent(std::size_t(depth), '\t');
  if (joint.end_site) {
    out += indent + "End Site\n";
  } else {
    out += indent + (joint.parent < 0 ? "ROOT " : "JOINT ") + joint.name + "\n";
  }
  out += indent + "{\n" + indent + "\tOFFSET";
  for (int a = 0; a < 3; ++a) {
    out += ' ';
    append_number(out, joint.offset[a]);
  }
  out += '\n';
  if (!joint.end_site) {
    out += indent + "\tCHANNELS " + std::to_string(joint.channels.size());
    for (Channel c : joint.channels) out += std::string(" ") + channel_name(c);
    out += '\n';
  }
  for (std::size_t child = index + 1; child < skeleton.joint_count(); ++child) {
    if (skeleton.joint(child).parent == int(index)) write_joint(skeleton, child, depth + 1, out);
  }
  out += indent + "}\n";
}
}  // namespace

std::string write_bvh(const Motion& motion) {
  const Skeleton& skeleton = motion.skeleton;
  if (skeleton.joint_count() == 0) throw Error("write BVH: the skeleton has no joints");
  if (std::size_t(motion.frames.cols()) != skeleton.channel_count()) {
    throw Error("write BVH: frames have " + std::to_string(motion.frames.cols()) + " values, the skeleton has " +
                std::to_string(skeleton.channel_count()) + " channels");
  }
  if (motion.frames.rows() == 0) throw Error("write BVH: zero frames");
  if (!motion.frames.allFinite()) throw Error("write BVH: frames contain NaN or infinite values");
  std::string out = "HIERARCHY\n";
  write_joint(skeleton, 0, 0, out);
  out += "MOTION\nFrames: " + std::to_string(motion.frames.rows()) + "\nFrame Time: ";
  append_number(out, motion.frame_time);
  out += '\n';
  out.reserve(out.size() + std::size_t(motion.frames.size()) * 12);
  for (Eigen::Index f = 0; f < motion.frames.rows(); ++f) {
    for (Eigen::Index c = 0; c < motion.frames.cols(); ++c) {
      if (c) out += ' ';
      append_number(out, motion.frames(f, c));
    }
    out += '\n';
  }
  return out;
}

}  // namespace groovenet::motion
