#include "apps/avatara/video.h"

#include <cstdio>

#include <QProcess>
#include <QStringList>

namespace avatara::cli {

namespace fs = std::filesystem;

std::string frameName(std::size_t index) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%05zu.png", index);
  return name;
}

Status encodeVideo(const fs::path& frames, double framesPerSecond, const fs::path& audio, const std::string& out) {
  const std::string partial = out + ".partial.mp4";
  QStringList args = {"-y", "-loglevel", "error", "-framerate", QString::number(framesPerSecond), "-i",
                      QString::fromStdString((frames / kFramePattern).string())};
  if (!audio.empty()) args << "-i" << QString::fromStdString(audio.string());
  args << "-c:v" << "libx264" << "-pix_fmt" << "yuv420p" << "-vf" << "pad=ceil(iw/2)*2:ceil(ih/2)*2";
  if (!audio.empty()) args << "-c:a" << "aac";
  args << QString::fromStdString(partial);
  QProcess ffmpeg;
  ffmpeg.start("ffmpeg", args);
  std::error_code ec;
  if (!ffmpeg.waitForFinished(-1) || ffmpeg.exitStatus() != QProcess::NormalExit || ffmpeg.exitCode() != 0) {
    fs::remove(partial, ec);
    const std::string why = ffmpeg.error() == QProcess::FailedToStart ? "cannot run ffmpeg (is it installed?)"
                                                                      : ffmpeg.readAllStandardError().trimmed().toStdString();
    return errorAt(out, "ffmpeg failed: " + why);
  }
  fs::rename(partial, out, ec);
  if (ec) return errorAt(out, ec.message());
  return success();
}

}  // namespace avatara::cli
