#include "runtime/speech/tts_engine.h"

#include <algorithm>
#include <cmath>

#include "runtime/core/atomic_file.h"

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace avatara::speech {

TtsWorker::TtsWorker(std::unique_ptr<TtsEngine> engine) : engine_(std::move(engine)), thread_([this] { run(); }) {}

TtsWorker::~TtsWorker() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

std::future<Result<Speech>> TtsWorker::submit(SpeechRequest request) {
  std::promise<Result<Speech>> promise;
  auto future = promise.get_future();
  {
    std::lock_guard lock(mutex_);
    queue_.emplace_back(std::move(request), std::move(promise));
  }
  wake_.notify_one();
  return future;
}

void TtsWorker::run() {
  while (true) {
    std::unique_lock lock(mutex_);
    wake_.wait(lock, [this] { return stopping_ || !queue_.empty(); });
    if (queue_.empty()) return;  // stopping, and nothing left to answer
    auto [request, promise] = std::move(queue_.front());
    queue_.pop_front();
    lock.unlock();
    promise.set_value(engine_->synthesize(request));
  }
}

Speech withLeadingSilence(const Speech& speech, double seconds) {
  Speech out;
  out.sampleRate = speech.sampleRate;
  out.samples.assign(std::size_t(std::lround(std::max(0.0, seconds) * speech.sampleRate)), 0);
  out.samples.insert(out.samples.end(), speech.samples.begin(), speech.samples.end());
  return out;
}

std::string wavBytes(const Speech& speech) {
  const std::uint32_t dataBytes = std::uint32_t(speech.samples.size() * 2);
  std::string bytes;
  bytes.reserve(44 + dataBytes);
  auto u32 = [&](std::uint32_t v) { bytes.append(reinterpret_cast<const char*>(&v), 4); };
  auto u16 = [&](std::uint16_t v) { bytes.append(reinterpret_cast<const char*>(&v), 2); };
  bytes += "RIFF";
  u32(36 + dataBytes);
  bytes += "WAVEfmt ";
  u32(16);
  u16(1);  // PCM
  u16(1);  // mono
  u32(std::uint32_t(speech.sampleRate));
  u32(std::uint32_t(speech.sampleRate) * 2);
  u16(2);
  u16(16);
  bytes += "data";
  u32(dataBytes);
  bytes.append(reinterpret_cast<const char*>(speech.samples.data()), dataBytes);
  return bytes;
}

Status writeWav(const Speech& speech, const std::string& file) { return writeFileAtomically(file, wavBytes(speech)); }

}  // namespace avatara::speech
