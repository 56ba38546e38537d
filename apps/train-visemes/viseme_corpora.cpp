#include "viseme_corpora.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <complex>
#include <cstdio>
#include <sstream>

#include <unistd.h>
#include <zlib.h>

#include <unsupported/Eigen/FFT>

#include "plugins/ffmpeg/ffmpeg_audio.h"
#include "plugins/pocketsphinx/transcript_aligner.h"
#include "runtime/core/xml_text.h"
#include "runtime/speech/phoneme_map.h"
#include "runtime/speech/tts_engine.h"

namespace avatara::corpora {

namespace fs = std::filesystem;

namespace {

constexpr const char* kPromptFolder = "/usr/share/asterisk/sounds/en_US_f_Allison";
constexpr const char* kPromptTranscripts = "/usr/share/doc/asterisk-core-sounds-en/core-sounds-en.txt.gz";

// A scratch file of this process for the round trips through ffmpeg.
fs::path scratch(const char* what) {
  return fs::temp_directory_path() / ("avatara-corpora-" + std::to_string(::getpid()) + "-" + what + ".wav");
}

// `speech` written and read back by ffmpeg at `rate` (as a recording is read).
Result<std::vector<std::int16_t>> throughFfmpeg(const speech::Speech& speech, int rate) {
  const fs::path file = scratch("round-trip");
  AVATARA_CHECK(speech::writeWav(speech, file.string()));
  auto heard = plugins::decodeAudio(file, rate);
  std::error_code ec;
  fs::remove(file, ec);
  if (!heard) return heard.error();
  return std::move(heard->samples);
}

// The delivery's channel: a phone line's band, the lead of silence either side, a room and noise
// (a little always: digital silence is in no recording).
Status throughChannel(std::vector<std::int16_t>& heard, const Delivery& delivery, std::mt19937& random, std::vector<std::int16_t>& out) {
  if (delivery.telephone) {
    // Down to 8 kHz and back: nothing above 4 kHz survives, as on a phone line.
    speech::Speech wide{speech::kFeatureRate, std::move(heard), {}};
    AVATARA_TRY(narrow, throughFfmpeg(wide, 8000));
    speech::Speech line{8000, std::move(narrow), {}};
    AVATARA_TRY(back, throughFfmpeg(line, speech::kFeatureRate));
    heard = std::move(back);
  }
  const std::size_t pad = std::size_t(delivery.lead * speech::kFeatureRate);
  out.assign(pad, 0);
  out.insert(out.end(), heard.begin(), heard.end());
  out.insert(out.end(), pad, 0);
  degrade(out, delivery.noiseSnr > 0 ? delivery.noiseSnr : 60.0, delivery.reverb, random);
  return success();
}

// A room: the dry sound plus a tail of decaying noise falling 60 dB in `t60` seconds (an
// exponential model of diffuse reverberation), convolved through the FFT.
void reverberate(std::vector<float>& x, double t60, std::mt19937& random) {
  const std::size_t tail = std::size_t(t60 * speech::kFeatureRate);
  if (tail == 0 || x.empty()) return;
  std::normal_distribution<float> unit(0.0f, 1.0f);
  std::vector<float> h(tail, 0.0f);
  h[0] = 1.0f;
  const double decay = std::log(1000.0) / double(tail);  // amplitude: 60 dB over the tail
  double energy = 0;
  for (std::size_t i = 1; i < tail; ++i) {
    h[i] = unit(random) * float(std::exp(-decay * double(i)));
    energy += double(h[i]) * h[i];
  }
  // As much energy in the tail as in the direct sound: a living room, not a cathedral.
  const float wet = float(0.7 / std::sqrt(std::max(1e-12, energy)));
  for (std::size_t i = 1; i < tail; ++i) h[i] *= wet;
  std::size_t n = 1;
  while (n < x.size() + tail) n <<= 1;
  std::vector<float> a(n, 0.0f), b(n, 0.0f), y;
  std::copy(x.begin(), x.end(), a.begin());
  std::copy(h.begin(), h.end(), b.begin());
  Eigen::FFT<float> fft;
  std::vector<std::complex<float>> fa, fb;
  fft.fwd(fa, a);
  fft.fwd(fb, b);
  for (std::size_t i = 0; i < fa.size(); ++i) fa[i] *= fb[i];
  fft.inv(y, fa);
  // Loudness kept: the room adds energy, the recording level does not change.
  double before = 0, after = 0;
  for (std::size_t i = 0; i < x.size(); ++i) before += double(x[i]) * x[i], after += double(y[i]) * y[i];
  const float gain = after > 0 ? float(std::sqrt(before / after)) : 1.0f;
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = y[i] * gain;
}

std::string lowercase(std::string s) {
  for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

}  // namespace

int LabelledRecording::visemeAt(double t) const {
  if (onsets.empty() || t < onsets.front().t || t >= speechEnd) return speech::kNeutralViseme;
  auto after = std::upper_bound(onsets.begin(), onsets.end(), t, [](double x, const Onset& o) { return x < o.t; });
  return std::prev(after)->viseme;
}

std::vector<int> LabelledRecording::frameLabels(std::size_t frames) const {
  std::vector<int> out(frames);
  // A frame's window is 25 ms from its start; its centre 12.5 ms in.
  for (std::size_t f = 0; f < frames; ++f) out[f] = visemeAt(double(f) * speech::kFrameSeconds + 0.0125);
  return out;
}

Result<LabelledRecording> synthesise(speech::TtsEngine& engine, const std::string& sentence, const std::string& language,
                                     const Delivery& delivery, const speech::PhonemeMap& map, std::mt19937& random) {
  const std::string ssml = "<speak><prosody rate=\"" + delivery.rate + "\" pitch=\"" + delivery.pitch + "\">" +
                           xml_text::escape(sentence) + "</prosody></speak>";
  const std::string voice = delivery.variant.empty() ? language : language + "+" + delivery.variant;
  AVATARA_TRY(said, engine.synthesize({ssml, voice, true}));
  if (said.samples.empty()) return Error{"espeak-ng said nothing for '" + sentence + "'"};
  AVATARA_TRY(heard, throughFfmpeg(said, speech::kFeatureRate));
  LabelledRecording out;
  out.name = out.transcript = sentence;
  AVATARA_CHECK(throughChannel(heard, delivery, random, out.samples));
  // The closed stretch before a stop is its closure: espeak-ng's event for a voiceless stop
  // marks its burst, after the silence in which the lips (for p) are already shut. Its onset goes
  // back over that silence (in `heard`, the sound without the lead and the added noise).
  std::vector<double> loudness;  // 5 ms RMS
  double peak = 0;
  for (std::size_t i = 0; i + 80 <= heard.size(); i += 80) {
    double sum = 0;
    for (std::size_t j = i; j < i + 80; ++j) sum += double(heard[j]) * heard[j];
    loudness.push_back(std::sqrt(sum / 80.0));
    peak = std::max(peak, loudness.back());
  }
  double previous = 0;
  for (const auto& e : said.events) {
    if (e.kind != speech::SpeechEventKind::Phoneme) continue;
    double t = double(e.sample) / said.sampleRate;
    if (!e.name.empty() && std::string_view("ptkbdg").find(e.name[0]) != std::string_view::npos) {
      const double earliest = std::max(previous, t - 0.12);
      while (t - 0.005 >= earliest) {
        const std::size_t k = std::size_t((t - 0.005) / 0.005);
        if (k >= loudness.size() || loudness[k] > 0.02 * peak) break;
        t -= 0.005;
      }
    }
    previous = t;
    out.onsets.push_back({delivery.lead + t, map.visemeOf(e.name).value_or(speech::kNeutralViseme)});
  }
  out.speechEnd = delivery.lead + double(heard.size()) / speech::kFeatureRate;
  return out;
}

Result<LabelledRecording> fliteSays(const std::string& sentence, const FliteVoice& voice, const Delivery& delivery,
                                    const speech::PhonemeMap& arpabet, std::mt19937& random) {
  const fs::path text = scratch("flite-text"), sound = scratch("flite");
  {
    std::FILE* f = std::fopen(text.c_str(), "w");
    if (!f) return Error{text.string() + ": cannot write"};
    std::fputs(sentence.c_str(), f);
    std::fclose(f);
  }
  // -psdur prints each segment with the time it ends: "pau:0.224 m:0.252 ey:0.410 ...".
  char command[1024];
  std::snprintf(command, sizeof command, "flite -voice %s --setf duration_stretch=%.3f --setf f0_shift=%.3f -psdur -f '%s' -o '%s' 2>&1",
                voice.name.c_str(), voice.stretch, voice.pitch, text.c_str(), sound.c_str());
  std::FILE* pipe = ::popen(command, "r");
  if (!pipe) return Error{"cannot run flite (Debian's flite)"};
  std::string segments;
  char buffer[4096];
  while (std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe)) segments.append(buffer, n);
  const int status = ::pclose(pipe);
  std::error_code ec;
  fs::remove(text, ec);
  auto heard = plugins::decodeAudio(sound, speech::kFeatureRate);
  fs::remove(sound, ec);
  if (status != 0 || !heard) return Error{"flite -voice " + voice.name + " did not say '" + sentence + "': " + segments};
  LabelledRecording out;
  out.name = out.transcript = sentence;
  // Its segments are CMU's phones in lower case, with schwas its own: ax is AH, axr ER.
  std::istringstream in(segments);
  double start = 0;
  for (std::string item; in >> item;) {
    const std::size_t colon = item.rfind(':');
    if (colon == std::string::npos) return Error{"flite printed '" + item + "', not a segment and its end"};
    std::string phone = item.substr(0, colon);
    for (char& c : phone) c = char(std::toupper(static_cast<unsigned char>(c)));
    if (phone == "AX") phone = "AH";
    else if (phone == "AXR") phone = "ER";
    else if (phone == "PAU") phone = "SIL";
    const int viseme = arpabet.visemeOf(phone).value_or(speech::kNeutralViseme);
    if (out.onsets.empty() || out.onsets.back().viseme != viseme) out.onsets.push_back({delivery.lead + start, viseme});
    const char* end = item.data() + item.size();
    if (std::from_chars(item.data() + colon + 1, end, start).ptr != end)
      return Error{"flite printed '" + item + "', not a segment and its end"};
  }
  AVATARA_CHECK(throughChannel(heard->samples, delivery, random, out.samples));
  out.speechEnd = delivery.lead + double(heard->samples.size()) / speech::kFeatureRate;
  return out;
}

void degrade(std::vector<std::int16_t>& samples, double noiseSnr, double reverb, std::mt19937& random) {
  std::vector<float> x(samples.begin(), samples.end());
  if (reverb > 0) reverberate(x, reverb, random);
  double power = 0;
  std::size_t loud = 0;
  for (float s : x)
    if (std::abs(s) > 100.0f) power += double(s) * s, ++loud;
  power /= double(std::max<std::size_t>(1, loud));  // the voice's power, not the pauses'
  const float sigma = noiseSnr > 0 ? float(std::sqrt(power / std::pow(10.0, noiseSnr / 10.0))) : 0.0f;
  std::normal_distribution<float> unit(0.0f, 1.0f);
  for (std::size_t i = 0; i < x.size(); ++i) samples[i] = std::int16_t(std::clamp(x[i] + sigma * unit(random), -32768.0f, 32767.0f));
}

LabelledRecording faster(const LabelledRecording& r, double factor) {
  LabelledRecording out = r;
  const std::size_t n = std::size_t(double(r.samples.size()) / factor);
  out.samples.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double x = double(i) * factor;
    const std::size_t a = std::min(r.samples.size() - 1, std::size_t(x));
    const std::size_t b = std::min(r.samples.size() - 1, a + 1);
    const double f = x - double(a);
    out.samples[i] = std::int16_t(std::lround((1.0 - f) * r.samples[a] + f * r.samples[b]));
  }
  for (Onset& o : out.onsets) o.t /= factor;
  out.speechEnd /= factor;
  return out;
}

Result<std::vector<Prompt>> recordedPrompts() {
  gzFile in = gzopen(kPromptTranscripts, "rb");
  if (!in)
    return Error{std::string(kPromptTranscripts) + ": cannot read the voice prompts' transcripts (Debian's asterisk-core-sounds-en)"};
  std::vector<Prompt> out;
  char line[4096];
  while (gzgets(in, line, sizeof line)) {
    std::string text(line);
    while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
    const std::size_t colon = text.find(": ");
    if (text.empty() || text[0] == ';' || colon == std::string::npos) continue;
    Prompt p;
    p.name = text.substr(0, colon);
    p.transcript = text.substr(colon + 2);
    p.file = fs::path(kPromptFolder) / (p.name + ".wav");
    // Words only: digits, keys ("*", "#") and bracketed descriptions of tones have no single
    // pronunciation to align.
    const bool wordsOnly = std::none_of(p.transcript.begin(), p.transcript.end(), [](char c) {
      return std::isdigit(static_cast<unsigned char>(c)) || c == '*' || c == '#' || c == '[' || c == '(' || c == '@' || c == '/';
    });
    std::error_code ec;
    if (wordsOnly && !p.transcript.empty() && fs::is_regular_file(p.file, ec)) out.push_back(std::move(p));
  }
  gzclose(in);
  if (out.empty()) return Error{std::string(kPromptFolder) + ": no voice prompts (Debian's asterisk-core-sounds-en-wav)"};
  return out;
}

bool heldOut(const std::string& name) {
  std::uint32_t h = 2166136261u;  // FNV-1a
  for (char c : lowercase(name)) h = (h ^ std::uint8_t(c)) * 16777619u;
  return h % 4 == 0;
}

Result<LabelledRecording> alignedPrompt(const Prompt& prompt, plugins::TranscriptAligner& aligner, const speech::PhonemeMap& arpabet) {
  AVATARA_TRY(heard, plugins::decodeAudio(prompt.file, speech::kFeatureRate));
  auto alignment = aligner.align(heard.samples, prompt.transcript);
  if (!alignment) return errorAt(prompt.file.string(), alignment.error().message);
  LabelledRecording out;
  out.name = prompt.name;
  out.transcript = prompt.transcript;
  out.samples = std::move(heard.samples);
  double end = -1;
  for (const auto& p : alignment->phones) {
    if (end >= 0 && p.start - end > 0.04) out.onsets.push_back({end, speech::kNeutralViseme});
    out.onsets.push_back({p.start, arpabet.visemeOf(p.phone).value_or(speech::kNeutralViseme)});
    end = p.end;
  }
  out.speechEnd = std::max(0.0, end);
  return out;
}

Result<std::vector<Syllable>> recordedSyllables() {
  const fs::path folder = "/usr/share/gcin-voice/ogg";
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) return Error{folder.string() + ": no recorded Mandarin syllables (Debian's gcin-voice)"};
  std::vector<fs::path> takes;
  for (const auto& entry : fs::directory_iterator(folder, ec)) {
    const std::string name = entry.path().filename().string();
    if (!entry.is_directory() || name.empty() || std::isdigit(static_cast<unsigned char>(name.back()))) continue;
    if (fs::is_regular_file(entry.path() / "3.ogg", ec)) takes.push_back(entry.path() / "3.ogg");
  }
  std::sort(takes.begin(), takes.end());
  std::vector<Syllable> out;
  for (const fs::path& take : takes) {
    AVATARA_TRY(heard, plugins::decodeAudio(take, speech::kFeatureRate));
    Syllable s;
    s.name = take.parent_path().filename().string();
    // ㄅ ㄆ ㄇ are U+3105..U+3107: UTF-8 E3 84 85..87.
    s.bilabial = s.name.size() >= 3 && std::uint8_t(s.name[0]) == 0xE3 && std::uint8_t(s.name[1]) == 0x84 &&
                 std::uint8_t(s.name[2]) >= 0x85 && std::uint8_t(s.name[2]) <= 0x87;
    std::vector<double> loudness;
    double peak = 0;
    for (std::size_t i = 0; i + 160 <= heard.samples.size(); i += 160) {
      double sum = 0;
      for (std::size_t j = i; j < i + 160; ++j) sum += double(heard.samples[j]) * heard.samples[j];
      loudness.push_back(std::sqrt(sum / 160.0));
      peak = std::max(peak, loudness.back());
    }
    std::size_t first = 0;
    while (first < loudness.size() && loudness[first] < 0.1 * peak) ++first;
    s.onset = double(first) * 0.01;
    s.samples = std::move(heard.samples);
    out.push_back(std::move(s));
  }
  if (out.empty()) return Error{folder.string() + ": no syllables in it"};
  return out;
}

void evaluate(const Syllable& syllable, const std::vector<speech::ClassifiedSegment>& found, SyllableEvaluation& into) {
  bool closed = false;
  for (const auto& s : found)
    if (s.viseme == 1 && s.start <= syllable.onset + 0.06 && s.end >= syllable.onset - 0.06) closed = true;
  if (syllable.bilabial) ++into.bilabial, into.closed += closed;
  else ++into.others, into.falseClosures += closed;
}

std::string SyllableEvaluation::report() const {
  char line[256];
  std::snprintf(line, sizeof line, "lips closed within 60 ms of the onset of %zu of %zu b/p/m syllables (%.1f %%); of %zu others, %zu (%.1f %%)\n",
                closed, bilabial, bilabial ? 100.0 * double(closed) / double(bilabial) : 0.0, others, falseClosures,
                others ? 100.0 * double(falseClosures) / double(others) : 0.0);
  return line;
}

Result<std::vector<LabelledRecording>> music(bool heldOutTrack) {
  const fs::path folder = "/usr/share/asterisk/moh";
  const char* tracks[] = {"macroform-cold_day", "macroform-robot_dity", "macroform-the_simplicity", "reno_project-system"};
  const char* heldOut[] = {"manolo_camp-morning_coffee"};
  std::vector<LabelledRecording> out;
  auto read = [&](const char* name) -> Status {
    const fs::path file = folder / (std::string(name) + ".wav");
    std::error_code ec;
    if (!fs::is_regular_file(file, ec)) return Error{file.string() + ": no music to hear (Debian's asterisk-moh-opsound-wav)"};
    AVATARA_TRY(heard, plugins::decodeAudio(file, speech::kFeatureRate));
    // Pieces of 3 s: a recording of music alone is as long as a sentence.
    constexpr std::size_t kPiece = 3 * speech::kFeatureRate;
    for (std::size_t at = 0; at + kPiece / 2 <= heard.samples.size(); at += kPiece) {
      LabelledRecording r;
      r.name = std::string(name) + " at " + std::to_string(at / speech::kFeatureRate) + " s";
      r.samples.assign(heard.samples.begin() + std::ptrdiff_t(at),
                       heard.samples.begin() + std::ptrdiff_t(std::min(heard.samples.size(), at + kPiece)));
      out.push_back(std::move(r));
    }
    return success();
  };
  if (heldOutTrack) {
    for (const char* t : heldOut) AVATARA_CHECK(read(t));
  } else {
    for (const char* t : tracks) AVATARA_CHECK(read(t));
  }
  return out;
}

double Evaluation::onsetPercentile(double p) const {
  if (onsetErrors.empty()) return 0;
  std::vector<double> v = onsetErrors;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, std::size_t(p * double(v.size())))];
}

void evaluate(const LabelledRecording& reference, const std::vector<speech::ClassifiedSegment>& found, Evaluation& into) {
  for (const auto& s : found)
    for (double t = s.start + 0.5 * speech::kFrameSeconds; t < s.end; t += speech::kFrameSeconds) {
      const int truth = reference.visemeAt(t);
      ++into.frames;
      into.framesAgree += truth == s.viseme;
      if (truth >= 1 && truth <= 20 && s.viseme >= 1 && s.viseme <= 20) ++into.confusion[std::size_t(truth - 1)][std::size_t(s.viseme - 1)];
    }
  for (const auto& s : found) {
    if (s.viseme != 1) continue;
    bool speaking = false, bilabial = false;
    for (double t = s.start + 0.5 * speech::kFrameSeconds; t < s.end; t += speech::kFrameSeconds)
      speaking |= reference.visemeAt(t) != speech::kNeutralViseme;
    for (double t = s.start - 0.06; t <= s.end + 0.06 && !bilabial; t += 0.005) bilabial = reference.visemeAt(t) == 1;
    if (!speaking) continue;  // closed lips in a pause: the rest mouth is closed too
    ++into.closuresShown;
    into.closuresElsewhere += !bilabial;
  }
  for (std::size_t k = 0; k < reference.onsets.size(); ++k) {
    const Onset& o = reference.onsets[k];
    // A run of one viseme is one mouth shape; its onset is where it begins.
    if ((k > 0 && reference.onsets[k - 1].viseme == o.viseme) || o.viseme == speech::kNeutralViseme || o.t >= reference.speechEnd) continue;
    double nearest = 1e9, closedWithin = 1e9;
    for (const auto& s : found)
      if (s.viseme == o.viseme) {
        nearest = std::min(nearest, std::abs(s.start - o.t));
        // How far from the onset the lips are closed at all (0 when the segment spans it).
        closedWithin = std::min(closedWithin, o.t < s.start ? s.start - o.t : (o.t >= s.end ? o.t - s.end : 0.0));
      }
    if (nearest < 0.15) into.onsetErrors.push_back(nearest);
    if (o.viseme == 1) {
      ++into.closures;
      if (closedWithin <= 0.06) ++into.closuresHit;
      else {
        char where[96];
        if (closedWithin < 1e8) std::snprintf(where, sizeof where, " at %.3f s (the nearest closure %.0f ms away)", o.t, 1e3 * closedWithin);
        else std::snprintf(where, sizeof where, " at %.3f s (no closure)", o.t);
        into.misses.push_back(reference.name + where);
      }
    }
  }
}

std::string Evaluation::report(const std::string& title) const {
  std::ostringstream out;
  char line[256];
  std::snprintf(line, sizeof line, "%s: lips closed within 60 ms of %zu of %zu b/p/m onsets (%.1f %%); onsets median %.0f ms, "
                                   "90th percentile %.0f ms; frames agreeing %.1f %%\n",
                title.c_str(), closuresHit, closures, 100.0 * closureRate(), 1e3 * onsetPercentile(0.5), 1e3 * onsetPercentile(0.9),
                100.0 * frameAgreement());
  out << line;
  std::snprintf(line, sizeof line, "closed lips shown while speaking: %zu, of them %zu (%.1f %%) with no b/p/m within 60 ms\n", closuresShown,
                closuresElsewhere, 100.0 * elsewhereRate());
  out << line << "confusion (rows: the reference's viseme; columns: found, % of the row's frames)\n     ";
  for (int c = 1; c <= 20; ++c) std::snprintf(line, sizeof line, "%4d", c), out << line;
  out << "  frames\n";
  for (std::size_t r = 0; r < 20; ++r) {
    std::size_t total = 0;
    for (std::size_t c = 0; c < 20; ++c) total += confusion[r][c];
    std::snprintf(line, sizeof line, "%4zu ", r + 1);
    out << line;
    for (std::size_t c = 0; c < 20; ++c) {
      if (total == 0 || confusion[r][c] == 0) out << "   .";
      else std::snprintf(line, sizeof line, "%4.0f", 100.0 * double(confusion[r][c]) / double(total)), out << line;
    }
    std::snprintf(line, sizeof line, "  %6zu\n", total);
    out << line;
  }
  return out.str();
}

}  // namespace avatara::corpora
