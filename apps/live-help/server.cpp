#include "apps/live-help/server.h"

#include <QFile>
#include <QHttpServerRequest>
#include <QHttpServerResponder>
#include <QTcpSocket>
#include <QWebSocket>

#include <iostream>

#include "apps/live-help/desk.h"

namespace avatara::livehelp {

LiveHelpServer::LiveHelpServer(const Desk& desk, const VoiceInput* voice, ServerOptions options, QObject* parent)
    : QAbstractHttpServer(parent), desk_(desk), voice_(voice), options_(std::move(options)) {
  // An answer's worker mostly waits for the pipeline's stages, so several per core keep the
  // pipeline fed: the sampling of one sentence overlaps the synthesis of others.
  workers_.setMaxThreadCount(options_.workers > 0 ? options_.workers : std::max(8, 4 * QThread::idealThreadCount()));
  connect(this, &QAbstractHttpServer::newWebSocketConnection, this, &LiveHelpServer::acceptVisitors);
}

LiveHelpServer::~LiveHelpServer() {
  for (auto& [id, session] : sessions_) session->disconnect(this);
  workers_.waitForDone();
}

void LiveHelpServer::acceptVisitors() {
  while (hasPendingWebSocketConnections()) {
    std::unique_ptr<QWebSocket> socket = nextPendingWebSocketConnection();
    if (!socket) continue;
    // Qt upgrades any path; only /ws speaks the protocol.
    if (socket->requestUrl().path() != "/ws") {
      socket->close(QWebSocketProtocol::CloseCodeProtocolError, "the live-help socket is /ws");
      socket.release()->deleteLater();
      continue;
    }
    if (int(sessions_.size()) >= options_.maxVisitors) {
      // 4001, an application's own code: browsers pass it and the reason to the page.
      socket->close(QWebSocketProtocol::CloseCode(4001), "the desk is full; try again in a minute");
      socket.release()->deleteLater();
      continue;
    }
    const quint64 id = nextId_++;
    auto* session = new VisitorSession(std::move(socket), desk_, voice_, workers_, options_.limits, id, this);
    sessions_[id] = session;
    if (options_.verbose) std::cerr << "live-help: visitor " << id << " arrived (" << sessions_.size() << " now)\n";
    connect(session, &VisitorSession::finished, this, [this](quint64 gone) {
      auto found = sessions_.find(gone);
      if (found == sessions_.end()) return;
      found->second->deleteLater();
      sessions_.erase(found);
      if (options_.verbose) std::cerr << "live-help: visitor " << gone << " left (" << sessions_.size() << " now)\n";
    });
  }
}

bool LiveHelpServer::handleRequest(const QHttpServerRequest& request, QTcpSocket* socket) {
  // Qt 6.4 upgrades a WebSocket request only when the handler takes it and writes nothing:
  // the socket is then handed to its WebSocket server (and on to acceptVisitors).
  const QByteArray path = request.url().path(QUrl::FullyEncoded).toUtf8();
  if (request.value("upgrade").compare("websocket", Qt::CaseInsensitive) == 0) return path == "/ws";
  QHttpServerResponder responder = makeResponder(request, socket);
  if (request.method() != QHttpServerRequest::Method::Get && request.method() != QHttpServerRequest::Method::Head) {
    responder.write("only GET and HEAD are served\n", "text/plain", QHttpServerResponder::StatusCode::MethodNotAllowed);
    return true;
  }
  if (path == "/avatar.glb") {
    responder.write(QByteArray::fromStdString(desk_.glb()), "model/gltf-binary");
    return true;
  }
  if (path == "/health") {
    responder.write(QByteArray("{\"visitors\": ") + QByteArray::number(qulonglong(sessions_.size())) + "}\n", "application/json");
    return true;
  }
  const auto file = resolveStatic(options_.mounts, std::string_view(path.constData(), std::size_t(path.size())));
  if (!file) {
    responder.write("not found\n", "text/plain", QHttpServerResponder::StatusCode::NotFound);
    return true;
  }
  QFile content(QString::fromStdString(file->string()));
  if (!content.open(QIODevice::ReadOnly)) {
    responder.write("not found\n", "text/plain", QHttpServerResponder::StatusCode::NotFound);
    return true;
  }
  responder.write(content.readAll(), QByteArray::fromStdString(contentType(*file)));
  return true;
}

void LiveHelpServer::missingHandler(const QHttpServerRequest&, QTcpSocket* socket) {
  Q_UNUSED(socket);
}

}  // namespace avatara::livehelp
