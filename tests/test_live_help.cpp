// The live-help application as visitors meet it: the real server (avatara live-help, the sample
// avatar, the sample recipes, espeak-ng, pocketsphinx) on 127.0.0.1, visited by WebSocket
// clients and by Debian's Chromium through puppeteer-core. Checked: a ten-turn conversation on
// the console; the protocol's answers streaming sentence by sentence; every kind of bad message
// getting its error while the server serves others; oversized messages and floods dropping the
// visitor; a visitor leaving mid-answer; barge-in stopping an answer; path traversal on the
// static files; many visitors at once, each in their own conversation; in the browser, the
// answer in the transcript, the face's morph weights moving while the sound plays and resting
// after, a screenshot of the face, and a spoken question (made with espeak-ng, played through
// Chromium's fake microphone into the page's own recording path) recognised as its intent; and
// the page in Firefox.
#include <QtTest>

#include <QImage>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTcpSocket>
#include <QWebSocket>

#include <filesystem>
#include <fstream>

#include "apps/live-help/static_files.h"
#include "apps/live-help/voice_input.h"
#include "cli_support.h"
#include "plugins/espeak/espeak_engine.h"
#include "test_support.h"

using namespace avatara;

namespace {

// One visitor: every message kept in order, binary packets' headers parsed.
struct Visitor {
  QWebSocket socket;
  QList<QJsonObject> texts;
  QList<QJsonObject> packets;  // headers
  QList<QPair<QString, int>> order;  // ("answer", n), ("packet", answer) as they came
  bool closed = false;
  QElapsedTimer clock;
  QMap<int, qint64> answeredAt, firstPacketAt;

  explicit Visitor(quint16 port) {
    clock.start();
    QObject::connect(&socket, &QWebSocket::textMessageReceived, [this](const QString& m) {
      const QJsonObject o = QJsonDocument::fromJson(m.toUtf8()).object();
      texts.push_back(o);
      if (o["type"] == "answer") {
        order.push_back({"answer", o["answer"].toInt()});
        answeredAt[o["answer"].toInt()] = clock.elapsed();
      }
    });
    QObject::connect(&socket, &QWebSocket::binaryMessageReceived, [this](const QByteArray& b) {
      quint32 n = 0;
      std::memcpy(&n, b.constData(), 4);
      const QJsonObject h = QJsonDocument::fromJson(b.mid(4, int(n))).object();
      packets.push_back(h);
      if (h["type"] == "sentence") {
        order.push_back({"packet", h["answer"].toInt()});
        if (!firstPacketAt.contains(h["answer"].toInt())) firstPacketAt[h["answer"].toInt()] = clock.elapsed();
      }
    });
    QObject::connect(&socket, &QWebSocket::disconnected, [this] { closed = true; });
    socket.open(QUrl(QString("ws://127.0.0.1:%1/ws").arg(port)));
  }
  bool connected(int ms = 10000) { return QTest::qWaitFor([&] { return socket.state() == QAbstractSocket::ConnectedState; }, ms); }
  void send(const QJsonObject& o) { socket.sendTextMessage(QString::fromUtf8(QJsonDocument(o).toJson(QJsonDocument::Compact))); }
  void say(const QString& text) { send({{"type", "say"}, {"text", text}}); }
  // The first text message of `type` after index `from`.
  std::optional<QJsonObject> waitFor(const QString& type, int from = 0, int ms = 30000) {
    std::optional<QJsonObject> found;
    (void)QTest::qWaitFor([&] {
      for (int i = from; i < texts.size(); ++i)
        if (texts[i]["type"] == type) {
          found = texts[i];
          return true;
        }
      return closed;
    }, ms);
    return found;
  }
  std::optional<QJsonObject> answerEnd(int answer, int ms = 60000) {
    std::optional<QJsonObject> found;
    (void)QTest::qWaitFor([&] {
      for (const QJsonObject& t : texts)
        if (t["type"] == "answer-end" && t["answer"].toInt() == answer) found = t;
      return found.has_value() || closed;
    }, ms);
    return found;
  }
  QStringList errorCodes() const {
    QStringList codes;
    for (const QJsonObject& t : texts)
      if (t["type"] == "error") codes << t["code"].toString();
    return codes;
  }
};

// A WAV of the given samples (16-bit mono).
QByteArray wavOf(const std::vector<std::int16_t>& samples, int rate) {
  speech::Speech s;
  s.sampleRate = rate;
  s.samples = samples;
  return QByteArray::fromStdString(speech::wavBytes(s));
}

QByteArray rawGet(quint16 port, const QByteArray& path) {
  QTcpSocket socket;
  socket.connectToHost("127.0.0.1", port);
  if (!socket.waitForConnected(5000)) return {};
  socket.write("GET " + path + " HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n\r\n");
  QByteArray reply;
  while (socket.waitForReadyRead(5000)) reply += socket.readAll();
  return reply.left(reply.indexOf("\r\n"));
}

}  // namespace

class LiveHelpTest : public QObject {
  Q_OBJECT

 private:
  QProcess server_;
  quint16 port_ = 0;
  QTemporaryDir scratch_;

  // A visitor at the page: tests/web/live-help.mjs run on `job` (written to `name` in the
  // scratch folder), under Xvfb for a browser that needs a display; what it saw, or `failure`.
  QJsonObject visit(const QJsonObject& job, const QString& name, bool xvfb, QString& failure) {
    const QString jobFile = scratch_.filePath(name);
    QFile f(jobFile);
    if (!f.open(QIODevice::WriteOnly)) {
      failure = "cannot write " + jobFile;
      return {};
    }
    f.write(QJsonDocument(job).toJson());
    f.close();
    QProcess node;
    node.setWorkingDirectory(QString::fromStdString(test::sourcePath("tests/web")));
    if (xvfb) node.start("xvfb-run", {"-a", "-s", "-screen 0 1280x800x24", "node", "live-help.mjs", jobFile});
    else node.start("node", {"live-help.mjs", jobFile});
    if (!node.waitForFinished(240000)) {
      node.kill();
      failure = "the visit did not end within 4 minutes";
      return {};
    }
    const QByteArray out = node.readAllStandardOutput();
    if (node.exitCode() != 0) failure = QString::fromUtf8(out + node.readAllStandardError());
    return QJsonDocument::fromJson(out).object();
  }

 private slots:
  void initTestCase() {
    QVERIFY(scratch_.isValid());
    server_.setProcessChannelMode(QProcess::SeparateChannels);
    server_.start(AVATARA_BINARY, {"live-help", "--avatar", QString::fromStdString(test::sampleAvatarPath()), "--port", "0"});
    QVERIFY(server_.waitForStarted(10000));
    QByteArray out;
    QVERIFY2(QTest::qWaitFor([&] {
      out += server_.readAllStandardOutput();
      return out.contains("serving http://127.0.0.1:") || server_.state() == QProcess::NotRunning;
    }, 180000), "the server did not start");
    const QRegularExpression served("serving http://127.0.0.1:(\\d+)/");
    const auto m = served.match(QString::fromUtf8(out));
    QVERIFY2(m.hasMatch(), out.constData());
    port_ = quint16(m.captured(1).toUInt());
  }

  void cleanupTestCase() {
    server_.terminate();
    if (!server_.waitForFinished(10000)) server_.kill();
  }

  void staticFilesStayInsideTheirFolders() {
    const std::filesystem::path root = scratch_.path().toStdString() + "/web";
    std::filesystem::create_directories(root / "sub");
    std::ofstream(root / "index.html") << "<!doctype html>";
    std::ofstream(root / "sub" / "a.js") << "1";
    std::filesystem::create_symlink("/etc/passwd", root / "out.txt");
    const std::vector<livehelp::Mount> mounts{{"/", root}};
    QVERIFY(livehelp::resolveStatic(mounts, "/") == std::filesystem::canonical(root / "index.html"));
    QVERIFY(livehelp::resolveStatic(mounts, "/sub/a.js?v=1") == std::filesystem::canonical(root / "sub" / "a.js"));
    QVERIFY(livehelp::resolveStatic(mounts, "/sub/%61.js"));
    for (const char* evil : {"/../../etc/passwd", "/%2e%2e/%2e%2e/etc/passwd", "/..%2f..%2fetc%2fpasswd", "/%252e%252e/etc/passwd",
                             "/sub/../../etc/passwd", "/.%2e/etc/passwd", "/%5c..%5c..%5cetc%5cpasswd", "/index.html%00.js",
                             "/out.txt", "/sub/./a.js", "/%", "/%zz", "", "etc/passwd", "//etc/passwd", "/sub/"})
      QVERIFY2(!livehelp::resolveStatic(mounts, evil), evil);
    QCOMPARE(QString::fromStdString(livehelp::contentType("x.mjs")), QString("text/javascript; charset=utf-8"));
  }

  void wavFilesAreReadOrRefused() {
    std::vector<std::int16_t> tone(4800);
    for (std::size_t i = 0; i < tone.size(); ++i) tone[i] = std::int16_t(10000 * std::sin(double(i) * 0.1));
    auto read = livehelp::decodeWav(wavOf(tone, 48000).toStdString());
    QVERIFY(read);
    QCOMPARE(read->sampleRate, 48000);
    QCOMPARE(read->samples.size(), tone.size());
    QVERIFY(std::abs(read->samples[100] - tone[100]) <= 1);
    for (const auto& [bytes, expected] : std::vector<std::pair<std::string, std::string>>{
             {"", "not a WAV"}, {std::string("RIFF\x10\0\0\0WAVE", 12), "no 'fmt '"}, {"hello world, not audio", "not a WAV"}}) {
      auto refused = livehelp::decodeWav(bytes);
      QVERIFY(!refused);
      QVERIFY2(refused.error().message.find(expected) != std::string::npos, refused.error().message.c_str());
    }
    std::string noData = wavOf(tone, 16000).toStdString().substr(0, 36);
    QVERIFY(!livehelp::decodeWav(noData));
  }

  // Ten turns through the console: greeting, hours and a follow-up, the renewal recipe with its
  // card number, the toilets, a question nobody wrote a pattern for, thanks and goodbye.
  void aTenTurnConversationOnTheConsole() {
    QProcess console;
    console.start(AVATARA_BINARY, {"live-help", "--console", "--json"});
    QVERIFY(console.waitForStarted());
    console.write("Hello there\nWhen are you open?\nAnd on Sunday?\nI'd like to renew my books\nyes I have it\n"
                  "2 9 3 8 4 4 1 0\nWhere are the toilets?\nCan you juggle?\nThanks a lot\nGoodbye\n");
    console.closeWriteChannel();
    QVERIFY(console.waitForFinished(30000));
    QCOMPARE(console.exitCode(), 0);
    QStringList intents;
    QList<QJsonObject> turns;
    for (const QByteArray& line : console.readAllStandardOutput().split('\n')) {
      if (line.isEmpty()) continue;
      QJsonParseError e;
      const QJsonObject o = QJsonDocument::fromJson(line, &e).object();
      QVERIFY2(e.error == QJsonParseError::NoError, line.constData());
      intents << o["intent"].toString();
      turns << o;
    }
    QCOMPARE(intents, QStringList({"arrive", "greeting", "hours", "hours", "renew/ask-card", "renew/ask-number", "renew/done",
                                   "toilets", "fallback", "thanks", "bye"}));
    QCOMPARE(turns[3]["slots"].toObject()["day"].toString(), QString("sunday"));
    QVERIFY(turns[6]["text"].toString().contains("2 9 3 8 4 4 1 0"));
    QVERIFY(turns.last()["ends"].toBool());
    // A typed slash command switches the language; Chinese in, Chinese out.
    QProcess zh;
    zh.start(AVATARA_BINARY, {"live-help", "--console"});
    QVERIFY(zh.waitForStarted());
    zh.write("/lang zh\n洗手间在哪儿？\n");
    zh.closeWriteChannel();
    QVERIFY(zh.waitForFinished(30000));
    QVERIFY(QString::fromUtf8(zh.readAllStandardOutput()).contains("洗手间在一楼电梯后面"));
  }

  void answersStreamSentenceBySentence() {
    Visitor v(port_);
    QVERIFY(v.connected());
    QVERIFY(v.waitFor("welcome"));
    // The three behaviour clips come before anything is asked.
    QVERIFY(QTest::qWaitFor([&] { return v.packets.size() >= 3; }, 10000));
    QSet<QString> clips;
    for (const QJsonObject& p : v.packets) clips << p["behaviour"].toString();
    QCOMPARE(clips, QSet<QString>({"idle", "listening", "thinking"}));
    v.send({{"type", "hello"}, {"language", "en"}});
    auto greeting = v.waitFor("answer");
    QVERIFY(greeting);
    QCOMPARE((*greeting)["intent"].toString(), QString("arrive"));
    auto end = v.answerEnd((*greeting)["answer"].toInt());
    QVERIFY(end);
    QCOMPARE((*end)["sentences"].toInt(), 2);  // the greeting's two sentences, each its own packet
    int sentences = 0;
    for (const QJsonObject& p : v.packets)
      if (p["type"] == "sentence") {
        ++sentences;
        QVERIFY(p["audioBytes"].toInt() > 10000);
        QVERIFY(p["frames"].toInt() > 10);
        QVERIFY(!p["targets"].toArray().isEmpty());  // the face moves
        QVERIFY(p["joints"].toArray().contains("Head"));  // and the head
      }
    QCOMPARE(sentences, 2);
    // Mandarin, in characters.
    const int before = int(v.texts.size());
    v.send({{"type", "language"}, {"language", "zh"}});
    v.say("星期天几点开门？");
    std::optional<QJsonObject> answer;
    QVERIFY(QTest::qWaitFor([&] {
      for (int i = before; i < v.texts.size(); ++i)
        if (v.texts[i]["type"] == "answer" && v.texts[i]["intent"] == "hours") answer = v.texts[i];
      return answer.has_value();
    }, 30000));
    QVERIFY((*answer)["text"].toString().contains("星期天我们中午十二点开门"));
    QVERIFY(v.answerEnd((*answer)["answer"].toInt()));
  }

  void badMessagesGetTheirErrorsAndTheServerServesOn() {
    Visitor v(port_);
    QVERIFY(v.connected());
    QVERIFY(v.waitFor("welcome"));
    v.socket.sendTextMessage("{not json");
    v.socket.sendTextMessage("[1, 2, 3]");
    v.send({{"type", "dance"}});
    v.send({{"type", "say"}});
    v.send({{"type", "say"}, {"text", "   "}});
    v.send({{"type", "language"}, {"language", "fr"}});
    v.send({{"type", "say"}, {"text", QString(70000, 'a')}});
    v.socket.sendBinaryMessage("this is not a wav file");
    v.socket.sendBinaryMessage(wavOf(std::vector<std::int16_t>(16000 * 12, 0), 16000));  // 12 s
    QVERIFY(QTest::qWaitFor([&] { return v.errorCodes().size() >= 9; }, 10000));
    QCOMPARE(v.errorCodes(), QStringList({"malformed", "malformed", "unknown-type", "malformed", "empty", "language", "too-large", "audio", "too-long"}));
    for (const QJsonObject& t : v.texts)
      if (t["type"] == "error") QVERIFY2(!t["message"].toString().isEmpty(), "an error says what was wrong");
    QVERIFY(!v.closed);
    // Still served.
    v.say("Where are the toilets?");
    auto answer = v.waitFor("answer");
    QVERIFY(answer);
    QCOMPARE((*answer)["intent"].toString(), QString("toilets"));
  }

  void oversizedMessagesAndFloodsDropTheVisitor() {
    Visitor big(port_);
    QVERIFY(big.connected());
    QVERIFY(big.waitFor("welcome"));
    big.socket.sendBinaryMessage(QByteArray(3 * 1024 * 1024, 'x'));
    QVERIFY2(QTest::qWaitFor([&] { return big.closed; }, 10000), "a 3 MB message must drop the visitor");

    Visitor flood(port_);
    QVERIFY(flood.connected());
    QVERIFY(flood.waitFor("welcome"));
    for (int i = 0; i < 300 && !flood.closed; ++i) {
      flood.send({{"type", "ping"}});
      QTest::qWait(1);
    }
    QVERIFY2(QTest::qWaitFor([&] { return flood.closed; }, 10000), "a flood must drop the visitor");
    QVERIFY(flood.errorCodes().contains("rate"));

    // Others are served meanwhile.
    Visitor calm(port_);
    QVERIFY(calm.connected());
    calm.say("Is there a fine for late books?");
    auto answer = calm.waitFor("answer");
    QVERIFY(answer);
    QCOMPARE((*answer)["intent"].toString(), QString("fines"));
  }

  void aVisitorWhoLeavesMidAnswerHurtsNoOne() {
    for (int round = 0; round < 5; ++round) {
      auto leaving = std::make_unique<Visitor>(port_);
      QVERIFY(leaving->connected());
      leaving->say("What can you help me with?");
      QVERIFY(QTest::qWaitFor([&] { return !leaving->firstPacketAt.isEmpty(); }, 30000));
      leaving->socket.abort();
    }
    Visitor next(port_);
    QVERIFY(next.connected());
    next.say("What can you help me with?");
    auto answer = next.waitFor("answer");
    QVERIFY(answer);
    QVERIFY(next.answerEnd((*answer)["answer"].toInt()));
    // The sessions of those who left are gone.
    QVERIFY(QTest::qWaitFor([&] { return rawGet(port_, "/health").startsWith("HTTP/1.1 200"); }, 5000));
  }

  // A question during an answer: the new answer comes at once and nothing more of the old one.
  void aNewQuestionStopsTheAnswerBeingSpoken() {
    Visitor v(port_);
    QVERIFY(v.connected());
    v.say("What can you do?");  // two long sentences
    auto first = v.waitFor("answer");
    QVERIFY(first);
    const int old = (*first)["answer"].toInt();
    QVERIFY(QTest::qWaitFor([&] { return v.firstPacketAt.contains(old); }, 30000));
    const qint64 asked = v.clock.elapsed();
    v.say("Where are the toilets?");
    QVERIFY(QTest::qWaitFor([&] { return v.answeredAt.size() >= 2; }, 10000));
    const int now = v.answeredAt.lastKey();
    QVERIFY(now > old);
    const qint64 latency = v.answeredAt[now] - asked;
    QVERIFY2(latency < 200, qPrintable(QString("the new answer began %1 ms after the question").arg(latency)));
    QVERIFY(v.answerEnd(now));
    // After the new answer began, no packet of the old one.
    bool after = false;
    for (const auto& [kind, answer] : v.order) {
      if (kind == "answer" && answer == now) after = true;
      else if (after && kind == "packet") QCOMPARE(answer, now);
    }
  }

  void pathTraversalIsRefusedOverHttp() {
    QVERIFY(rawGet(port_, "/").startsWith("HTTP/1.1 200"));
    QVERIFY(rawGet(port_, "/live-help.mjs").startsWith("HTTP/1.1 200"));
    QVERIFY(rawGet(port_, "/vendor/three/build/three.module.js").startsWith("HTTP/1.1 200"));
    for (const char* evil : {"/../../etc/passwd", "/%2e%2e/%2e%2e/etc/passwd", "/..%2f..%2f..%2fetc%2fpasswd", "/%252e%252e/etc/passwd",
                             "/vendor/three/../../../../../etc/passwd", "/vendor/three/%2e%2e/%2e%2e/%2e%2e/%2e%2e/etc/passwd",
                             "/..\\..\\etc\\passwd", "/index.html%00"}) {
      const QByteArray status = rawGet(port_, evil);
      QVERIFY2(status.startsWith("HTTP/1.1 404") || status.startsWith("HTTP/1.1 400"), qPrintable(QString(evil) + " → " + status));
    }
    // Only GET and HEAD.
    QTcpSocket post;
    post.connectToHost("127.0.0.1", port_);
    QVERIFY(post.waitForConnected());
    post.write("POST / HTTP/1.1\r\nHost: x\r\nContent-Length: 0\r\nConnection: close\r\n\r\n");
    QByteArray reply;
    while (post.waitForReadyRead(5000)) reply += post.readAll();
    QVERIFY2(reply.startsWith("HTTP/1.1 405"), reply.left(40).constData());
  }

  // Twenty visitors at once, in two languages, each answered on their own question.
  void manyVisitorsAtOnceAreEachAnswered() {
    const QList<QPair<QString, QString>> questions = {{"en", "When are you open on Sunday?"}, {"zh", "洗手间在哪儿？"},
                                                      {"en", "Can I print here?"},            {"zh", "我想办借书证"},
                                                      {"en", "Where are the toilets?"}};
    const QStringList intents = {"hours", "toilets", "printing", "join", "toilets"};
    std::vector<std::unique_ptr<Visitor>> visitors;
    for (int i = 0; i < 20; ++i) visitors.push_back(std::make_unique<Visitor>(port_));
    for (auto& v : visitors) QVERIFY(v->connected());
    for (int i = 0; i < 20; ++i) {
      const auto& [language, question] = questions[i % questions.size()];
      visitors[std::size_t(i)]->send({{"type", "language"}, {"language", language}});
      visitors[std::size_t(i)]->say(question);
    }
    for (int i = 0; i < 20; ++i) {
      Visitor& v = *visitors[std::size_t(i)];
      std::optional<QJsonObject> answer;
      QVERIFY(QTest::qWaitFor([&] {
        for (const QJsonObject& t : v.texts)
          if (t["type"] == "answer" && t["intent"] != "arrive") answer = t;
        return answer.has_value() || v.closed;
      }, 60000));
      QCOMPARE((*answer)["intent"].toString(), intents[i % intents.size()]);
      QVERIFY(v.answerEnd((*answer)["answer"].toInt(), 120000));
      QVERIFY(!v.closed);
    }
  }

  // The page in Chromium: typed and spoken questions, the face while it speaks, a screenshot.
  void aVisitorTalksWithTheAvatarInTheBrowser() {
    // The spoken question, made with espeak-ng's US voice and a second of silence after it (the
    // fake microphone loops its file), at 48 kHz as a browser records.
    auto engine = plugins::EspeakEngine::create();
    QVERIFY(engine);
    speech::SpeechRequest request;
    request.text = "What is the wifi password?";
    request.language = "en-us";
    auto spoken = (*engine)->synthesize(request, {});
    QVERIFY(spoken);
    spoken->samples.insert(spoken->samples.begin(), std::size_t(spoken->sampleRate) / 4, 0);
    spoken->samples.insert(spoken->samples.end(), std::size_t(spoken->sampleRate), 0);
    const QString microphone = scratch_.filePath("question.wav");
    QVERIFY(speech::writeWav(*spoken, microphone.toStdString()));
    const double seconds = spoken->duration() - 0.3;

    const QString screenshot = scratch_.filePath("live-help.png");
    const QJsonObject job{{"url", QString("http://127.0.0.1:%1/").arg(port_)},
                          {"microphone", microphone},
                          {"screenshot", screenshot},
                          {"questions", QJsonArray{QJsonObject{{"type", "Where are the toilets?"}},
                                                   QJsonObject{{"speak", seconds}}}}};
    QString failure;
    const QJsonObject seen = visit(job, "job.json", false, failure);
    QVERIFY2(failure.isEmpty(), qPrintable(failure));
    QVERIFY2(seen["pageErrors"].toArray().isEmpty(), QJsonDocument(seen["pageErrors"].toArray()).toJson().constData());
    QVERIFY(seen["greeting"].toObject()["text"].toString().startsWith("Hello, and welcome"));

    const QJsonArray turns = seen["turns"].toArray();
    QCOMPARE(turns.size(), 2);
    const QJsonObject typed = turns[0].toObject();
    QCOMPARE(typed["intent"].toString(), QString("toilets"));
    const QJsonArray lines = typed["lines"].toArray();
    QVERIFY(lines.size() >= 2);
    QVERIFY(lines[1].toObject()["text"].toString().contains("ground floor"));
    // The face moves while the sound plays — the jaw opens — and comes back to rest after.
    QVERIFY(typed["spoke"].toBool());
    QVERIFY2(typed["weightsWhileSpeaking"].toDouble() > 0.5, qPrintable(QString::number(typed["weightsWhileSpeaking"].toDouble())));
    QVERIFY2(typed["mouthMax"].toDouble() > 0.1, qPrintable(QString::number(typed["mouthMax"].toDouble())));
    QVERIFY2(typed["weightsAfter"].toDouble() < 0.25 * typed["weightsWhileSpeaking"].toDouble(),
             qPrintable(QString::number(typed["weightsAfter"].toDouble())));
    QCOMPARE(typed["stateAfter"].toString(), QString("idle"));

    const QJsonObject voice = turns[1].toObject();
    QCOMPARE(voice["intent"].toString(), QString("wifi"));

    // The screenshot: the face on the stage, the transcript beside it.
    QImage image(screenshot);
    QVERIFY(!image.isNull());
    // Where the page says the face is: skin, warm and bright — not the stage's grey-blue, not
    // the shirt.
    const QJsonObject face = seen["face"].toObject();
    QVERIFY(face.contains("x"));
    const QColor skin = image.pixelColor(int(face["x"].toDouble()), int(face["y"].toDouble()));
    QVERIFY2(skin.red() > skin.blue() + 30 && skin.red() > 120, qPrintable(skin.name()));
    // And the transcript beside it is the page's light panel.
    const QColor panel = image.pixelColor(image.width() - 4, 4);
    QVERIFY2(panel.lightness() > 200, qPrintable(panel.name()));
  }

  // The same page in Firefox (Debian's firefox-esr over WebDriver BiDi, in Xvfb for its WebGL):
  // the answer in the transcript, the face moving while it speaks and resting after. This
  // machine has no sound card, so Firefox's audio does not run and the page speaks silently on
  // its own clock — the path a visitor without sound takes.
  void thePageWorksInFirefox() {
    const QJsonObject job{{"url", QString("http://127.0.0.1:%1/").arg(port_)},
                          {"browser", "firefox"},
                          {"questions", QJsonArray{QJsonObject{{"type", "How many books can I borrow?"}}}}};
    QString failure;
    const QJsonObject seen = visit(job, "firefox.json", true, failure);
    QVERIFY2(failure.isEmpty(), qPrintable(failure));
    QVERIFY2(seen["pageErrors"].toArray().isEmpty(), QJsonDocument(seen["pageErrors"].toArray()).toJson().constData());
    const QJsonObject turn = seen["turns"].toArray()[0].toObject();
    QCOMPARE(turn["intent"].toString(), QString("borrow"));
    QVERIFY(turn["lines"].toArray().last().toObject()["text"].toString().contains("twenty items"));
    QVERIFY(turn["spoke"].toBool());
    QVERIFY(turn["mouthMax"].toDouble() > 0.1);
    QVERIFY(turn["weightsAfter"].toDouble() < 0.25 * turn["weightsWhileSpeaking"].toDouble());
  }
};

QTEST_GUILESS_MAIN(LiveHelpTest)
#include "test_live_help.moc"
