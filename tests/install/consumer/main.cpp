// Reads Chinese and speaks English with the installed libraries; prints what it got.
#include <iostream>

#include "plugins/espeak/espeak_engine.h"
#include "plugins/opencc/opencc_scripts.h"
#include "runtime/core/data_path.h"
#include "runtime/speech/mandarin_reader.h"

int main() {
  using namespace avatara;
  const auto data = DataSearchPath::fromEnvironment();
  auto readings = data.resolve("terra_pinyin.dict.yaml", "/");
  auto words = data.resolve("pinyin_simp.dict.yaml", "/");
  auto scripts = plugins::OpenccScripts::create();
  if (!readings || !words || !scripts) return 1;
  auto reader = speech::MandarinReader::load({*readings, *words}, *scripts);
  if (!reader) return 1;
  auto engine = plugins::EspeakEngine::create();
  if (!engine) return 1;
  auto spoken = (*engine)->synthesize({"Hello.", "en", false}, {});
  if (!spoken) return 1;
  std::cout << reader->read("你们好").pinyin() << " | " << (spoken->duration() > 0.1 ? "spoken" : "silent") << "\n";
  return 0;
}
