// Running the avatara command from a test, as a user would.
#pragma once

#include <QProcess>
#include <QProcessEnvironment>
#include <QStringList>

namespace avatara::test {

struct Run {
  int code = -1;
  QByteArray out;
  QByteArray err;
};

// `environment` replaces the process's own when given (to run without a display, say).
inline Run runAvatara(const QStringList& args, const QProcessEnvironment* environment = nullptr) {
  QProcess process;
  if (environment) process.setProcessEnvironment(*environment);
  process.start(AVATARA_BINARY, args);
  Run run;
#ifdef AVATARA_SANITIZED
  constexpr int kLimitMs = 480000;  // a debug build under ASan and UBSan renders several times slower
#else
  constexpr int kLimitMs = 120000;
#endif
  if (!process.waitForFinished(kLimitMs)) {
    process.kill();
    return run;
  }
  run.code = process.exitStatus() == QProcess::NormalExit ? process.exitCode() : -2;
  run.out = process.readAllStandardOutput();
  run.err = process.readAllStandardError();
  return run;
}

}  // namespace avatara::test
