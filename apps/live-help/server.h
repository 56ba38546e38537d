// The live-help service: HTTP for the page, the exported avatar and three.js (served from disk,
// nothing outside its folders), and a WebSocket per visitor at /ws (visitor_session.h). Qt's
// HTTP server and WebSockets from Debian; one event loop on the main thread, answers performed
// on a pool of workers.
#pragma once

#include <QAbstractHttpServer>
#include <QThreadPool>

#include <map>
#include <memory>
#include <vector>

#include "apps/live-help/static_files.h"
#include "apps/live-help/visitor_session.h"

namespace avatara::livehelp {

class Desk;
class VoiceInput;

struct ServerOptions {
  std::vector<Mount> mounts;  // the page, /vendor/three/
  SessionLimits limits;
  int maxVisitors = 500;
  int workers = 0;  // threads performing answers; 0: four per core (at least 8)
  bool verbose = false;
};

class LiveHelpServer final : public QAbstractHttpServer {
  Q_OBJECT
 public:
  LiveHelpServer(const Desk& desk, const VoiceInput* voice, ServerOptions options, QObject* parent = nullptr);
  ~LiveHelpServer() override;

 protected:
  bool handleRequest(const QHttpServerRequest& request, QTcpSocket* socket) override;
  void missingHandler(const QHttpServerRequest& request, QTcpSocket* socket) override;

 private:
  void acceptVisitors();
  const Desk& desk_;
  const VoiceInput* voice_;
  ServerOptions options_;
  QThreadPool workers_;
  std::map<quint64, VisitorSession*> sessions_;
  quint64 nextId_ = 1;
};

}  // namespace avatara::livehelp
