#include "apps/live-help/voice_input.h"

#include <cmath>
#include <cstring>
#include <mutex>
#include <random>
#include <algorithm>
#include <iterator>

#include "plugins/pocketsphinx/phrase_recogniser.h"

namespace avatara::livehelp {

struct VoiceInput::State {
  std::unique_ptr<plugins::PhraseRecogniser> recogniser;
  mutable std::mutex mutex;  // one decoder
};

VoiceInput::VoiceInput() : state_(std::make_unique<State>()) {}
VoiceInput::~VoiceInput() = default;

Result<std::unique_ptr<VoiceInput>> VoiceInput::create(const dialogue::RecipeSet& recipes) {
  if (recipes.language != "en") return Error{"voice input is English only (Debian ships no Mandarin acoustic model)"};
  std::unique_ptr<VoiceInput> voice(new VoiceInput());
  std::vector<std::string> phrases;  // what the language model is estimated from
  const std::vector<std::string> domain = dialogue::domainSentences(recipes);
  // How questions are framed around the domain's words: each of the domain's sentences alone
  // and after a few of these, so that "where are the toilets" is a sequence the model knows.
  static const char* const frames[] = {"can you tell me", "i would like to", "i want to", "i need to", "how do i", "how can i",
                                       "where is the", "where are the", "what time do you", "when do you", "do you have",
                                       "is there a", "can i", "could you", "please", "excuse me", "what about", "and",
                                       "where can i find the", "how much does it cost to", "i lost my", "what are your"};
  std::mt19937 pick(1);
  for (const std::string& sentence : domain) {
    phrases.push_back(sentence);
    for (int k = 0; k < 3; ++k) phrases.push_back(std::string(frames[pick() % std::size(frames)]) + " " + sentence);
  }
  // The small words, each on its own: known to the model without pairing them with each other.
  for (const std::string& w : recipes.stopwords) phrases.push_back(w);
  // A number slot is read digit by digit: digits in any order.
  const bool numbers = std::any_of(recipes.slotTypes.begin(), recipes.slotTypes.end(),
                                   [](const auto& s) { return s.second.kind == dialogue::Slot::Kind::Number; });
  if (numbers) {
    static const char* const digits[] = {"zero", "one", "two", "three", "four", "five", "six", "seven", "eight", "nine", "oh"};
    std::mt19937 random(1);
    for (int n = 0; n < 40; ++n) {
      std::string sentence = n % 2 ? "my card number is" : "it is";
      for (int k = 0; k < 8; ++k) sentence += std::string(" ") + digits[random() % 11];
      phrases.push_back(sentence);
    }
  }
  AVATARA_TRY(recogniser, plugins::PhraseRecogniser::create(phrases));
  voice->state_->recogniser = std::move(recogniser);
  return voice;
}

namespace {

// To 16 kHz through a Blackman-windowed sinc low-pass at 0.9 of the lower Nyquist frequency:
// a voice recorded at 22.05, 44.1 or 48 kHz has energy above 8 kHz that point sampling would
// fold back onto the speech band (and the recogniser hears it).
std::vector<std::int16_t> resampled16k(const speech::Speech& recording) {
  constexpr double kRate = 16000.0;
  const double from = recording.sampleRate, step = from / kRate;
  const double cutoff = 0.9 * std::min(1.0, kRate / from);  // of the input's Nyquist frequency
  const int half = int(std::ceil(12.0 / cutoff));            // taps each side
  const auto& x = recording.samples;
  const std::size_t n = std::size_t(double(x.size()) / step);
  std::vector<std::int16_t> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double centre = double(i) * step;
    const long c = long(std::floor(centre));
    double sum = 0, norm = 0;
    for (long k = c - half + 1; k <= c + half; ++k) {
      if (k < 0 || k >= long(x.size())) continue;
      const double d = double(k) - centre;
      const double arg = M_PI * cutoff * d;
      const double sinc = std::fabs(arg) < 1e-9 ? 1.0 : std::sin(arg) / arg;
      const double w = 0.42 + 0.5 * std::cos(M_PI * d / half) + 0.08 * std::cos(2.0 * M_PI * d / half);
      sum += x[std::size_t(k)] * sinc * w;
      norm += sinc * w;
    }
    out[i] = std::int16_t(std::lround(std::clamp(norm != 0 ? sum / norm : 0.0, -32768.0, 32767.0)));
  }
  return out;
}

}  // namespace

Result<std::string> VoiceInput::recognise(const speech::Speech& recording) const {
  if (recording.sampleRate <= 0) return Error{"the recording has no sample rate"};
  const std::vector<std::int16_t> samples =
      recording.sampleRate == 16000 ? recording.samples : resampled16k(recording);
  std::lock_guard lock(state_->mutex);
  return state_->recogniser->recognise(samples);
}

Result<speech::Speech> decodeWav(const std::string& bytes) {
  const auto u32 = [&](std::size_t at) {
    std::uint32_t v;
    std::memcpy(&v, bytes.data() + at, 4);
    return v;
  };
  const auto u16 = [&](std::size_t at) {
    std::uint16_t v;
    std::memcpy(&v, bytes.data() + at, 2);
    return v;
  };
  if (bytes.size() < 12 || bytes.compare(0, 4, "RIFF") != 0 || bytes.compare(8, 4, "WAVE") != 0)
    return Error{"the audio is not a WAV file (expected RIFF/WAVE, 16-bit PCM mono at 16 kHz is best)"};
  int format = 0, channels = 0, rate = 0, bits = 0;
  std::size_t dataAt = 0, dataBytes = 0;
  for (std::size_t at = 12; at + 8 <= bytes.size();) {
    const std::string id = bytes.substr(at, 4);
    const std::size_t size = u32(at + 4);
    if (size > bytes.size() - at - 8) {
      if (id != "data") return Error{"the WAV's '" + id + "' chunk runs past the end of the file"};
    }
    if (id == "fmt " && size >= 16) {
      format = u16(at + 8), channels = u16(at + 10), rate = int(u32(at + 12)), bits = u16(at + 22);
      if (format == 0xFFFE && size >= 26) format = u16(at + 32);  // WAVE_FORMAT_EXTENSIBLE: its sub-format
    } else if (id == "data") {
      dataAt = at + 8;
      dataBytes = std::min(size, bytes.size() - dataAt);  // a browser's stream may leave the size unset
      break;
    }
    at += 8 + size + (size & 1);
  }
  if (!format) return Error{"the WAV has no 'fmt ' chunk"};
  if (!dataAt) return Error{"the WAV has no 'data' chunk"};
  if (channels < 1 || channels > 8) return Error{"the WAV has " + std::to_string(channels) + " channels (1 to 8 are read)"};
  if (rate < 8000 || rate > 192000) return Error{"the WAV's sample rate " + std::to_string(rate) + " Hz is outside 8000..192000"};
  const bool pcm = format == 1 && (bits == 8 || bits == 16 || bits == 32);
  const bool real = format == 3 && bits == 32;
  if (!pcm && !real) return Error{"the WAV holds format " + std::to_string(format) + " at " + std::to_string(bits) + " bits; 8/16/32-bit PCM or 32-bit float is read"};
  const std::size_t frameBytes = std::size_t(channels) * std::size_t(bits / 8);
  const std::size_t frames = dataBytes / frameBytes;
  speech::Speech out;
  out.sampleRate = rate;
  out.samples.reserve(frames);
  for (std::size_t f = 0; f < frames; ++f) {
    double sum = 0;
    for (int c = 0; c < channels; ++c) {
      const std::size_t at = dataAt + f * frameBytes + std::size_t(c) * std::size_t(bits / 8);
      double v = 0;
      if (real) {
        float x;
        std::memcpy(&x, bytes.data() + at, 4);
        v = std::isfinite(x) ? double(x) : 0.0;
      } else if (bits == 8) {
        v = (double(static_cast<unsigned char>(bytes[at])) - 128.0) / 128.0;
      } else if (bits == 16) {
        v = double(std::int16_t(u16(at))) / 32768.0;
      } else {
        v = double(std::int32_t(u32(at))) / 2147483648.0;
      }
      sum += v;
    }
    out.samples.push_back(std::int16_t(std::lround(std::clamp(sum / channels, -1.0, 1.0) * 32767.0)));
  }
  return out;
}

}  // namespace avatara::livehelp
