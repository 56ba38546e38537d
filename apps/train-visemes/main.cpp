// avatara-train-visemes: trains the frame classifier of recorded speech (speech/frame_classifier.h)
// and measures it (docs/recorded-speech.md). Training speech: every sentence of a list said by
// espeak-ng in many deliveries — its voice variants, rates and pitches, with noise, a room's
// reverberation or a phone line's band — labelled by espeak-ng's own phoneme times, with
// stretches of noise alone; for English also each sentence said by flite's voices (Debian's
// flite: other speakers, labelled by flite's own segment times; --flite N) and the real voice
// prompts of Debian's asterisk-core-sounds-en-wav that are not held out, labelled by the
// transcript aligner.
// Seeded: the same inputs give the same model. `make train` runs it.
//
// --evaluate MODEL measures a model on what it never heard: sentences (--sentences, e.g.
// tests/data/behaviour/en-unseen.tsv) said by espeak-ng, and for English by each of flite's
// voices, and the held-out prompts.
#include <cstdio>
#include <fstream>
#include <iostream>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "plugins/espeak/espeak_engine.h"
#include "plugins/ffmpeg/ffmpeg_audio.h"
#include "plugins/pocketsphinx/recording_reader.h"
#include "plugins/pocketsphinx/transcript_aligner.h"
#include "runtime/core/data_path.h"
#include "runtime/core/number.h"
#include "runtime/core/result.h"
#include "runtime/speech/frame_classifier.h"
#include "runtime/speech/mandarin_reader.h"
#include "runtime/speech/phoneme_map.h"
#include "viseme_corpora.h"

using namespace avatara;

namespace {

int usage() {
  std::cerr << "usage: avatara-train-visemes --sentences FILE.tsv --map phonemes_LANG.xml --out FILE.model [--lang en|zh]\n"
               "                             [--seed N] [--epochs N] [--hidden N[,N...]] [--context N] [--deliveries N] [--perturbed N] [--flite N] [--flite-voices V,V...] [--no-real] [--no-balance] [--no-music]\n"
               "                             [--arpabet phonemes_en_arpabet.xml] [--closure-bias X]\n"
               "       avatara-train-visemes --show-alignment RECORDING \"TRANSCRIPT\"   (the aligner's phones)\n"
               "       avatara-train-visemes --evaluate FILE.model --sentences UNSEEN.tsv --map phonemes_LANG.xml [--lang en|zh] [--closure-bias X]\n"
               "  Trains the frame classifier of recorded speech on speech espeak-ng says (each sentence in N deliveries:\n"
               "  voice variants, rates, pitches, noise, reverberation, a phone line) and, for English, on the real voice\n"
               "  prompts of asterisk-core-sounds-en-wav that are not held out, and (--flite N) each sentence said N times by\n"
               "  flite's voices; or measures a model on unseen sentences and\n"
               "  the held-out prompts. zh: sentences in Chinese characters, read as pinyin with the Rime dictionaries.\n"
               "  --closure-bias X: the decoder's log-probability bonus for closed lips, kept in the model (or, with\n"
               "  --evaluate, tried in place of the model's).\n";
  return 2;
}

std::vector<std::string> sentencesOf(const std::string& file) {
  std::vector<std::string> out;
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);)
    if (!line.empty() && line[0] != '#') out.push_back(line.substr(0, line.find('\t')));
  return out;
}

// Mandarin sentences in characters, as the tone-numbered pinyin the Mandarin voice speaks.
Status readAsPinyin(std::vector<std::string>& sentences) {
  const DataSearchPath data = DataSearchPath::fromEnvironment();
  AVATARA_TRY(readings, data.resolve("terra_pinyin.dict.yaml", "."));
  AVATARA_TRY(words, data.resolve("pinyin_simp.dict.yaml", "."));
  AVATARA_TRY(reader, speech::MandarinReader::load({readings, words}, nullptr));
  for (std::string& sentence : sentences) sentence = reader.pinyin(sentence);
  return success();
}

// A delivery drawn at random: espeak-ng's variants are different speakers (formants, breath,
// pitch range); a third of recordings in noise, a quarter in a room, a quarter over a phone line.
corpora::Delivery randomDelivery(std::mt19937& random) {
  static const char* variants[] = {"", "m1", "m2", "m3", "m4", "m5", "m6", "m7", "f1", "f2", "f3", "f4", "f5", "klatt", "klatt2", "klatt3"};
  static const char* rates[] = {"x-slow", "slow", "medium", "fast", "x-fast"};
  static const char* pitches[] = {"x-low", "low", "medium", "high", "x-high"};
  auto pick = [&](auto& from) { return from[std::uniform_int_distribution<std::size_t>(0, std::size(from) - 1)(random)]; };
  std::uniform_real_distribution<double> unit(0, 1);
  corpora::Delivery d;
  d.variant = pick(variants);
  d.rate = pick(rates);
  d.pitch = pick(pitches);
  if (unit(random) < 0.35) d.noiseSnr = std::uniform_real_distribution<double>(10.0, 40.0)(random);
  if (unit(random) < 0.25) d.reverb = std::uniform_real_distribution<double>(0.15, 0.6)(random);
  d.telephone = unit(random) < 0.25;
  d.lead = std::uniform_real_distribution<double>(0.1, 0.5)(random);
  return d;
}

// flite's voices to train on (--flite-voices; all five by default, one left out to measure an
// unseen speaker).
std::vector<std::string> fliteVoices = {"kal", "kal16", "awb", "rms", "slt"};

// A delivery of flite's: one of those voices, slower or faster, higher or lower, through a
// channel drawn as for espeak-ng.
corpora::FliteVoice randomFliteVoice(std::mt19937& random) {
  corpora::FliteVoice v;
  v.name = fliteVoices[std::uniform_int_distribution<std::size_t>(0, fliteVoices.size() - 1)(random)];
  v.stretch = std::uniform_real_distribution<double>(0.75, 1.35)(random);
  v.pitch = std::uniform_real_distribution<double>(0.8, 1.25)(random);
  return v;
}

// Noise alone — white, and lowpassed toward pink and brown, quiet to loud — is the closed mouth:
// no phantom speech in a recording of a fan or a hiss.
corpora::LabelledRecording noiseAlone(std::mt19937& random) {
  const std::size_t length = std::size_t(std::uniform_real_distribution<double>(1.0, 3.0)(random) * speech::kFeatureRate);
  const float level = float(std::pow(10.0, std::uniform_real_distribution<double>(1.5, 4.0)(random)));
  const float smooth = std::uniform_real_distribution<float>(0.0f, 0.97f)(random);
  std::normal_distribution<float> unit(0.0f, 1.0f);
  corpora::LabelledRecording r;
  r.name = "noise";
  r.samples.resize(length);
  float state = 0.0f;
  for (std::int16_t& s : r.samples) {
    state = smooth * state + (1.0f - smooth) * unit(random);
    s = std::int16_t(std::clamp(level * state / std::max(0.05f, 1.0f - smooth), -32768.0f, 32767.0f));
  }
  return r;
}

// The ARPAbet phones' visemes, for the aligner's phones (--arpabet).
std::string arpabetFile = "samples/speech/phonemes_en_arpabet.xml";

Result<std::vector<corpora::LabelledRecording>> realPrompts(bool wantHeldOut) {
  AVATARA_TRY(prompts, corpora::recordedPrompts());
  AVATARA_TRY(aligner, plugins::sharedAligner());
  auto arpabet = speech::loadPhonemeMap(arpabetFile);
  if (!arpabet) return arpabet.error();
  std::vector<corpora::LabelledRecording> out;
  for (const auto& p : prompts) {
    if (corpora::heldOut(p.name) != wantHeldOut) continue;
    auto labelled = corpora::alignedPrompt(p, *aligner, *arpabet);
    if (!labelled) {
      std::cerr << "skipped: " << labelled.error().message << "\n";
      continue;
    }
    out.push_back(std::move(labelled).value());
  }
  return out;
}

int evaluateModel(const std::string& modelFile, const std::vector<std::string>& sentences, const std::string& language,
                  const speech::PhonemeMap& map, speech::TtsEngine& engine, std::optional<float> closureBias) {
  auto classifier = speech::FrameClassifier::load(modelFile);
  if (!classifier) return std::cerr << classifier.error().message << "\n", 1;
  if (closureBias) classifier->setClosureBias(*closureBias);
  std::printf("closure bias %.2f\n", double(classifier->closureBias()));
  std::mt19937 random(7);
  corpora::Evaluation synthetic;
  for (const std::string& s : sentences) {
    auto r = corpora::synthesise(engine, s, language, {}, map, random);
    if (!r) return std::cerr << r.error().message << "\n", 1;
    corpora::evaluate(*r, classifier->classify(r->samples), synthetic);
  }
  std::cout << synthetic.report(std::to_string(sentences.size()) + " unseen sentences, espeak-ng (" + language + ")");
  for (const auto& m : synthetic.misses) std::cout << "  missed: " << m << "\n";
  if (auto pieces = corpora::music(true)) {
    double rest = 0, total = 0;
    for (const auto& p : *pieces)
      for (const auto& s : classifier->classify(p.samples)) {
        total += s.end - s.start;
        if (s.viseme == speech::kNeutralViseme) rest += s.end - s.start;
      }
    std::printf("held-out music: the mouth at rest %.1f %% of %.0f s\n", 100.0 * rest / std::max(1e-9, total), total);
  }
  if (language != "en") {
    auto syllables = corpora::recordedSyllables();
    if (!syllables) return std::cerr << syllables.error().message << "\n", 1;
    corpora::SyllableEvaluation e;
    for (const auto& s : *syllables) corpora::evaluate(s, classifier->classify(s.samples), e);
    std::cout << syllables->size() << " recorded Mandarin syllables (gcin-voice): " << e.report();
    return 0;
  }
  // The unseen sentences in flite's voices, as they are.
  auto arpabet = speech::loadPhonemeMap(arpabetFile);
  if (!arpabet) return std::cerr << arpabet.error().message << "\n", 1;
  corpora::Evaluation other;
  for (const char* voice : {"kal16", "awb", "rms", "slt"}) {
    corpora::Evaluation one;
    for (const std::string& s : sentences) {
      auto r = corpora::fliteSays(s, {voice}, {}, *arpabet, random);
      if (!r) return std::cerr << r.error().message << "\n", 1;
      const auto found = classifier->classify(r->samples);
      corpora::evaluate(*r, found, other);
      corpora::evaluate(*r, found, one);
    }
    std::printf("flite's %s: lips closed at %zu of %zu b/p/m onsets (%.1f %%), frames agreeing %.1f %%\n", voice, one.closuresHit,
                one.closures, 100.0 * one.closureRate(), 100.0 * one.frameAgreement());
  }
  std::cout << other.report(std::to_string(sentences.size()) + " unseen sentences, flite's voices kal16, awb, rms, slt");
  auto real = realPrompts(true);
  if (!real) return std::cerr << real.error().message << "\n", 1;

  corpora::Evaluation heard;
  for (const auto& r : *real) corpora::evaluate(r, classifier->classify(r.samples), heard);
  std::cout << heard.report(std::to_string(real->size()) + " held-out voice prompts (a real voice, the aligner's phones the reference)");
  for (const auto& m : heard.misses) std::cout << "  missed: " << m << "\n";
  return 0;
}

}  // namespace

// The aligner's phones of one recording, to check the reference by ear and spectrogram.
int showAlignment(const std::string& file, const std::string& transcript) {
  auto heard = plugins::decodeAudio(file, speech::kFeatureRate);
  if (!heard) return std::cerr << heard.error().message << "\n", 1;
  auto aligner = plugins::sharedAligner();
  if (!aligner) return std::cerr << aligner.error().message << "\n", 1;
  auto alignment = (*aligner)->align(heard->samples, transcript);
  if (!alignment) return std::cerr << file << ": " << alignment.error().message << "\n", 1;
  for (const auto& p : alignment->phones)
    std::printf("%.3f %.3f %s %s\n", p.start, p.end, p.phone.c_str(), alignment->words[p.word].text.c_str());
  return 0;
}

int main(int argc, char** argv) {
  if (argc == 4 && std::string(argv[1]) == "--show-alignment") return showAlignment(argv[2], argv[3]);
  std::string sentencesFile, mapFile, out, language = "en", evaluate;
  std::uint32_t seed = 1;
  int epochs = 12, deliveries = 10, perturbed = 3, flite = 0;
  std::vector<std::size_t> hidden = {256};
  std::size_t context = speech::kContextFrames;
  bool real = true, balance = true, withMusic = true;
  std::optional<float> closureBias;
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    if (flag == "--no-real" || flag == "--no-balance" || flag == "--no-music") {
      (flag == "--no-real" ? real : flag == "--no-balance" ? balance : withMusic) = false;
      continue;
    }
    if (flag == "--help" || i + 1 >= argc) return usage();
    const std::string value = argv[++i];
    if (flag == "--sentences") sentencesFile = value;
    else if (flag == "--map") mapFile = value;
    else if (flag == "--out") out = value;
    else if (flag == "--evaluate") evaluate = value;
    else if (flag == "--seed") seed = std::uint32_t(std::stoul(value));
    else if (flag == "--epochs") epochs = std::stoi(value);
    else if (flag == "--hidden") {
      // "256" or "256,256": one hidden layer or more.
      hidden.clear();
      std::istringstream sizes(value);
      for (std::string h; std::getline(sizes, h, ',');) hidden.push_back(std::size_t(std::stoul(h)));
    }
    else if (flag == "--context") context = std::min(speech::kMaxContextFrames, std::size_t(std::stoul(value)));
    else if (flag == "--deliveries") deliveries = std::stoi(value);
    else if (flag == "--perturbed") perturbed = std::stoi(value);
    else if (flag == "--flite") flite = std::stoi(value);
    else if (flag == "--flite-voices") {
      fliteVoices.clear();
      std::istringstream names(value);
      for (std::string v; std::getline(names, v, ',');) fliteVoices.push_back(v);
      if (fliteVoices.empty()) return usage();
    }
    else if (flag == "--lang") language = value;
    else if (flag == "--arpabet") arpabetFile = value;
    else if (flag == "--closure-bias") {
      float bias = 0.0f;
      if (!parseNumber(value, bias, -10.0, 10.0)) return std::cerr << "--closure-bias: expected a number in -10..10, not '" << value << "'\n", 2;
      closureBias = bias;
    }
    else return usage();
  }
  if (sentencesFile.empty() || mapFile.empty() || (out.empty() && evaluate.empty())) return usage();
  if (language != "en" && language != "zh") return usage();
  std::vector<std::string> sentences = sentencesOf(sentencesFile);
  if (sentences.empty()) return std::cerr << sentencesFile << ": no sentences\n", 1;
  if (language == "zh")
    if (auto read = readAsPinyin(sentences); !read) return std::cerr << read.error().message << "\n", 1;
  auto map = speech::loadPhonemeMap(mapFile);
  if (!map) return std::cerr << map.error().message << "\n", 1;
  auto engine = plugins::EspeakEngine::create();
  if (!engine) return std::cerr << engine.error().message << "\n", 1;
  if (!evaluate.empty()) return evaluateModel(evaluate, sentences, language, *map, **engine, closureBias);

  std::mt19937 random(seed);
  std::vector<corpora::LabelledRecording> recordings;
  for (const std::string& sentence : sentences)
    for (int d = 0; d < deliveries; ++d) {
      // The first delivery is espeak-ng's own voice as it is; the others drawn at random.
      const corpora::Delivery delivery = d == 0 ? corpora::Delivery{} : randomDelivery(random);
      auto r = corpora::synthesise(**engine, sentence, language, delivery, *map, random);
      if (!r) return std::cerr << r.error().message << "\n", 1;
      recordings.push_back(std::move(r).value());
      if (recordings.size() % 100 == 0) std::cerr << "synthesised " << recordings.size() << "\n";
    }
  // flite's voices, for English: other speakers than espeak-ng's one formant model.
  if (language == "en" && flite > 0) {
    auto arpabet = speech::loadPhonemeMap(arpabetFile);
    if (!arpabet) return std::cerr << arpabet.error().message << "\n", 1;
    for (const std::string& sentence : sentences)
      for (int d = 0; d < flite; ++d) {
        const corpora::FliteVoice voice = randomFliteVoice(random);
        auto r = corpora::fliteSays(sentence, voice, randomDelivery(random), *arpabet, random);
        if (!r) return std::cerr << r.error().message << "\n", 1;
        recordings.push_back(std::move(r).value());
      }
    std::cerr << "flite said " << sentences.size() * std::size_t(flite) << "\n";
  }
  const std::size_t synthetic = recordings.size();
  if (real && language == "en") {
    auto prompts = realPrompts(false);
    if (!prompts) return std::cerr << prompts.error().message << "\n", 1;
    std::cerr << prompts->size() << " voice prompts aligned for training\n";
    // Each as recorded, and `perturbed` times more: said 8-15 % faster or slower (a different
    // voice's size and pace), half of those in a room or in noise.
    for (auto& p : *prompts) {
      std::uniform_real_distribution<double> unit(0, 1);
      for (int k = 0; k < perturbed; ++k) {
        const double factor = (k % 2 == 0 ? 1.08 : 1.0 / 1.08) + (k % 2 == 0 ? 0.07 : -0.07) * unit(random);
        corpora::LabelledRecording again = corpora::faster(p, factor);
        if (unit(random) < 0.5) {
          const bool room = unit(random) < 0.5;
          corpora::degrade(again.samples, room ? 0.0 : 10.0 + 25.0 * unit(random), room ? 0.15 + 0.4 * unit(random) : 0.0, random);
        }
        recordings.push_back(std::move(again));
      }
      recordings.push_back(std::move(p));
    }
  }
  for (std::size_t i = 0; i < synthetic / 6; ++i) recordings.push_back(noiseAlone(random));
  // Music is no speech either: the mouth at rest, whatever the singer or the synthesiser does.
  if (withMusic) {
    auto pieces = corpora::music(false);
    if (!pieces) return std::cerr << pieces.error().message << "\n", 1;
    std::cerr << pieces->size() << " pieces of music\n";
    for (auto& p : *pieces) {
      // At the level it came, and quieter or louder.
      const double gain = std::pow(10.0, std::uniform_real_distribution<double>(-1.0, 0.3)(random));
      for (std::int16_t& x : p.samples) x = std::int16_t(std::clamp(double(x) * gain, -32768.0, 32767.0));
      recordings.push_back(std::move(p));
    }
  }

  // The features normalised as they are heard, from the training speech's own statistics.
  std::vector<std::vector<speech::FrameFeatures>> features;
  for (const auto& r : recordings) features.push_back(speech::frameFeatures(r.samples, speech::FeaturePrior::neutral(), false));
  const speech::FeaturePrior prior = speech::FeaturePrior::of(features);
  std::vector<std::vector<int>> labels;
  std::size_t frames = 0;
  for (std::size_t i = 0; i < recordings.size(); ++i) {
    features[i] = speech::frameFeatures(recordings[i].samples, prior);
    labels.push_back(recordings[i].frameLabels(features[i].size()));
    frames += features[i].size();
  }
  std::cerr << recordings.size() << " recordings, " << frames << " frames\n";
  // Each viseme's loss weighted by the inverse square root of its share of the frames (the rest
  // mouth, two thirds of them, counts least; a closure, a few frames each, more).
  std::array<std::size_t, speech::kVisemeClasses> counts{};
  for (const auto& l : labels)
    for (int v : l)
      if (v >= 1 && v <= int(speech::kVisemeClasses)) ++counts[std::size_t(v - 1)];
  std::array<float, speech::kVisemeClasses> weights;
  double mean = 0;
  for (std::size_t v = 0; v < weights.size(); ++v) mean += (weights[v] = float(1.0 / std::sqrt(double(std::max<std::size_t>(counts[v], 100)))));
  mean /= double(weights.size());
  for (float& w : weights) w = balance ? std::min(4.0f, w / float(mean)) : 1.0f;
  auto classifier = speech::FrameClassifier::untrained(hidden, seed, prior, context);
  for (int e = 0; e < epochs; ++e) {
    const double rate = 0.05 * std::pow(0.8, e);
    const double loss = classifier.trainEpoch(features, labels, rate, seed + std::uint32_t(e), weights);
    std::size_t right = 0, total = 0;
    for (std::size_t r = 0; r < features.size(); r += 7) {
      const auto logp = classifier.logProbabilities(features[r]);
      for (std::size_t f = 0; f < logp.size(); ++f, ++total)
        right += int(std::max_element(logp[f].begin(), logp[f].end()) - logp[f].begin()) + 1 == labels[r][f];
    }
    std::fprintf(stderr, "epoch %d: loss %.3f, frames right %.1f %%\n", e + 1, loss, 100.0 * double(right) / double(total));
  }
  if (closureBias) classifier.setClosureBias(*closureBias);
  if (auto saved = classifier.save(out); !saved) return std::cerr << saved.error().message << "\n", 1;
  std::cout << out << "\n";
  return 0;
}
