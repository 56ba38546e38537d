// The preview's sound: the synthesised speech played through Qt Multimedia's default audio
// output, from any point. The preview's clock stays its own — the sound follows it, it does not
// drive it — so with no sound device (CI, a headless machine, no PulseAudio) the preview plays
// silently at the right speed and this says why it is silent.
#pragma once

#include <memory>
#include <vector>

#include <QByteArray>
#include <QObject>
#include <QString>

class QAudioSink;
class QBuffer;

namespace avatara::speech {
struct Speech;
}

namespace avatara::editor {

class SpeechSound final : public QObject {
  Q_OBJECT

 public:
  explicit SpeechSound(QObject* parent = nullptr);
  ~SpeechSound() override;

  // The speech to play (copied); null: none.
  void setSpeech(const speech::Speech* speech);
  // Plays from `seconds` into the speech (nothing past its end); stops what was playing.
  void play(double seconds);
  void stop();
  bool audible() const { return sink_ != nullptr; }
  // Why nothing is heard (no output device, no speech), or empty while it is heard.
  const QString& silence() const { return silence_; }

 private:
  QByteArray pcm_;
  int sampleRate_ = 0;
  std::unique_ptr<QAudioSink> sink_;
  std::unique_ptr<QBuffer> buffer_;
  QString silence_;
};

}  // namespace avatara::editor
