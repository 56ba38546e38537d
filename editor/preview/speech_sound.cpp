#include "editor/preview/speech_sound.h"

#include <algorithm>

#include <QAudioDevice>
#include <QAudioFormat>
#include <QAudioSink>
#include <QBuffer>
#include <QMediaDevices>

#include "runtime/speech/tts_engine.h"

namespace avatara::editor {

SpeechSound::SpeechSound(QObject* parent) : QObject(parent) { silence_ = tr("no speech yet"); }

SpeechSound::~SpeechSound() { stop(); }

void SpeechSound::setSpeech(const speech::Speech* speech) {
  stop();
  sink_.reset();
  pcm_.clear();
  sampleRate_ = 0;
  if (!speech || speech->samples.empty() || speech->sampleRate <= 0) {
    silence_ = tr("no speech");
    return;
  }
  pcm_ = QByteArray(reinterpret_cast<const char*>(speech->samples.data()), qsizetype(speech->samples.size() * sizeof(std::int16_t)));
  sampleRate_ = speech->sampleRate;
  const QAudioDevice device = QMediaDevices::defaultAudioOutput();
  if (device.isNull()) {
    silence_ = tr("no sound device: playing silently");
    return;
  }
  QAudioFormat format;
  format.setSampleRate(sampleRate_);
  format.setChannelCount(1);
  format.setSampleFormat(QAudioFormat::Int16);
  if (!device.isFormatSupported(format)) {
    silence_ = tr("%1 does not play 16-bit mono at %2 Hz: playing silently").arg(device.description()).arg(sampleRate_);
    return;
  }
  sink_ = std::make_unique<QAudioSink>(device, format);
  silence_.clear();
}

void SpeechSound::play(double seconds) {
  stop();
  if (!sink_ || pcm_.isEmpty()) return;
  const qsizetype bytesPerSecond = qsizetype(sampleRate_) * qsizetype(sizeof(std::int16_t));
  const qsizetype offset = std::clamp<qsizetype>(qsizetype(seconds * double(bytesPerSecond)) & ~qsizetype(1), 0, pcm_.size());
  if (offset >= pcm_.size()) return;
  buffer_ = std::make_unique<QBuffer>();
  buffer_->setData(pcm_.mid(offset));
  buffer_->open(QIODevice::ReadOnly);
  sink_->start(buffer_.get());
}

void SpeechSound::stop() {
  if (sink_) sink_->stop();
  buffer_.reset();
}

}  // namespace avatara::editor
