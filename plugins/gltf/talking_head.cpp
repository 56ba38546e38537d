#include "plugins/gltf/talking_head.h"

#include <cmath>

#include "runtime/core/json_writer.h"

namespace avatara::gltf {

std::string talkingHeadJson(const SampledPerformance& sampled) {
  const auto ms = [](double seconds) { return std::llround(seconds * 1000.0); };
  JsonWriter json;
  json.beginObject();
  if (!sampled.audio.empty()) json.key("audio").value(sampled.audio);
  json.key("speechStart").value(ms(sampled.lead));
  const auto lists = [&](const std::vector<TimedMark>& marks, const char* names, const char* times, const char* durations) {
    json.key(names).beginArray();
    for (const TimedMark& m : marks) json.value(m.text);
    json.endArray().key(times).beginArray();
    for (const TimedMark& m : marks) json.value(ms(m.start));
    json.endArray().key(durations).beginArray();
    // The duration as the difference of the rounded times, so that one mark ends where the next begins.
    for (const TimedMark& m : marks) json.value(ms(m.end) - ms(m.start));
    json.endArray();
  };
  lists(sampled.words, "words", "wtimes", "wdurations");
  lists(sampled.visemes, "visemes", "vtimes", "vdurations");
  json.endObject();
  return json.text() + "\n";
}

}  // namespace avatara::gltf
