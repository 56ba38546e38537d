// The live-help service's figures:
//   BM_LiveHelpFirstAudio    question → the first sentence's packet (sound and motion) for a
//                            20-word answer, in the server's desk (budget 300 ms)
//   BM_VoiceQuestion         a spoken question recognised (pocketsphinx, the recipes' model):
//                            its real-time factor, and how many of twelve espeak-ng questions
//                            get their intent
//   BM_LiveHelpLoad          the real server, 50 visitors on loopback asking for 60 s, each
//                            listening to the answer (and, as a stress test, not): p50/p99 time
//                            to first audio and to the full answer, the server's CPU and peak
//                            memory, failed sessions
// The sample avatar gestures from a motion database of the sample's authored gestures.
#include <benchmark/benchmark.h>

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QRegularExpression>
#include <QTimer>
#include <QWebSocket>

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "apps/live-help/desk.h"
#include "apps/live-help/voice_input.h"
#include "dialogue/conversation.h"
#include "plugins/espeak/espeak_engine.h"

using namespace avatara;

namespace {

// The sample's gestures as a motion database, made once with the avatara command (as the demo
// makes it, without the long captures): the answers gesture as they do in the service.
struct GestureDatabase {
  std::string path;
  GestureDatabase() {
    path = (std::filesystem::temp_directory_path() / ("avatara-live-help-bench-" + std::to_string(::getpid()) + ".db")).string();
    const std::string avatara = AVATARA_BINARY, avatar = std::string(AVATARA_SOURCE_DIR) + "/samples/avatars/makehuman/avatar.xml";
    const std::string commands = "'" + avatara + "' db init '" + path + "' --avatar '" + avatar + "' >/dev/null && '" + avatara +
                                 "' db import '" + path + "' '" + AVATARA_SOURCE_DIR + "'/samples/motions/*.xml >/dev/null && '" + avatara +
                                 "' db build-graph '" + path + "' >/dev/null";
    if (std::system(commands.c_str()) != 0) {
      std::fprintf(stderr, "could not make the gesture database\n");
      std::exit(1);
    }
  }
  ~GestureDatabase() {
    std::error_code ignored;
    for (const char* tail : {"", "-wal", "-shm"}) std::filesystem::remove(path + tail, ignored);
  }
};

const std::string& gestureDatabase() {
  static const GestureDatabase database;
  return database.path;
}

const livehelp::Desk& desk() {
  static const std::unique_ptr<livehelp::Desk> made = [] {
    livehelp::DeskOptions options;
    options.avatar = std::string(AVATARA_SOURCE_DIR) + "/samples/avatars/makehuman/avatar.xml";
    options.motionDatabase = gestureDatabase();
    options.recipes = std::string(AVATARA_SOURCE_DIR) + "/samples/dialogue/library";
    auto d = livehelp::Desk::open(options);
    if (!d) {
      std::fprintf(stderr, "%s\n", d.error().message.c_str());
      std::exit(1);
    }
    return std::move(d).value();
  }();
  return *made;
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, std::size_t(p * double(v.size() - 1) + 0.5))];
}

void BM_LiveHelpFirstAudio(benchmark::State& state) {
  // Twenty words in two sentences, with a gesture and an expression, as an answer of the desk.
  dialogue::Turn turn;
  turn.intent = "bench";
  turn.language = "en";
  turn.script = "<script version=\"1\" lang=\"en\"><sentence><gesture function=\"offer\"/>You can borrow up to twenty items "
                "at a time.</sentence><sentence>Books are lent for <expression name=\"smile\">three weeks</expression>, "
                "films for one.</sentence></script>";
  std::vector<double> first, full;
  std::uint32_t answer = 0;
  for (auto _ : state) {
    const auto started = std::chrono::steady_clock::now();
    auto performed = desk().perform(turn, ++answer, [](std::string, const std::string&) { return true; });
    const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    if (!performed) {
      state.SkipWithError(performed.error().message.c_str());
      return;
    }
    first.push_back(performed->firstPacketSeconds * 1000.0);
    full.push_back(total * 1000.0);
  }
  state.counters["first_audio_ms_p50"] = percentile(first, 0.5);
  state.counters["first_audio_ms_max"] = *std::max_element(first.begin(), first.end());
  state.counters["full_answer_ms_p50"] = percentile(full, 0.5);
  state.counters["budget_ms"] = 300;
}
BENCHMARK(BM_LiveHelpFirstAudio)->Unit(benchmark::kMillisecond)->Iterations(20)->UseRealTime();

void BM_VoiceQuestion(benchmark::State& state) {
  const dialogue::RecipeSet& english = *desk().recipes().language("en");
  auto voice = livehelp::VoiceInput::create(english);
  if (!voice) {
    state.SkipWithError(voice.error().message.c_str());
    return;
  }
  auto engine = plugins::EspeakEngine::create();
  const std::vector<std::pair<std::string, std::string>> questions = {
      {"When are you open on Sunday?", "hours"},      {"Where are the toilets?", "toilets"},
      {"How do I get a library card?", "join"},       {"I would like to renew my books", "renew/ask-card"},
      {"Is there a fine for late books?", "fines"},   {"What is the wifi password?", "wifi"},
      {"Can I print something here?", "printing"},    {"Where can I find the newspapers?", "find-section"},
      {"Thank you, goodbye", "bye"},                  {"Do you have e-books?", "ebooks"},
      {"Which bus goes to the library?", "transport"}, {"Can I use a computer?", "computers"}};
  std::vector<speech::Speech> recordings;
  double seconds = 0;
  for (const auto& [q, intent] : questions) {
    auto s = (*engine)->synthesize({q, "en-us", false}, {});
    if (!s) {
      state.SkipWithError(s.error().message.c_str());
      return;
    }
    seconds += s->duration();
    recordings.push_back(std::move(s).value());
  }
  int right = 0;
  double spent = 0;
  for (auto _ : state) {
    right = 0;
    const auto started = std::chrono::steady_clock::now();
    for (std::size_t i = 0; i < recordings.size(); ++i) {
      auto heard = (*voice)->recognise(recordings[i]);
      dialogue::Conversation c(desk().recipes(), "en");
      if (heard && c.respond(*heard).intent == questions[i].second) ++right;
    }
    spent += std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  }
  state.counters["real_time_factor"] = spent / (seconds * double(state.iterations()));
  state.counters["intents_right"] = right;
  state.counters["questions"] = double(questions.size());
}
BENCHMARK(BM_VoiceQuestion)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();

// ---- the load test --------------------------------------------------------------------------

struct LoadVisitor {
  QWebSocket socket;
  QElapsedTimer asked;
  int answer = 0, question = 0;
  bool waiting = false, failed = false, gotAudio = false;
  double heard = 0;  // seconds of the answer's sound
};

// The server's CPU seconds and peak resident memory, from /proc.
std::pair<double, double> serverUsage(qint64 pid) {
  double cpu = 0, peakMb = 0;
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string all((std::istreambuf_iterator<char>(stat)), {});
  const std::size_t close = all.rfind(')');
  if (close != std::string::npos) {
    std::istringstream fields(all.substr(close + 2));
    std::string f;
    std::vector<std::string> v;
    while (fields >> f) v.push_back(f);
    if (v.size() > 13) cpu = (std::stod(v[11]) + std::stod(v[12])) / double(sysconf(_SC_CLK_TCK));
  }
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  for (std::string line; std::getline(status, line);)
    if (line.rfind("VmHWM:", 0) == 0) peakMb = std::stod(line.substr(6)) / 1024.0;
  return {cpu, peakMb};
}

// range(2): 1 — a visitor listens to the whole answer and takes two seconds before asking
// again; 0 — asks again one second after the answer has arrived (a stress test, far above
// what people do).
void BM_LiveHelpLoad(benchmark::State& state) {
  const int visitors = int(state.range(0));
  const int seconds = int(state.range(1));
  const bool listens = state.range(2) != 0;
  int argc = 1;
  char name[] = "bench";
  char* argv[] = {name, nullptr};
  static QCoreApplication* app = new QCoreApplication(argc, argv);
  (void)app;
  for (auto _ : state) {
    QProcess server;
    server.start(AVATARA_LIVE_HELP_BINARY, {"--avatar", QString(AVATARA_SOURCE_DIR) + "/samples/avatars/makehuman/avatar.xml",
                                            "--motion-db", QString::fromStdString(gestureDatabase()), "--port", "0", "--no-voice",
                                            "--max-visitors", QString::number(visitors + 10)});
    QByteArray out;
    QElapsedTimer waited;
    waited.start();
    while (!out.contains("serving http://") && waited.elapsed() < 180000 && server.state() != QProcess::NotRunning) {
      server.waitForReadyRead(500);
      out += server.readAllStandardOutput();
    }
    const auto m = QRegularExpression("127.0.0.1:(\\d+)/").match(QString::fromUtf8(out));
    if (!m.hasMatch()) {
      state.SkipWithError("the server did not start");
      return;
    }
    const QUrl url(QString("ws://127.0.0.1:%1/ws").arg(m.captured(1)));
    const auto [cpuBefore, _mb] = serverUsage(server.processId());
    const QStringList questions = {"When are you open on Sunday?", "Where are the toilets?", "How many books can I borrow?",
                                   "Is there a fine for late books?", "Can I print here?", "What is the wifi password?",
                                   "Do you have e-books?", "Where can I find the newspapers?"};
    std::vector<double> firstAudio, fullAnswer;
    std::vector<std::unique_ptr<LoadVisitor>> crowd;
    int answers = 0;
    QElapsedTimer run;
    run.start();
    for (int i = 0; i < visitors; ++i) {
      auto v = std::make_unique<LoadVisitor>();
      LoadVisitor* p = v.get();
      p->question = i;
      const auto ask = [p, &questions] {
        p->socket.sendTextMessage(QString("{\"type\":\"say\",\"text\":\"%1\"}").arg(questions[p->question++ % questions.size()]));
        p->asked.start();
        p->waiting = true;
        p->gotAudio = false;
        p->heard = 0;
      };
      QObject::connect(&p->socket, &QWebSocket::connected, [ask] { ask(); });
      QObject::connect(&p->socket, &QWebSocket::binaryMessageReceived, [p, &firstAudio](const QByteArray& b) {
        if (!p->waiting || b.size() < 8) return;
        quint32 n = 0;
        std::memcpy(&n, b.constData(), 4);
        const QJsonObject header = QJsonDocument::fromJson(b.mid(4, int(n))).object();
        if (header["type"] != "sentence") return;
        p->heard += header["duration"].toDouble();
        if (p->gotAudio) return;
        p->gotAudio = true;
        firstAudio.push_back(double(p->asked.nsecsElapsed()) / 1e6);
      });
      QObject::connect(&p->socket, &QWebSocket::textMessageReceived, [p, &fullAnswer, &answers, &run, seconds, ask, listens](const QString& t) {
        const QJsonObject o = QJsonDocument::fromJson(t.toUtf8()).object();
        if (o["type"] == "error") p->failed = true;
        if (o["type"] != "answer-end" || !p->waiting) return;
        fullAnswer.push_back(double(p->asked.nsecsElapsed()) / 1e6);
        ++answers;
        p->waiting = false;
        const int pause = listens ? int(1000.0 * p->heard) + 2000 : 1000;
        if (run.elapsed() < seconds * 1000) QTimer::singleShot(pause, &p->socket, ask);
      });
      QObject::connect(&p->socket, &QWebSocket::disconnected, [p, &run, seconds] {
        if (run.elapsed() < seconds * 1000) p->failed = true;
      });
      // Visitors arrive over the first five seconds, not all in one instant.
      QTimer::singleShot(i * 5000 / visitors, &p->socket, [p, url] { p->socket.open(url); });
      crowd.push_back(std::move(v));
    }
    // The event loop runs the visitors for `seconds`, then waits for their last answers.
    while (run.elapsed() < seconds * 1000 + 30000) {
      QCoreApplication::processEvents(QEventLoop::AllEvents, 50);
      if (run.elapsed() > seconds * 1000 &&
          std::none_of(crowd.begin(), crowd.end(), [](const auto& v) { return v->waiting; }))
        break;
    }
    const auto [cpuAfter, peakMb] = serverUsage(server.processId());
    const int failed = int(std::count_if(crowd.begin(), crowd.end(), [](const auto& v) { return v->failed || v->waiting; }));
    crowd.clear();
    server.terminate();
    server.waitForFinished(10000);
    state.counters["visitors"] = visitors;
    state.counters["answers_per_s"] = double(answers) / (double(run.elapsed()) / 1000.0);
    state.counters["answers"] = answers;
    state.counters["first_audio_ms_p50"] = percentile(firstAudio, 0.5);
    state.counters["first_audio_ms_p99"] = percentile(firstAudio, 0.99);
    state.counters["full_answer_ms_p50"] = percentile(fullAnswer, 0.5);
    state.counters["full_answer_ms_p99"] = percentile(fullAnswer, 0.99);
    state.counters["server_cpu_share"] = (cpuAfter - cpuBefore) / (double(run.elapsed()) / 1000.0);
    state.counters["server_peak_mb"] = peakMb;
    state.counters["failed_sessions"] = failed;
  }
}
BENCHMARK(BM_LiveHelpLoad)->ArgNames({"visitors", "seconds", "listening"})->Args({50, 60, 1})->Args({50, 60, 0})
    ->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

}  // namespace
