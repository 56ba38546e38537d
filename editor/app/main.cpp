// avatara-editor: the authoring application. All of it lives in the avatara_editor library;
// this only reads the command line and opens the window.
#include <cmath>
#include <cstdio>

#include <QApplication>
#include <QCommandLineParser>
#include <QTimer>

#include "editor/application.h"
#include "editor/main_window.h"
#include "editor/screenshot.h"
#include "editor/viewport/viewport.h"

int main(int argc, char** argv) {
  avatara::editor::prepareApplication();
  QApplication app(argc, argv);
  QCoreApplication::setApplicationVersion(QStringLiteral("0.1.0"));

  QCommandLineParser parser;
  parser.setApplicationDescription(QStringLiteral(
      "Avatara's editor: place the muscles of a face on its mesh, paint regions, and see expressions and visemes live.\n"
      "See docs/editor.md."));
  parser.addHelpOption();
  parser.addVersionOption();
  parser.addPositionalArgument(QStringLiteral("avatar"), QStringLiteral("An avatar description (.xml) to open."), QStringLiteral("[avatar]"));
  const QCommandLineOption autosave(QStringLiteral("autosave-seconds"),
                                    QStringLiteral("Idle seconds after a change before the recovery file is written (default 60)."),
                                    QStringLiteral("seconds"), QStringLiteral("60"));
  const QCommandLineOption screenshot(QStringLiteral("screenshot"),
                                      QStringLiteral("Open the avatar, show it as --select and --contraction say, save the window as a PNG and quit."),
                                      QStringLiteral("png"));
  const QCommandLineOption select(QStringLiteral("select"), QStringLiteral("With --screenshot: the muscle to select."), QStringLiteral("muscle"));
  const QCommandLineOption contraction(QStringLiteral("contraction"), QStringLiteral("With --screenshot: its contraction, 0 to 1."),
                                       QStringLiteral("value"), QStringLiteral("0"));
  const QCommandLineOption tool(QStringLiteral("tool"), QStringLiteral("With --screenshot: the tool in use (select, muscle, brush)."),
                                QStringLiteral("id"));
  const QCommandLineOption region(QStringLiteral("region"), QStringLiteral("With --screenshot: the region to select."), QStringLiteral("name"));
  const QCommandLineOption joint(QStringLiteral("joint"), QStringLiteral("With --screenshot: the joint to select."), QStringLiteral("name"));
  const QCommandLineOption view(QStringLiteral("view"), QStringLiteral("With --screenshot: face, bust, body, left or right."),
                                QStringLiteral("view"));
  const QCommandLineOption say(QStringLiteral("say"), QStringLiteral("With --screenshot: a sentence to perform in the preview."),
                               QStringLiteral("text"));
  const QCommandLineOption at(QStringLiteral("at"), QStringLiteral("With --say: the moment shown, in seconds (default: the middle)."),
                              QStringLiteral("seconds"));
  const QCommandLineOption motionDb(QStringLiteral("motion-db"),
                                    QStringLiteral("A unit database to open beside the avatar (clips to annotate, the preview's gestures)."),
                                    QStringLiteral("file"));
  const QCommandLineOption annotate(QStringLiteral("annotate"),
                                    QStringLiteral("With --screenshot and --motion-db: the clip shown on the annotation timeline, at --at "
                                                   "seconds (default: its first stroke)."),
                                    QStringLiteral("clip id or name"));
  const QCommandLineOption lod(QStringLiteral("lod"), QStringLiteral("With --screenshot: the level of detail drawn, 0 to 3 or auto."),
                               QStringLiteral("level"), QStringLiteral("0"));
  parser.addOptions({autosave, screenshot, select, contraction, tool, region, joint, view, say, at, motionDb, annotate, lod});
  parser.process(app);

  bool ok = false;
  const int seconds = parser.value(autosave).toInt(&ok);
  if (!ok || seconds < 1 || seconds > 86400) {
    std::fprintf(stderr, "avatara-editor: --autosave-seconds must be a whole number of seconds from 1 to 86400, got '%s'\n",
                 qPrintable(parser.value(autosave)));
    return 2;
  }
  const QStringList files = parser.positionalArguments();
  if (files.size() > 1) {
    std::fprintf(stderr, "avatara-editor: one avatar at a time (got %lld files)\n", static_cast<long long>(files.size()));
    return 2;
  }

  if (parser.isSet(screenshot)) {
    if (files.isEmpty()) {
      std::fprintf(stderr, "avatara-editor: --screenshot needs an avatar to open\n");
      return 2;
    }
    const float value = parser.value(contraction).toFloat(&ok);
    if (!ok || !(value >= 0.0f && value <= 1.0f)) {
      std::fprintf(stderr, "avatara-editor: --contraction must be a number from 0 to 1, got '%s'\n", qPrintable(parser.value(contraction)));
      return 2;
    }
    avatara::editor::ScreenshotRequest request;
    request.avatar = files.front();
    request.png = parser.value(screenshot);
    request.muscle = parser.value(select);
    request.contraction = value;
    request.tool = parser.value(tool);
    request.region = parser.value(region);
    request.joint = parser.value(joint);
    request.view = parser.value(view);
    if (parser.value(lod) == QLatin1String("auto")) {
      request.level = avatara::editor::Viewport::kAutomaticLevel;
    } else {
      request.level = parser.value(lod).toInt(&ok);
      if (!ok || request.level < 0 || request.level > 3) {
        std::fprintf(stderr, "avatara-editor: --lod must be 0, 1, 2, 3 or auto, got '%s'\n", qPrintable(parser.value(lod)));
        return 2;
      }
    }
    request.say = parser.value(say);
    request.motionDb = parser.value(motionDb);
    if (parser.isSet(annotate)) {
      request.annotateClip = parser.value(annotate).trimmed();
      if (request.annotateClip.isEmpty() || request.motionDb.isEmpty()) {
        std::fprintf(stderr, "avatara-editor: --annotate takes a clip (id or name) and needs --motion-db\n");
        return 2;
      }
    }
    if (parser.isSet(at)) {
      request.at = parser.value(at).toDouble(&ok);
      if (!ok || !std::isfinite(request.at) || request.at < 0.0) {
        std::fprintf(stderr, "avatara-editor: --at must be a number of seconds, 0 or more, got '%s'\n", qPrintable(parser.value(at)));
        return 2;
      }
    }
    const auto result = avatara::editor::takeScreenshot(request);
    if (!result.ok()) {
      std::fprintf(stderr, "avatara-editor: %s\n", result.error().message.c_str());
      return 1;
    }
    return 0;
  }

  avatara::editor::MainWindow window(avatara::editor::EditorOptions{seconds});
  window.show();
  QTimer::singleShot(0, &window, [&] {
    if (!files.isEmpty()) window.openFile(files.front());
    if (parser.isSet(motionDb)) window.openMotionDatabase(parser.value(motionDb));
  });
  return app.exec();
}
