// Looking into the videos we write, with the real ffprobe and ffmpeg: frame counts, how long
// picture and sound last, and a frame as a picture.
#pragma once

#include <QImage>
#include <QProcess>
#include <QString>

namespace avatara::test {

// What ffprobe says of a video: its frames and how long its picture and its sound last.
struct Media {
  int videoFrames = -1;
  double videoDuration = -1, audioDuration = -1;
};

inline Media probeMedia(const QString& file) {
  QProcess ffprobe;
  ffprobe.start("ffprobe", {"-v", "error", "-count_frames", "-show_entries", "stream=codec_type,nb_read_frames,duration", "-of",
                            "csv=p=0", file});
  Media m;
  if (!ffprobe.waitForFinished(60000) || ffprobe.exitCode() != 0) return m;
  for (const QByteArray& line : ffprobe.readAllStandardOutput().split('\n')) {
    const QList<QByteArray> f = line.trimmed().split(',');
    if (f.size() < 2) continue;
    if (f[0] == "video") {
      m.videoDuration = f[1].toDouble();
      if (f.size() > 2) m.videoFrames = f[2].toInt();
    } else if (f[0] == "audio") {
      m.audioDuration = f[1].toDouble();
    }
  }
  return m;
}

// One frame of a video as a picture.
inline QImage videoFrame(const QString& file, double seconds, const QString& png) {
  QProcess ffmpeg;
  ffmpeg.start("ffmpeg", {"-v", "error", "-y", "-ss", QString::number(seconds), "-i", file, "-frames:v", "1", png});
  ffmpeg.waitForFinished(60000);
  return QImage(png);
}

}  // namespace avatara::test
