// Running the avatara command from a test, as a user would.
#pragma once

#include <QProcess>
#include <QStringList>

namespace avatara::test {

struct Run {
  int code = -1;
  QByteArray out;
  QByteArray err;
};

inline Run runAvatara(const QStringList& args) {
  QProcess process;
  process.start(AVATARA_BINARY, args);
  Run run;
  if (!process.waitForFinished(120000)) {
    process.kill();
    return run;
  }
  run.code = process.exitStatus() == QProcess::NormalExit ? process.exitCode() : -2;
  run.out = process.readAllStandardOutput();
  run.err = process.readAllStandardError();
  return run;
}

}  // namespace avatara::test
