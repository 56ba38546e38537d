#include "plugins/ffmpeg/ffmpeg_audio.h"

#include <cerrno>
#include <csignal>
#include <cstring>
#include <string>
#include <vector>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include "runtime/core/limits.h"

extern char** environ;

namespace avatara::plugins {

Result<speech::Speech> decodeAudio(const std::filesystem::path& file, int sampleRate) {
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) return errorAt(file.string(), "a folder, not a sound file");
  if (!std::filesystem::is_regular_file(file, ec)) return errorAt(file.string(), "no such file");
  int out[2], err[2];
  if (::pipe2(out, O_CLOEXEC) != 0 || ::pipe2(err, O_CLOEXEC) != 0)
    return errorAt(file.string(), std::string("cannot make a pipe: ") + std::strerror(errno));
  std::vector<std::string> args = {"ffmpeg", "-nostdin", "-v", "error", "-i", file.string(), "-vn", "-f", "s16le",
                                   "-acodec", "pcm_s16le", "-ac", "1", "-ar", std::to_string(sampleRate), "pipe:1"};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, out[1], STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, err[1], STDERR_FILENO);
  pid_t pid = -1;
  const int spawned = posix_spawnp(&pid, "ffmpeg", &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(out[1]);
  ::close(err[1]);
  if (spawned != 0) {
    ::close(out[0]);
    ::close(err[0]);
    return errorAt(file.string(), "cannot run ffmpeg (is it installed?): " + std::string(std::strerror(spawned)));
  }
  // ffmpeg's messages are short; read them after the sound, non-blocking reads are not needed
  // while stderr's pipe buffer (64 KiB) is not filled.
  const std::size_t limit = std::size_t(limits::kMaxPerformanceSeconds * sampleRate) * 2;
  std::vector<char> bytes;
  char buffer[1 << 16];
  bool tooLong = false;
  for (;;) {
    const ssize_t n = ::read(out[0], buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    if (bytes.size() + std::size_t(n) > limit) {
      tooLong = true;
      ::kill(pid, SIGTERM);
      break;
    }
    bytes.insert(bytes.end(), buffer, buffer + n);
  }
  ::close(out[0]);
  std::string messages;
  for (;;) {
    const ssize_t n = ::read(err[0], buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    messages.append(buffer, std::size_t(n));
  }
  ::close(err[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (tooLong)
    return errorAt(file.string(), "the sound is longer than " + std::to_string(int(limits::kMaxPerformanceSeconds)) + " s (docs/limits.md)");
  while (!messages.empty() && (messages.back() == '\n' || messages.back() == '\r')) messages.pop_back();
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    return errorAt(file.string(), "cannot read it as sound" + (messages.empty() ? std::string() : ": " + messages));
  if (bytes.size() < 2) return errorAt(file.string(), "holds no sound");
  speech::Speech s;
  s.sampleRate = sampleRate;
  s.samples.resize(bytes.size() / 2);
  std::memcpy(s.samples.data(), bytes.data(), s.samples.size() * 2);
  return s;
}

}  // namespace avatara::plugins
