#include "plugins/ffmpeg/ffmpeg_video.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <string>
#include <vector>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include "runtime/core/atomic_file.h"
#include "runtime/speech/tts_engine.h"

extern char** environ;

namespace avatara::plugins {

namespace {

namespace fs = std::filesystem;

// ffmpeg's muxer for a file, by its extension; "" for none this writes.
const char* containerOf(const fs::path& file) {
  std::string extension = file.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  if (extension == ".mp4") return "mp4";
  if (extension == ".mov") return "mov";
  if (extension == ".mkv") return "matroska";
  return "";
}

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", v);
  return text;
}

// A temporary file in the system's temporary folder, ending in `suffix`, removed when this goes.
struct ScratchFile {
  std::string path;
  int fd = -1;
  ScratchFile(const char* stem, const std::string& suffix) {
    path = (fs::temp_directory_path() / (std::string(stem) + "-XXXXXX" + suffix)).string();
    fd = ::mkostemps(path.data(), int(suffix.size()), O_CLOEXEC);
    if (fd < 0) path.clear();
  }
  ~ScratchFile() {
    if (fd >= 0) ::close(fd);
    if (!path.empty()) ::unlink(path.c_str());
  }
  ScratchFile(const ScratchFile&) = delete;
  ScratchFile& operator=(const ScratchFile&) = delete;
  std::string contents() const {
    std::string text;
    char buffer[4096];
    for (off_t at = 0;;) {
      const ssize_t n = ::pread(fd, buffer, sizeof buffer, at);
      if (n <= 0) break;
      text.append(buffer, std::size_t(n));
      at += n;
    }
    while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
    return text;
  }
};

// Writing into a pipe whose reader has died raises SIGPIPE, which would end the whole process.
// Block it on this thread for the write, and take a SIGPIPE the write raised before unblocking;
// the failed write reports EPIPE instead.
bool writeAll(int fd, const std::uint8_t* data, std::size_t size, int& error) {
  sigset_t pipe, old;
  sigemptyset(&pipe);
  sigaddset(&pipe, SIGPIPE);
  pthread_sigmask(SIG_BLOCK, &pipe, &old);
  bool ok = true;
  while (size > 0) {
    const ssize_t n = ::write(fd, data, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      error = n < 0 ? errno : EIO;
      ok = false;
      break;
    }
    data += n;
    size -= std::size_t(n);
  }
  if (!ok && error == EPIPE) {
    const timespec zero{0, 0};
    sigtimedwait(&pipe, nullptr, &zero);
  }
  pthread_sigmask(SIG_SETMASK, &old, nullptr);
  return ok;
}

class FfmpegVideo final : public render::FrameSink {
 public:
  FfmpegVideo(fs::path out, VideoOptions options, AtomicFile target)
      : out_(std::move(out)), options_(std::move(options)), target_(std::move(target)), log_("avatara-ffmpeg-log", ".txt"), wav_("avatara-speech", ".wav") {}

  ~FfmpegVideo() override {
    if (pid_ > 0) {
      if (pipe_ >= 0) ::close(pipe_);
      ::kill(pid_, SIGTERM);
      int status = 0;
      ::waitpid(pid_, &status, 0);
    }
  }

  Status prepareAudio() {
    if (!options_.audio) return success();
    if (wav_.path.empty()) return errorAt(out_.string(), "cannot make a temporary file for the sound");
    // The speech delayed and cut or padded to the video's length.
    const speech::Speech& s = *options_.audio;
    const int rate = s.sampleRate > 0 ? s.sampleRate : 22050;
    speech::Speech fitted;
    fitted.sampleRate = rate;
    const std::size_t delay = std::size_t(std::lround(std::max(0.0, options_.audioDelay) * rate));
    const std::size_t total = std::size_t(std::lround(std::max(0.0, options_.duration) * rate));
    fitted.samples.assign(total, 0);
    for (std::size_t i = 0; i < s.samples.size() && delay + i < total; ++i) fitted.samples[delay + i] = s.samples[i];
    return speech::writeWav(fitted, wav_.path);
  }

  Status write(const render::Image& frame) override {
    if (failed_) return errorAt(out_.string(), "ffmpeg failed earlier");
    if (pid_ < 0) AVATARA_CHECK(start(frame.width, frame.height));
    if (frame.width != width_ || frame.height != height_)
      return errorAt(out_.string(), "frame size changed from " + std::to_string(width_) + "x" + std::to_string(height_));
    int error = 0;
    if (!writeAll(pipe_, frame.rgba.data(), frame.rgba.size(), error)) {
      failed_ = true;
      return stop("ffmpeg stopped taking frames (" + std::string(std::strerror(error)) + ")");
    }
    return success();
  }

  Status finish() override {
    if (failed_) return errorAt(out_.string(), "ffmpeg failed earlier");
    if (pid_ < 0) return errorAt(out_.string(), "no frames to encode");
    ::close(pipe_);
    pipe_ = -1;
    AVATARA_CHECK(stop(""));
    return target_.commit();
  }

 private:
  Status start(int width, int height) {
    width_ = width, height_ = height;
    std::vector<std::string> args = {"ffmpeg", "-nostdin", "-y", "-loglevel", "error",
                                     "-f", "rawvideo", "-pix_fmt", "rgba", "-s", std::to_string(width) + "x" + std::to_string(height),
                                     "-framerate", number(options_.framesPerSecond), "-i", "pipe:0"};
    if (options_.audio) args.insert(args.end(), {"-i", wav_.path});
    args.insert(args.end(), {"-c:v", "libx264", "-preset", options_.preset, "-pix_fmt", "yuv420p", "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2"});
    if (options_.audio) args.insert(args.end(), {"-c:a", "aac"});
    args.insert(args.end(), {"-f", containerOf(out_), target_.temporary().string()});

    int fds[2];
    if (::pipe2(fds, O_CLOEXEC) != 0) return errorAt(out_.string(), std::string("cannot make a pipe: ") + std::strerror(errno));
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, fds[0], STDIN_FILENO);
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
    if (log_.fd >= 0) posix_spawn_file_actions_adddup2(&actions, log_.fd, STDERR_FILENO);
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    const int spawned = posix_spawnp(&pid_, "ffmpeg", &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    ::close(fds[0]);
    if (spawned != 0) {
      ::close(fds[1]);
      pid_ = -1;
      failed_ = true;
      return errorAt(out_.string(), "cannot run ffmpeg (is it installed?): " + std::string(std::strerror(spawned)));
    }
    pipe_ = fds[1];
    return success();
  }

  // Waits for ffmpeg; `why` says what went wrong first, if anything did.
  Status stop(const std::string& why) {
    if (pipe_ >= 0) ::close(pipe_);
    pipe_ = -1;
    int status = 0;
    while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
    pid_ = -1;
    const bool clean = WIFEXITED(status) && WEXITSTATUS(status) == 0;
    if (clean && why.empty()) return success();
    failed_ = true;
    std::string message = why.empty() ? "ffmpeg failed" : why;
    const std::string log = log_.contents();
    if (!log.empty()) message += ": " + log;
    else if (WIFEXITED(status) && WEXITSTATUS(status) == 127) message += ": cannot run ffmpeg (is it installed?)";
    return errorAt(out_.string(), message);
  }

  fs::path out_;
  VideoOptions options_;
  AtomicFile target_;
  ScratchFile log_, wav_;  // ffmpeg's messages; the fitted speech (replaced in place by writeWav)
  pid_t pid_ = -1;
  int pipe_ = -1;
  int width_ = 0, height_ = 0;
  bool failed_ = false;
};

}  // namespace

bool isVideoFile(const fs::path& file) { return *containerOf(file) != '\0'; }

Result<std::unique_ptr<render::FrameSink>> openVideo(const fs::path& out, const VideoOptions& options) {
  if (!isVideoFile(out))
    return errorAt(out.string(), std::string("cannot write a video as '") + out.extension().string() + "' (give a file ending in " +
                                     kVideoExtensions + ")");
  if (!(options.framesPerSecond > 0.0) || !std::isfinite(options.framesPerSecond))
    return errorAt(out.string(), "the frame rate must be a positive number");
  AVATARA_TRY(target, AtomicFile::reserve(out));
  auto video = std::make_unique<FfmpegVideo>(out, options, std::move(target));
  AVATARA_CHECK(video->prepareAudio());
  return std::unique_ptr<render::FrameSink>(std::move(video));
}

}  // namespace avatara::plugins
