// avatara-train-visemes: trains the frame classifier of recorded speech (speech/frame_classifier.h)
// on speech espeak-ng synthesises with its own phoneme times — every sentence of a list at
// three rates and three pitches, half of them with noise at 15-40 dB, with stretches of noise
// alone before and after, and recordings of noise alone (the closed mouth) — and writes the model. Seeded: the same inputs
// give the same model. `make train` runs it on tests/data/behaviour/en.tsv.
#include <cstdio>
#include <fstream>
#include <iostream>
#include <random>
#include <string>
#include <vector>

#include "plugins/espeak/espeak_engine.h"
#include "plugins/ffmpeg/ffmpeg_audio.h"
#include "runtime/core/data_path.h"
#include "runtime/core/xml_text.h"
#include "runtime/speech/mandarin_reader.h"
#include "runtime/speech/frame_classifier.h"
#include "runtime/speech/phoneme_map.h"

using namespace avatara;

namespace {

int usage() {
  std::cerr << "usage: avatara-train-visemes --sentences FILE.tsv --map phonemes_LANG.xml --out FILE.model [--lang en|zh]\n"
               "                             [--seed N] [--epochs N]\n"
               "  (zh: sentences in Chinese characters, read as pinyin with the Rime dictionaries on the data path)\n";
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  std::string sentencesFile, mapFile, out, language = "en";
  std::uint32_t seed = 1;
  int epochs = 12;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i], value = argv[i + 1];
    if (flag == "--sentences") sentencesFile = value;
    else if (flag == "--map") mapFile = value;
    else if (flag == "--out") out = value;
    else if (flag == "--seed") seed = std::uint32_t(std::stoul(value));
    else if (flag == "--epochs") epochs = std::stoi(value);
    else if (flag == "--lang") language = value;
    else return usage();
  }
  if (sentencesFile.empty() || mapFile.empty() || out.empty()) return usage();
  std::vector<std::string> sentences;
  std::ifstream in(sentencesFile);
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    sentences.push_back(line.substr(0, line.find('\t')));
  }
  if (language != "en" && language != "zh") return usage();
  // Mandarin sentences in characters, read as the tone-numbered pinyin the Mandarin voice speaks.
  if (language == "zh") {
    const DataSearchPath data = DataSearchPath::fromEnvironment();
    auto readings = data.resolve("terra_pinyin.dict.yaml", ".");
    auto words = data.resolve("pinyin_simp.dict.yaml", ".");
    if (!readings || !words) {
      std::cerr << (readings ? words.error().message : readings.error().message) << "\n";
      return 1;
    }
    auto reader = speech::MandarinReader::load({*readings, *words}, nullptr);
    if (!reader) {
      std::cerr << reader.error().message << "\n";
      return 1;
    }
    for (std::string& sentence : sentences) sentence = reader->pinyin(sentence);
  }
  auto map = speech::loadPhonemeMap(mapFile);
  auto engine = plugins::EspeakEngine::create();
  if (!map || !engine) {
    std::cerr << (map ? engine.error().message : map.error().message) << "\n";
    return 1;
  }
  std::mt19937 random(seed);
  std::vector<std::vector<speech::FrameFeatures>> recordings;
  std::vector<std::vector<int>> labels;
  const char* rates[] = {"slow", "medium", "fast"};
  const char* pitches[] = {"low", "medium", "high"};
  const std::string wav = "/tmp/avatara-train-visemes-" + std::to_string(::getpid()) + ".wav";
  std::size_t made = 0;
  for (const std::string& sentence : sentences)
    for (const char* rate : rates)
      for (const char* pitch : pitches) {
        const std::string ssml = std::string("<speak><prosody rate=\"") + rate + "\" pitch=\"" + pitch + "\">" +
                                 xml_text::escape(sentence) + "</prosody></speak>";
        auto said = (*engine)->synthesize({ssml, language, true});
        if (!said || said->samples.empty()) continue;
        // 16 kHz through ffmpeg, as a recording is read.
        if (!speech::writeWav(*said, wav)) return 1;
        auto heard = plugins::decodeAudio(wav, speech::kFeatureRate);
        if (!heard) {
          std::cerr << heard.error().message << "\n";
          return 1;
        }
        // Noise alone before and after; noise under the speech for half of them.
        std::normal_distribution<float> unit(0.0f, 1.0f);
        double power = 0;
        for (std::int16_t s : heard->samples) power += double(s) * s;
        power /= double(heard->samples.size());
        const bool noisy = std::uniform_real_distribution<double>(0, 1)(random) < 0.5;
        const double snr = std::uniform_real_distribution<double>(15.0, 40.0)(random);
        const float sigma = float(std::sqrt(power / std::pow(10.0, snr / 10.0))) * (noisy ? 1.0f : 0.05f);
        const std::size_t pad = std::size_t(0.3 * speech::kFeatureRate);
        std::vector<std::int16_t> samples(pad, 0);
        samples.insert(samples.end(), heard->samples.begin(), heard->samples.end());
        samples.insert(samples.end(), pad, 0);
        for (std::int16_t& s : samples) s = std::int16_t(std::clamp(float(s) + sigma * unit(random), -32768.0f, 32767.0f));
        // Each frame labelled by the phoneme espeak-ng was saying at its centre.
        std::vector<std::pair<double, int>> onsets;  // seconds in `samples`, viseme
        for (const auto& e : said->events)
          if (e.kind == speech::SpeechEventKind::Phoneme)
            onsets.push_back({0.3 + said->seconds(e.sample), map->visemeOf(e.name).value_or(speech::kNeutralViseme)});
        const double speechEnd = 0.3 + said->duration();
        auto frames = speech::frameFeatures(samples);
        std::vector<int> frameLabels(frames.size(), speech::kNeutralViseme);
        std::size_t k = 0;
        for (std::size_t f = 0; f < frames.size(); ++f) {
          const double t = double(f) * speech::kFrameSeconds + 0.0125;
          while (k + 1 < onsets.size() && onsets[k + 1].first <= t) ++k;
          if (!onsets.empty() && t >= onsets[0].first && t < speechEnd) frameLabels[f] = onsets[k].second;
        }
        recordings.push_back(std::move(frames));
        labels.push_back(std::move(frameLabels));
        if (++made % 100 == 0) std::cerr << "synthesised " << made << "\n";
      }
  std::remove(wav.c_str());
  // Noise alone — white, and lowpassed toward pink and brown, quiet to loud — is the closed
  // mouth: no phantom speech in a recording of a fan or a hiss.
  for (int i = 0; i < int(made / 6); ++i) {
    const std::size_t length = std::size_t(std::uniform_real_distribution<double>(1.0, 3.0)(random) * speech::kFeatureRate);
    const float level = float(std::pow(10.0, std::uniform_real_distribution<double>(1.5, 4.0)(random)));
    const float smooth = std::uniform_real_distribution<float>(0.0f, 0.97f)(random);
    std::normal_distribution<float> unit(0.0f, 1.0f);
    std::vector<std::int16_t> samples(length);
    float state = 0.0f;
    for (std::int16_t& s : samples) {
      state = smooth * state + (1.0f - smooth) * unit(random);
      s = std::int16_t(std::clamp(level * state / std::max(0.05f, 1.0f - smooth), -32768.0f, 32767.0f));
    }
    auto frames = speech::frameFeatures(samples);
    labels.emplace_back(frames.size(), speech::kNeutralViseme);
    recordings.push_back(std::move(frames));
  }
  std::size_t frames = 0;
  for (const auto& r : recordings) frames += r.size();
  std::cerr << made << " recordings, " << frames << " frames\n";
  auto classifier = speech::FrameClassifier::untrained(96, seed);
  for (int e = 0; e < epochs; ++e) {
    const double rate = 0.05 * std::pow(0.8, e);
    const double loss = classifier.trainEpoch(recordings, labels, rate, seed + std::uint32_t(e));
    std::size_t right = 0, total = 0;
    for (std::size_t r = 0; r < recordings.size(); r += 7) {
      const auto logp = classifier.logProbabilities(recordings[r]);
      for (std::size_t f = 0; f < logp.size(); ++f, ++total)
        right += int(std::max_element(logp[f].begin(), logp[f].end()) - logp[f].begin()) + 1 == labels[r][f];
    }
    std::fprintf(stderr, "epoch %d: loss %.3f, frames right %.1f %%\n", e + 1, loss, 100.0 * double(right) / double(total));
  }
  if (auto saved = classifier.save(out); !saved) {
    std::cerr << saved.error().message << "\n";
    return 1;
  }
  std::cout << out << "\n";
  return 0;
}
