#include "runtime/speech/tts_engine.h"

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

Status writeWav(const Speech& speech, const std::string& file) {
  const std::string partial = file + ".partial";
  {
    std::ofstream out(partial, std::ios::binary | std::ios::trunc);
    if (!out) return errorAt(file, std::string("cannot write: ") + std::strerror(errno));
    const std::uint32_t dataBytes = std::uint32_t(speech.samples.size() * 2);
    auto u32 = [&](std::uint32_t v) { out.write(reinterpret_cast<const char*>(&v), 4); };
    auto u16 = [&](std::uint16_t v) { out.write(reinterpret_cast<const char*>(&v), 2); };
    out.write("RIFF", 4);
    u32(36 + dataBytes);
    out.write("WAVEfmt ", 8);
    u32(16);
    u16(1);  // PCM
    u16(1);  // mono
    u32(std::uint32_t(speech.sampleRate));
    u32(std::uint32_t(speech.sampleRate) * 2);
    u16(2);
    u16(16);
    out.write("data", 4);
    u32(dataBytes);
    out.write(reinterpret_cast<const char*>(speech.samples.data()), std::streamsize(dataBytes));
    if (!out) return errorAt(file, "cannot write the whole file");
  }
  std::error_code ec;
  std::filesystem::rename(partial, file, ec);
  if (ec) return errorAt(file, "cannot write: " + ec.message());
  return success();
}

}  // namespace avatara::speech
