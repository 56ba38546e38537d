#include "runtime/body/bvh.h"

#include "runtime/core/angles.h"
#include "runtime/core/atomic_file.h"
#include "runtime/core/file_reading.h"
#include "runtime/core/limits.h"
#include "runtime/core/number.h"
#include "runtime/core/xml_text.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <set>
#include <sstream>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtx/euler_angles.hpp>

namespace avatara::body {

namespace {

// BVH values are authored numbers: the same bound as any number in an XML file.
constexpr double kMaxChannelValue = limits::kMaxAuthoredMagnitude;

// A line-oriented tokenizer: words separated by spaces, tabs and line ends (LF or CRLF),
// remembering the line of each word for errors.
class Tokens {
 public:
  Tokens(std::string_view text, std::string name) : text_(text), name_(std::move(name)) {}

  bool atEnd() {
    skipSpace();
    return pos_ >= text_.size();
  }
  std::string_view next() {
    skipSpace();
    const std::size_t start = pos_;
    while (pos_ < text_.size() && !isSpace(text_[pos_])) ++pos_;
    return text_.substr(start, pos_ - start);
  }
  std::string_view peek() {
    const std::size_t p = pos_;
    const int l = line_;
    const auto word = next();
    pos_ = p;
    line_ = l;
    return word;
  }
  // The rest of the current line (for "Frame Time:" and joint names with spaces).
  std::string_view restOfLine() {
    while (pos_ < text_.size() && (text_[pos_] == ' ' || text_[pos_] == '\t')) ++pos_;
    const std::size_t start = pos_;
    while (pos_ < text_.size() && text_[pos_] != '\n' && text_[pos_] != '\r') ++pos_;
    std::string_view s = text_.substr(start, pos_ - start);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
    return s;
  }
  int line() {
    skipSpace();
    return line_;
  }
  std::size_t position() const { return pos_; }
  std::string_view text() const { return text_; }
  void seek(std::size_t pos, int line) {
    pos_ = pos;
    line_ = line;
  }
  int rawLine() const { return line_; }

  Error error(const std::string& what) { return errorAt(name_, line(), what); }
  Error errorOnLine(int line, const std::string& what) const { return errorAt(name_, line, what); }

 private:
  static bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }
  void skipSpace() {
    while (pos_ < text_.size() && isSpace(text_[pos_])) {
      if (text_[pos_] == '\n') ++line_;
      ++pos_;
    }
  }
  std::string_view text_;
  std::string name_;
  std::size_t pos_ = 0;
  int line_ = 1;
};

bool isValueSeparator(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }

// A channel value, as exporters write them: a sign, digits and a point. Such a decimal of at
// most 2^24 in its digits and at most ten after the point is two floats exactly, and their
// quotient is the correctly rounded float (Clinger's fast path), so it is read here in the
// same pass that finds the value's end; anything else (an exponent, more digits, junk) goes to
// from_chars with the whole word. The two agree on every value. `p` is at the value's first
// character and is left at the separator after it.
bool readChannelValue(const char*& p, const char* end, std::string_view& word, float& out) {
  static constexpr float kPowersOfTen[] = {1e0f, 1e1f, 1e2f, 1e3f, 1e4f, 1e5f, 1e6f, 1e7f, 1e8f, 1e9f, 1e10f};
  constexpr std::uint64_t kExactDigits = std::uint64_t(1) << 24;
  const char* const start = p;
  bool negative = false;
  if (*p == '-' || *p == '+') negative = *p++ == '-';
  std::uint64_t digits = 0;
  int afterPoint = 0;
  bool point = false, any = false;
  for (; p != end; ++p) {
    const unsigned digit = unsigned(*p - '0');
    if (digit < 10) {
      if (digits <= kExactDigits) digits = digits * 10 + digit;  // past it the slow path reads the word
      afterPoint += point;
      any = true;
    } else if (*p == '.' && !point) {
      point = true;
    } else {
      break;
    }
  }
  if (any && digits <= kExactDigits && afterPoint <= 10 && (p == end || isValueSeparator(*p))) {
    const float value = float(digits) / kPowersOfTen[afterPoint];
    out = negative ? -value : value;
    word = std::string_view(start, std::size_t(p - start));
    return true;
  }
  while (p != end && !isValueSeparator(*p)) ++p;
  word = std::string_view(start, std::size_t(p - start));
  return parseNumber(word, out);
}

std::optional<BvhChannel> channelFromString(std::string_view word) {
  static const std::pair<const char*, BvhChannel> names[] = {
      {"Xposition", BvhChannel::Xposition}, {"Yposition", BvhChannel::Yposition}, {"Zposition", BvhChannel::Zposition},
      {"Xrotation", BvhChannel::Xrotation}, {"Yrotation", BvhChannel::Yrotation}, {"Zrotation", BvhChannel::Zrotation}};
  for (auto [name, channel] : names)
    if (word.size() == std::strlen(name) && strncasecmp(word.data(), name, word.size()) == 0) return channel;
  return std::nullopt;
}

class BvhParser {
 public:
  BvhParser(std::string_view text, const std::string& name, const BvhLimits& limits)
      : tokens_(text, name), limits_(limits) {}

  Result<BvhMotion> parse() {
    const int first = tokens_.line();
    if (tokens_.next() != "HIERARCHY") return tokens_.errorOnLine(first, "expected HIERARCHY at the start of a BVH file");
    bool sawRoot = false;
    while (tokens_.peek() == "ROOT") {
      tokens_.next();
      AVATARA_CHECK(readJoint(-1, 0, false));
      sawRoot = true;
    }
    if (!sawRoot) {
      const int line = tokens_.line();
      return tokens_.errorOnLine(line, "expected ROOT after HIERARCHY");
    }
    AVATARA_CHECK(readMotion());
    return std::move(motion_);
  }

 private:
  Status expect(std::string_view word) {
    const int line = tokens_.line();
    const auto got = tokens_.next();
    if (got == word) return success();
    std::string found = "the end of the file";
    if (!got.empty()) {  // appended, not "'" + string: GCC 12 warns falsely of that (-Wrestrict)
      found = "'";
      found.append(got);
      found += "'";
    }
    return tokens_.errorOnLine(line, "expected '" + std::string(word) + "', got " + found);
  }

  Result<float> number(const char* what) {
    const int line = tokens_.line();
    const auto word = tokens_.next();
    float value = 0.0f;
    if (word.empty()) return tokens_.errorOnLine(line, std::string("the file ends where ") + what + " was expected");
    if (!parseNumber(word, value))
      return tokens_.errorOnLine(line, std::string("expected ") + what + " (a finite number), got '" + std::string(word) + "'");
    return value;
  }

  Status readJoint(int parent, std::size_t depth, bool endSite) {
    if (depth >= limits_.maxDepth)
      return tokens_.error("joints are nested deeper than " + std::to_string(limits_.maxDepth) + " levels");
    if (motion_.skeleton.size() >= limits_.maxJoints)
      return tokens_.error("more than " + std::to_string(limits_.maxJoints) + " joints");
    Joint joint;
    joint.parent = parent;
    joint.endSite = endSite;
    const int nameLine = tokens_.line();
    if (endSite) {
      AVATARA_CHECK(expect("Site"));
      joint.name = motion_.skeleton.joints[std::size_t(parent)].name + "_End";
    } else {
      joint.name = std::string(tokens_.restOfLine());
      if (joint.name.empty() || joint.name == "{") return tokens_.errorOnLine(nameLine, "a joint needs a name");
    }
    if (!names_.insert(joint.name).second)
      return tokens_.errorOnLine(nameLine, "the joint name '" + joint.name + "' is used twice");
    AVATARA_CHECK(expect("{"));
    AVATARA_CHECK(expect("OFFSET"));
    for (int axis = 0; axis < 3; ++axis) {
      const int line = tokens_.line();
      AVATARA_TRY(v, number("an OFFSET value"));
      if (std::fabs(v) > kMaxChannelValue)
        return tokens_.errorOnLine(line, "an OFFSET value of " + xml_text::number(v) + " is out of range (at most 1e6 in size)");
      joint.offset[axis] = v;
    }
    std::vector<BvhChannel> channels;
    if (!endSite && tokens_.peek() == "CHANNELS") {
      tokens_.next();
      const int line = tokens_.line();
      AVATARA_TRY(count, number("the channel count"));
      if (count != std::floor(count) || count < 0.0f || count > 6.0f)
        return tokens_.errorOnLine(line, "a joint has 0 to 6 channels, not " + std::to_string(count));
      for (int c = 0; c < int(count); ++c) {
        const int channelLine = tokens_.line();
        const auto word = tokens_.next();
        auto channel = channelFromString(word);
        if (!channel)
          return tokens_.errorOnLine(channelLine, "expected a channel (Xposition ... Zrotation), got '" + std::string(word) + "'");
        for (BvhChannel seen : channels)
          if (seen == *channel) return tokens_.errorOnLine(channelLine, "channel " + std::string(word) + " appears twice");
        channels.push_back(*channel);
      }
    }
    const int index = int(motion_.skeleton.size());
    motion_.skeleton.joints.push_back(std::move(joint));
    motion_.channels.push_back(std::move(channels));

    while (true) {
      const int line = tokens_.line();
      const auto word = tokens_.peek();
      if (word == "}") {
        tokens_.next();
        return success();
      }
      if (endSite) return tokens_.errorOnLine(line, "expected '}' closing the End Site");
      if (word == "JOINT") {
        tokens_.next();
        AVATARA_CHECK(readJoint(index, depth + 1, false));
      } else if (word == "End") {
        tokens_.next();
        AVATARA_CHECK(readJoint(index, depth + 1, true));
      } else {
        return tokens_.errorOnLine(line, "expected JOINT, End Site or '}', got " +
                                             (word.empty() ? std::string("the end of the file") : "'" + std::string(word) + "'"));
      }
    }
  }

  Status readMotion() {
    AVATARA_CHECK(expect("MOTION"));
    AVATARA_CHECK(expect("Frames:"));
    const int framesLine = tokens_.line();
    AVATARA_TRY(frames, number("the number of frames"));
    if (frames != std::floor(frames) || frames < 0.0f || frames > float(limits_.maxFrames))
      return tokens_.errorOnLine(framesLine, "the number of frames must be a whole number up to " +
                                                 std::to_string(limits_.maxFrames));
    AVATARA_CHECK(expect("Frame"));
    AVATARA_CHECK(expect("Time:"));
    const int timeLine = tokens_.line();
    AVATARA_TRY(frameTime, number("the frame time"));
    if (const std::string_view rest = tokens_.restOfLine(); !rest.empty())
      return tokens_.errorOnLine(timeLine, "unexpected '" + std::string(rest.substr(0, 40)) + "' after the frame time");
    // 1 to 1000 frames a second: captures run at 24–480; beyond, the number is not a frame time.
    if (!(frameTime >= 1.0f / float(limits::kMaxFramesPerSecond) && frameTime <= 1.0f / float(limits::kMinFramesPerSecond)))
      return tokens_.errorOnLine(timeLine, "the frame time must be 0.001 to 1 s (1 to 1000 frames a second), got " +
                                               xml_text::number(frameTime));
    if (double(frames) * frameTime > limits::kMaxPerformanceSeconds)
      return tokens_.errorOnLine(timeLine, "the motion lasts " + xml_text::number(double(frames) * frameTime) + " s; at most " +
                                               xml_text::number(limits::kMaxPerformanceSeconds) + " s are accepted (docs/limits.md)");
    motion_.frameTime = frameTime;
    motion_.frameCount = std::size_t(frames);

    std::size_t perFrame = 0;
    for (const auto& c : motion_.channels) perFrame += c.size();
    // Room for no more than the rest of the file could hold (two characters per value at
    // least), so an absurd frame count cannot allocate what the file does not contain; values
    // are stored by index (a push_back per value was a tenth of the reading) and the storage
    // cut to what was read.
    const std::size_t remaining = tokens_.text().size() - tokens_.position();
    motion_.values.resize(std::min(motion_.frameCount * perFrame, remaining / 2 + 1));
    std::size_t stored = 0;

    // One line per frame: a frame line with the wrong number of values is an error on it.
    std::string_view text = tokens_.text();
    std::size_t pos = tokens_.position();
    int line = tokens_.rawLine();
    // Step past the end of the "Frame Time" line.
    while (pos < text.size() && text[pos] != '\n') ++pos;
    for (std::size_t f = 0; f < motion_.frameCount; ++f) {
      // Skip empty lines between frames.
      while (pos < text.size() && (text[pos] == '\n' || text[pos] == '\r' || text[pos] == ' ' || text[pos] == '\t')) {
        if (text[pos] == '\n') ++line;
        ++pos;
      }
      if (pos >= text.size())
        return tokens_.errorOnLine(line, "the file ends after " + std::to_string(f) + " of " +
                                             std::to_string(motion_.frameCount) + " frames");
      std::size_t values = 0;
      const char* p = text.data() + pos;
      const char* const end = text.data() + text.size();
      while (p != end && *p != '\n') {
        while (p != end && (*p == ' ' || *p == '\t' || *p == '\r')) ++p;
        if (p == end || *p == '\n') break;
        float value = 0.0f;
        std::string_view word;
        if (!readChannelValue(p, end, word, value))
          return tokens_.errorOnLine(line, "frame " + std::to_string(f + 1) + ": expected a finite number, got '" +
                                               std::string(word.substr(0, 40)) + "'");
        // Degrees or length units (centimetres, inches): a million of either is no pose.
        if (std::fabs(value) > kMaxChannelValue)
          return tokens_.errorOnLine(line, "frame " + std::to_string(f + 1) + ": the value " + std::string(word.substr(0, 40)) +
                                               " is out of range (at most 1e6 in size)");
        if (++values > perFrame || stored == motion_.values.size()) break;
        motion_.values[stored++] = value;
      }
      pos = std::size_t(p - text.data());
      if (values != perFrame)
        return tokens_.errorOnLine(line, "frame " + std::to_string(f + 1) + " has " + (values > perFrame ? "more than " : "") +
                                             std::to_string(std::min(values, perFrame + 1) - (values > perFrame ? 1 : 0)) +
                                             " values, the hierarchy has " + std::to_string(perFrame) + " channels");
    }
    motion_.values.resize(stored);
    return success();
  }

  Tokens tokens_;
  BvhLimits limits_;
  BvhMotion motion_;
  std::set<std::string> names_;
};

glm::quat axisRotation(BvhChannel channel, float degrees) {
  const float a = degrees * kDegree;
  switch (channel) {
    case BvhChannel::Xrotation: return glm::angleAxis(a, glm::vec3(1, 0, 0));
    case BvhChannel::Yrotation: return glm::angleAxis(a, glm::vec3(0, 1, 0));
    case BvhChannel::Zrotation: return glm::angleAxis(a, glm::vec3(0, 0, 1));
    default: return glm::quat(1, 0, 0, 0);
  }
}

}  // namespace

const char* toString(BvhChannel channel) {
  switch (channel) {
    case BvhChannel::Xposition: return "Xposition";
    case BvhChannel::Yposition: return "Yposition";
    case BvhChannel::Zposition: return "Zposition";
    case BvhChannel::Xrotation: return "Xrotation";
    case BvhChannel::Yrotation: return "Yrotation";
    case BvhChannel::Zrotation: return "Zrotation";
  }
  return "Xrotation";
}

Clip BvhMotion::toClip(const std::string& name) const {
  Clip clip;
  clip.name = name;
  clip.frameTime = frameTime;
  clip.jointCount = skeleton.size();
  clip.poses.resize(frameCount * clip.jointCount);
  const std::size_t perFrame = channelCount();
  for (std::size_t f = 0; f < frameCount; ++f) {
    const float* v = values.data() + f * perFrame;
    for (std::size_t j = 0; j < skeleton.size(); ++j) {
      JointPose& pose = clip.poses[f * clip.jointCount + j];
      pose.translation = skeleton.joints[j].offset;
      pose.rotation = skeleton.joints[j].restRotation;
      for (BvhChannel c : channels[j]) {
        const float value = *v++;
        switch (c) {
          case BvhChannel::Xposition: pose.translation.x = value; break;
          case BvhChannel::Yposition: pose.translation.y = value; break;
          case BvhChannel::Zposition: pose.translation.z = value; break;
          default: pose.rotation = pose.rotation * axisRotation(c, value); break;
        }
      }
    }
  }
  return clip;
}

Result<BvhMotion> parseBvh(std::string_view text, const std::string& nameForErrors, const BvhLimits& limits) {
  // Lines ended by CR alone (old Mac tools): read as LF, so lines count and frames are lines.
  if (text.find('\n') == std::string_view::npos && text.find('\r') != std::string_view::npos) {
    std::string lf(text);
    std::replace(lf.begin(), lf.end(), '\r', '\n');
    return BvhParser(lf, nameForErrors, limits).parse();
  }
  return BvhParser(text, nameForErrors, limits).parse();
}

Result<BvhMotion> readBvh(const std::filesystem::path& file, const BvhLimits& limits) {
  AVATARA_TRY(text, readFileBounded(file, limits::kMaxMotionBytes, "a BVH file"));
  return parseBvh(text, file.string(), limits);
}

std::string formatBvh(const BvhMotion& motion) {
  std::string out = "HIERARCHY\n";
  char buffer[64];
  auto number = [&](float v) {
    auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);  // shortest round-trip form
    return std::string(buffer, end);
  };
  const Skeleton& s = motion.skeleton;
  std::vector<int> depth(s.size(), 0);
  auto closeTo = [&](int targetDepth, int& open) {
    while (open > targetDepth) {
      --open;
      out += std::string(std::size_t(open), '\t') + "}\n";
    }
  };
  int open = 0;
  for (std::size_t j = 0; j < s.size(); ++j) {
    const Joint& joint = s.joints[j];
    depth[j] = joint.parent < 0 ? 0 : depth[std::size_t(joint.parent)] + 1;
    closeTo(depth[j], open);
    const std::string indent(std::size_t(depth[j]), '\t');
    if (joint.endSite) out += indent + "End Site\n";
    else out += indent + (joint.parent < 0 ? "ROOT " : "JOINT ") + joint.name + "\n";
    out += indent + "{\n";
    out += indent + "\tOFFSET " + number(joint.offset.x) + " " + number(joint.offset.y) + " " + number(joint.offset.z) + "\n";
    if (!joint.endSite) {
      out += indent + "\tCHANNELS " + std::to_string(motion.channels[j].size());
      for (BvhChannel c : motion.channels[j]) out += std::string(" ") + toString(c);
      out += "\n";
    }
    ++open;
  }
  closeTo(0, open);
  out += "MOTION\nFrames: " + std::to_string(motion.frameCount) + "\nFrame Time: " + number(motion.frameTime) + "\n";
  const std::size_t perFrame = motion.channelCount();
  for (std::size_t f = 0; f < motion.frameCount; ++f) {
    for (std::size_t c = 0; c < perFrame; ++c) {
      if (c) out += ' ';
      out += number(motion.values[f * perFrame + c]);
    }
    out += '\n';
  }
  return out;
}

Status writeBvh(const BvhMotion& motion, const std::filesystem::path& file) {
  return writeFileAtomically(file, formatBvh(motion));
}

BvhMotion toBvh(const Skeleton& skeleton, const Clip& clip) {
  BvhMotion motion;
  motion.skeleton = skeleton;
  motion.frameCount = clip.frameCount();
  motion.frameTime = clip.frameTime;
  for (const Joint& joint : skeleton.joints) {
    if (joint.endSite) motion.channels.push_back({});
    else if (joint.parent < 0)
      motion.channels.push_back({BvhChannel::Xposition, BvhChannel::Yposition, BvhChannel::Zposition,
                                 BvhChannel::Zrotation, BvhChannel::Xrotation, BvhChannel::Yrotation});
    else motion.channels.push_back({BvhChannel::Zrotation, BvhChannel::Xrotation, BvhChannel::Yrotation});
  }
  for (std::size_t f = 0; f < motion.frameCount; ++f) {
    const auto poses = clip.frame(f);
    for (std::size_t j = 0; j < skeleton.size(); ++j) {
      if (skeleton.joints[j].endSite) continue;
      if (skeleton.joints[j].parent < 0)
        for (int a = 0; a < 3; ++a) motion.values.push_back(poses[j].translation[a]);
      // R = Rz·Rx·Ry: glm's extractEulerAngleZXY gives exactly those three angles.
      const glm::quat local = glm::inverse(skeleton.joints[j].restRotation) * poses[j].rotation;
      float z = 0, x = 0, y = 0;
      glm::extractEulerAngleZXY(glm::mat4_cast(local), z, x, y);
      motion.values.push_back(z / kDegree);
      motion.values.push_back(x / kDegree);
      motion.values.push_back(y / kDegree);
    }
  }
  return motion;
}

}  // namespace avatara::body
