// The node scripts of tests/web as the suites run them: the Khronos validator over an exported
// file, and three.js (or three-vrm) in Chromium rendering it.
#pragma once

#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QString>

#include "test_support.h"

namespace avatara::test {

inline QString webFolder() { return QString::fromStdString(sourcePath("tests/web")); }

// What node printed as JSON; with "failure" (all it printed) when it exited with an error.
inline QJsonObject runNode(const QStringList& arguments, int timeoutMilliseconds) {
  QProcess node;
  node.start("node", arguments);
  node.waitForFinished(timeoutMilliseconds);
  const QByteArray printed = node.readAllStandardOutput();
  QJsonObject result = QJsonDocument::fromJson(printed).object();
  if (node.exitStatus() != QProcess::NormalExit || node.exitCode() != 0)
    result["failure"] = QString::fromUtf8(printed + node.readAllStandardError());
  return result;
}

// The validator's report of `file` (validate.mjs): {errors, warnings, infos, messages, info}.
inline QJsonObject validateGltf(const QString& file) { return runNode({webFolder() + "/validate.mjs", file}, 120000); }

// Renders the shots of `job` (screenshot.mjs; the job is written into `folder`): what it printed.
inline QJsonObject renderInBrowser(const QString& folder, const QJsonObject& job) {
  QFile file(folder + "/job.json");
  if (!file.open(QIODevice::WriteOnly)) return {{"failure", "cannot write " + file.fileName()}};
  file.write(QJsonDocument(job).toJson());
  file.close();
  return runNode({webFolder() + "/screenshot.mjs", file.fileName()}, 300000);
}

}  // namespace avatara::test
