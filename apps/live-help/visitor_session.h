// One visitor's connection: a WebSocket carrying the protocol of docs/live-help.md, with the
// dialogue state of that visitor alone. Every message is checked before it is acted on —
// its size, its JSON, its type and fields, the visitor's rate — and a bad one gets an error
// message naming what was wrong; a visitor who keeps flooding, or whose unread answers pile up,
// is dropped. Answers are performed on worker threads and stream back sentence by sentence; a
// new question (or "interrupt") stops the one being spoken.
#pragma once

#include <QObject>
#include <QPointer>

#include <atomic>
#include <chrono>
#include <memory>
#include <optional>

#include "dialogue/conversation.h"

class QWebSocket;
class QThreadPool;
class QTimer;

namespace avatara::livehelp {

class Desk;
class VoiceInput;

struct SessionLimits {
  qint64 maxTextBytes = 64 * 1024;      // a text message
  double maxAudioSeconds = 10.0;        // a spoken question
  qint64 maxMessageBytes = 2 * 1024 * 1024;  // anything larger is refused by the socket itself
  double messagesPerSecond = 5.0, burst = 20.0;  // the rate a visitor may send at
  int floodStrikes = 60;                // messages over the rate before the visitor is dropped
  qint64 maxBacklogBytes = 32 * 1024 * 1024;  // answers sent but not yet read
  int idleSeconds = 600;                // no message for this long: the session ends
};

class VisitorSession : public QObject {
  Q_OBJECT
 public:
  VisitorSession(std::unique_ptr<QWebSocket> socket, const Desk& desk, const VoiceInput* voice, QThreadPool& workers,
                 const SessionLimits& limits, quint64 id, QObject* parent = nullptr);
  ~VisitorSession() override;

 signals:
  void finished(quint64 id);

 private:
  void onText(const QString& message);
  void onBinary(const QByteArray& message);
  void respond(const QString& utterance);
  void perform(const dialogue::Turn& turn);
  void interrupt();
  bool withinRate();
  void sendJson(const QByteArray& json);
  void sendError(const QString& code, const QString& message);
  void close(int code, const QString& reason);

  std::unique_ptr<QWebSocket> socket_;
  const Desk& desk_;
  const VoiceInput* voice_;
  QThreadPool& workers_;
  SessionLimits limits_;
  quint64 id_;
  dialogue::Conversation conversation_;
  bool greeted_ = false;
  std::uint32_t answers_ = 0;
  // Shared with the workers: the answer that may still be delivered, and whether anyone listens.
  struct Link {
    std::atomic<std::uint32_t> current{0};
    std::atomic<bool> open{true};
  };
  std::shared_ptr<Link> link_;
  double tokens_;
  std::chrono::steady_clock::time_point lastRefill_;
  int strikes_ = 0;
  QTimer* idle_ = nullptr;
};

}  // namespace avatara::livehelp
