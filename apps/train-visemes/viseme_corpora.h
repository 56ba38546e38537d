// Speech with known viseme times, for training the frame classifier (speech/frame_classifier.h)
// and for measuring it: espeak-ng's synthetic speech with its own phoneme events, and real
// recorded English — Allison Smith's voice prompts in Debian's asterisk-core-sounds-en-wav,
// with their transcripts — whose reference is the transcript aligner's phones. A prompt is
// held out (never trained on) or trainable by a hash of its name, so every program splits the
// real recordings the same way. The measures are issue 14's: closed lips within ±60 ms of each
// b/p/m onset, viseme onset errors, frame agreement and the confusion between visemes.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "runtime/core/result.h"
#include "runtime/speech/frame_classifier.h"

namespace avatara::speech {
class PhonemeMap;
class TtsEngine;
}  // namespace avatara::speech
namespace avatara::plugins {
class TranscriptAligner;
}

namespace avatara::corpora {

struct Onset {
  double t = 0;
  int viseme = 20;  // kNeutralViseme where the voice pauses
};

// 16 kHz mono, and when each viseme begins; after `speechEnd` (and before the first onset) the
// mouth is at rest.
struct LabelledRecording {
  std::string name, transcript;
  std::vector<std::int16_t> samples;
  std::vector<Onset> onsets;
  double speechEnd = 0;

  int visemeAt(double t) const;
  // The label of each of the classifier's frames (its centre's viseme).
  std::vector<int> frameLabels(std::size_t frames) const;
};

// How espeak-ng says a sentence: its rate and pitch (SSML words), the voice variant ("" or
// "m3", "f2", ...), and what the recording goes through afterwards.
struct Delivery {
  std::string rate = "medium", pitch = "medium", variant;
  double noiseSnr = 0;      // dB of white noise under the speech; 0 for none
  bool telephone = false;   // through an 8 kHz channel, as a phone line or a voice prompt
  double reverb = 0;        // seconds the room takes to fall 60 dB; 0 for none
  double lead = 0.3;        // noise or silence before and after the speech
};

// espeak-ng says `sentence` (`language` "en" or "zh", pinyin for "zh"), read back at 16 kHz
// through ffmpeg as a recording is; each frame's reference is the phoneme said at its centre.
Result<LabelledRecording> synthesise(speech::TtsEngine& engine, const std::string& sentence, const std::string& language,
                                     const Delivery& delivery, const speech::PhonemeMap& map, std::mt19937& random);

// Another synthesiser's voices, made from recordings of real speakers: Debian's flite with CMU's
// voices (kal16, awb, rms, slt). `stretch` lengthens every segment (> 1 slower), `pitch` scales
// the voice's pitch. Labelled by flite's own segment times (a stop's segment begins at its
// closure) through the ARPAbet map; the recording goes through `delivery`'s channel (its
// rate, pitch and variant are espeak-ng's and do not apply).
struct FliteVoice {
  std::string name = "slt";
  double stretch = 1.0, pitch = 1.0;
};
Result<LabelledRecording> fliteSays(const std::string& sentence, const FliteVoice& voice, const Delivery& delivery,
                                    const speech::PhonemeMap& arpabet, std::mt19937& random);

// A room's reverberation (`reverb`: seconds to fall 60 dB; 0 for none), then white noise
// `noiseSnr` dB under the voice (0 for none).
void degrade(std::vector<std::int16_t>& samples, double noiseSnr, double reverb, std::mt19937& random);

// The recording said `factor` times faster (pitch and formants move with it, as in a smaller or
// larger voice): resampled by interpolation, its onsets scaled.
LabelledRecording faster(const LabelledRecording& r, double factor);

// Allison's prompts that say only words (no digits, keys or bracketed tones), with their
// transcripts from the package's core-sounds-en.txt.gz; an error naming what is not installed.
struct Prompt {
  std::string name, transcript;
  std::filesystem::path file;
};
Result<std::vector<Prompt>> recordedPrompts();
// One in four prompts, by a hash of its name, is held out for measuring and never trained on.
bool heldOut(const std::string& name);

// A prompt read at 16 kHz and aligned with its transcript: each aligned phone's viseme (through
// the ARPAbet map) from its start; a gap of more than 40 ms between phones is a pause.
Result<LabelledRecording> alignedPrompt(const Prompt& prompt, plugins::TranscriptAligner& aligner, const speech::PhonemeMap& arpabet);

// Real Mandarin: gcin-voice's recorded syllables (Debian's gcin-voice; one speaker, each
// syllable alone, named in Zhuyin), those without a tone mark, one take each. A syllable whose
// initial is b, p or m (ㄅ ㄆ ㄇ) must close the lips around the voice's onset; any other must not.
struct Syllable {
  std::string name;  // in Zhuyin
  bool bilabial = false;
  std::vector<std::int16_t> samples;  // 16 kHz
  double onset = 0;                   // where the voice first reaches a tenth of its peak (10 ms RMS)
};
Result<std::vector<Syllable>> recordedSyllables();

struct SyllableEvaluation {
  std::size_t bilabial = 0, closed = 0, others = 0, falseClosures = 0;
  std::string report() const;
};
// Closed: a found closure within ±60 ms of the onset.
void evaluate(const Syllable& syllable, const std::vector<speech::ClassifiedSegment>& found, SyllableEvaluation& into);

// Music (asterisk's music on hold, Debian's asterisk-moh-opsound-wav), which is no speech: the
// mouth stays at rest. Four tracks, cut into pieces of a few seconds, are for training; one
// (morning_coffee) is held out.
Result<std::vector<LabelledRecording>> music(bool heldOutTrack);

// What a lip-sync did against a reference, summed over recordings.
struct Evaluation {
  std::size_t closures = 0, closuresHit = 0, frames = 0, framesAgree = 0;
  // The closed lips the lip-sync shows during speech, and those of them with no b, p or m of
  // the reference within ±60 ms: a mouth shutting on a t or an s, which a viewer sees too.
  std::size_t closuresShown = 0, closuresElsewhere = 0;
  std::vector<double> onsetErrors;                                 // seconds, of onsets found within 150 ms
  std::array<std::array<std::size_t, 20>, 20> confusion{};         // [reference - 1][found - 1], 10 ms frames
  std::vector<std::string> misses;                                 // closures not found, where

  double closureRate() const { return closures ? double(closuresHit) / double(closures) : 0.0; }
  double frameAgreement() const { return frames ? double(framesAgree) / double(frames) : 0.0; }
  double elsewhereRate() const { return closuresShown ? double(closuresElsewhere) / double(closuresShown) : 0.0; }
  double onsetPercentile(double p) const;
  // A table for people: the rates, then the confusion as rows of percentages.
  std::string report(const std::string& title) const;
};

// `found`: the visemes the lip-sync chose (segments, in time order). A b/p/m onset counts as
// closed when the found lips are closed at some moment within ±60 ms of it (a stop's lips close
// at its closure, which espeak-ng's event for it may follow by the closure's 50-70 ms of
// silence: the event marks the burst); an onset's error is to the nearest start of its viseme.
void evaluate(const LabelledRecording& reference, const std::vector<speech::ClassifiedSegment>& found, Evaluation& into);

}  // namespace avatara::corpora
