#include "apps/live-help/visitor_session.h"

#include <QCoreApplication>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRunnable>
#include <QThreadPool>
#include <QTimer>
#include <QWebSocket>

#include "apps/live-help/desk.h"
#include "apps/live-help/voice_input.h"

namespace avatara::livehelp {

namespace {

QByteArray json(const QJsonObject& object) { return QJsonDocument(object).toJson(QJsonDocument::Compact); }

QJsonObject turnJson(const dialogue::Turn& turn, std::uint32_t answer) {
  QJsonObject o{{"type", "answer"},
                {"answer", qint64(answer)},
                {"intent", QString::fromStdString(turn.intent)},
                {"language", QString::fromStdString(turn.language)},
                {"text", QString::fromStdString(turn.text)},
                {"ends", turn.ends}};
  if (!turn.recipe.empty()) o["step"] = QString::fromStdString(turn.recipe + "/" + turn.step);
  return o;
}

}  // namespace

VisitorSession::VisitorSession(std::unique_ptr<QWebSocket> socket, const Desk& desk, const VoiceInput* voice, QThreadPool& workers,
                               const SessionLimits& limits, quint64 id, QObject* parent)
    : QObject(parent),
      socket_(std::move(socket)),
      desk_(desk),
      voice_(voice),
      workers_(workers),
      limits_(limits),
      id_(id),
      conversation_(desk.recipes(), "en"),
      link_(std::make_shared<Link>()),
      tokens_(limits.burst),
      lastRefill_(std::chrono::steady_clock::now()) {
  socket_->setMaxAllowedIncomingMessageSize(quint64(limits_.maxMessageBytes));
  socket_->setMaxAllowedIncomingFrameSize(quint64(limits_.maxMessageBytes));
  connect(socket_.get(), &QWebSocket::textMessageReceived, this, &VisitorSession::onText);
  connect(socket_.get(), &QWebSocket::binaryMessageReceived, this, &VisitorSession::onBinary);
  connect(socket_.get(), &QWebSocket::disconnected, this, [this] {
    link_->open = false;
    emit finished(id_);
  });
  idle_ = new QTimer(this);
  idle_->setSingleShot(true);
  idle_->setInterval(limits_.idleSeconds * 1000);
  connect(idle_, &QTimer::timeout, this, [this] { close(1000, "idle for too long"); });
  idle_->start();

  QJsonObject names;
  QJsonArray languages;
  for (const auto& [code, set] : desk_.recipes().languages) {
    languages.append(QString::fromStdString(code));
    names[QString::fromStdString(code)] = QString::fromStdString(set.name);
  }
  QJsonArray targets;
  for (const std::string& t : desk_.targetNames()) targets.append(QString::fromStdString(t));
  sendJson(json({{"type", "welcome"},
                 {"session", qint64(id_)},
                 {"avatar", "/avatar.glb"},
                 {"languages", languages},
                 {"names", names},
                 {"targets", targets},
                 {"voice", voice_ != nullptr},
                 {"limits", QJsonObject{{"textBytes", limits_.maxTextBytes}, {"audioSeconds", limits_.maxAudioSeconds}}}}));
  for (const auto& [name, packet] : desk_.behaviourClips()) socket_->sendBinaryMessage(QByteArray::fromStdString(packet));
}

VisitorSession::~VisitorSession() { link_->open = false; }

bool VisitorSession::withinRate() {
  const auto now = std::chrono::steady_clock::now();
  tokens_ = std::min(limits_.burst, tokens_ + limits_.messagesPerSecond * std::chrono::duration<double>(now - lastRefill_).count());
  lastRefill_ = now;
  if (tokens_ >= 1.0) {
    tokens_ -= 1.0;
    return true;
  }
  if (++strikes_ >= limits_.floodStrikes) {
    close(1008, "too many messages");
    return false;
  }
  sendError("rate", QString("too many messages: at most %1 a second").arg(limits_.messagesPerSecond));
  return false;
}

void VisitorSession::sendJson(const QByteArray& message) {
  if (!link_->open) return;
  socket_->sendTextMessage(QString::fromUtf8(message));
}

void VisitorSession::sendError(const QString& code, const QString& message) {
  sendJson(json({{"type", "error"}, {"code", code}, {"message", message}}));
}

void VisitorSession::close(int code, const QString& reason) {
  link_->open = false;
  socket_->close(QWebSocketProtocol::CloseCode(code), reason);
}

void VisitorSession::onText(const QString& message) {
  idle_->start();
  if (!withinRate()) return;
  const QByteArray bytes = message.toUtf8();
  if (bytes.size() > limits_.maxTextBytes)
    return sendError("too-large", QString("a message may hold %1 bytes of text, this one holds %2").arg(limits_.maxTextBytes).arg(bytes.size()));
  QJsonParseError parsed;
  const QJsonDocument document = QJsonDocument::fromJson(bytes, &parsed);
  if (parsed.error != QJsonParseError::NoError)
    return sendError("malformed", QString("not JSON at offset %1: %2").arg(parsed.offset).arg(parsed.errorString()));
  if (!document.isObject()) return sendError("malformed", "a message is a JSON object with a \"type\"");
  const QJsonObject m = document.object();
  const QString type = m.value("type").toString();
  if (type == "hello" || type == "language") {
    const QString language = m.value("language").toString("en");
    if (!conversation_.setLanguage(language.toStdString()))
      return sendError("language", "no recipes in '" + language.left(16) + "'");
    interrupt();
    sendJson(json({{"type", "language"}, {"language", language}}));
    if (type == "hello" || greeted_) {
      greeted_ = true;
      perform(conversation_.arrive());
    }
    return;
  }
  if (type == "say") {
    const QJsonValue text = m.value("text");
    if (!text.isString()) return sendError("malformed", "\"say\" needs a \"text\" string");
    if (text.toString().trimmed().isEmpty()) return sendError("empty", "nothing was said");
    return respond(text.toString());
  }
  if (type == "interrupt") return interrupt();
  if (type == "leave") {
    interrupt();
    perform(conversation_.leave());
    return;
  }
  if (type == "ping") return sendJson(json({{"type", "pong"}}));
  sendError("unknown-type", "unknown message type '" + type.left(32) + "'; expected hello, language, say, interrupt, leave or ping");
}

void VisitorSession::onBinary(const QByteArray& message) {
  idle_->start();
  if (!withinRate()) return;
  if (!voice_) return sendError("no-voice", "voice input is not available on this server; type the question");
  if (conversation_.language() != "en") return sendError("no-voice", "voice input is English only; Mandarin is typed");
  auto wav = decodeWav(message.toStdString());
  if (!wav) return sendError("audio", QString::fromStdString(wav.error().message));
  if (wav->duration() > limits_.maxAudioSeconds)
    return sendError("too-long", QString("a spoken question may last %1 s, this one lasts %2 s").arg(limits_.maxAudioSeconds).arg(wav->duration(), 0, 'f', 1));
  interrupt();
  // Recognised on a worker; the answer follows on this thread.
  auto link = link_;
  QPointer<VisitorSession> self(this);
  auto recording = std::make_shared<speech::Speech>(std::move(wav).value());
  const VoiceInput* voice = voice_;
  workers_.start([self, link, recording, voice] {
    auto heard = voice->recognise(*recording);
    if (!link->open) return;
    QMetaObject::invokeMethod(
        QCoreApplication::instance(), [self, heard] {
          if (!self) return;
          if (!heard) return self->sendError("recognition", QString::fromStdString(heard.error().message));
          const QString text = QString::fromStdString(*heard);
          self->sendJson(json({{"type", "heard"}, {"text", text}}));
          if (text.trimmed().isEmpty()) return self->sendError("recognition", "no words were heard; try again or type the question");
          self->respond(text);
        },
        Qt::QueuedConnection);
  });
}

void VisitorSession::respond(const QString& utterance) {
  interrupt();
  perform(conversation_.respond(utterance.toStdString()));
}

void VisitorSession::interrupt() {
  // Whatever is still being performed is no longer delivered; the page stops its sound itself.
  link_->current = 0;
}

// Workers hand their results to the main thread through the application object, which outlives
// every session: the session itself may be gone by then, and is looked for there, on its own
// thread, through its QPointer.
void VisitorSession::perform(const dialogue::Turn& turn) {
  const std::uint32_t answer = ++answers_;
  link_->current = answer;
  sendJson(json(turnJson(turn, answer)));
  auto link = link_;
  QPointer<VisitorSession> self(this);
  const Desk* desk = &desk_;
  const qint64 backlog = limits_.maxBacklogBytes;
  workers_.start([self, link, desk, turn, answer, backlog] {
    const auto stillWanted = [&] { return link->open && link->current == answer; };
    if (!stillWanted()) return;
    auto performed = desk->perform(turn, answer, [&](std::string packet, const std::string&) {
      if (!stillWanted()) return false;
      QMetaObject::invokeMethod(
          QCoreApplication::instance(),
          [self, link, answer, backlog, bytes = QByteArray::fromStdString(packet)] {
            if (!self || !link->open || link->current != answer) return;
            // A visitor who does not read what is sent is not kept in memory for ever.
            if (self->socket_->bytesToWrite() > backlog) return self->close(1008, "answers are not being read");
            self->socket_->sendBinaryMessage(bytes);
          },
          Qt::QueuedConnection);
      return true;
    });
    QMetaObject::invokeMethod(
        QCoreApplication::instance(),
        [self, link, answer, ok = bool(performed), message = performed ? std::string() : performed.error().message,
         sentences = performed ? performed->sentences : 0, stopped = performed ? performed->stopped : false,
         first = performed ? performed->firstPacketSeconds : 0.0] {
          if (!self || !link->open) return;
          if (!ok) return self->sendError("performance", QString::fromStdString(message));
          self->sendJson(json({{"type", "answer-end"},
                               {"answer", qint64(answer)},
                               {"sentences", qint64(sentences)},
                               {"stopped", stopped || link->current != answer},
                               {"firstPacketMs", first * 1000.0}}));
        },
        Qt::QueuedConnection);
  });
}

}  // namespace avatara::livehelp
