#include "render/virtual_display.h"

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <string>

#include <fcntl.h>
#include <poll.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace avatara::render {

namespace {

bool isSet(const char* name) {
  const char* value = std::getenv(name);
  return value && *value;
}

constexpr const char* kHint = "no display to draw on, and Xvfb could not be started (install xvfb, or run under xvfb-run -a)";

}  // namespace

Result<std::unique_ptr<VirtualDisplay>> VirtualDisplay::startIfNeeded() {
  if (isSet("DISPLAY") || isSet("WAYLAND_DISPLAY") || isSet("QT_QPA_PLATFORM")) return std::unique_ptr<VirtualDisplay>();
  // Xvfb picks a free display itself and writes its number to -displayfd once it is ready.
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) return Error{std::string(kHint) + ": " + std::strerror(errno)};
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[1], 3);  // dup2 clears close-on-exec
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  std::string args[] = {"Xvfb", "-displayfd", "3", "-screen", "0", "1920x1080x24", "-nolisten", "tcp", "-noreset"};
  char* argv[std::size(args) + 1];
  for (std::size_t i = 0; i < std::size(args); ++i) argv[i] = args[i].data();
  argv[std::size(args)] = nullptr;
  pid_t pid = -1;
  const int spawned = posix_spawnp(&pid, "Xvfb", &actions, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(fds[1]);
  if (spawned != 0) {
    ::close(fds[0]);
    return Error{kHint};
  }
  std::unique_ptr<VirtualDisplay> display(new VirtualDisplay(pid));  // stops it on every way out
  std::string number;
  pollfd ready{fds[0], POLLIN, 0};
  while (::poll(&ready, 1, 15000) > 0) {
    char buffer[16];
    const ssize_t n = ::read(fds[0], buffer, sizeof buffer);
    if (n <= 0) break;
    number.append(buffer, std::size_t(n));
    if (number.find('\n') != std::string::npos) break;
  }
  ::close(fds[0]);
  while (!number.empty() && (number.back() == '\n' || number.back() == '\r')) number.pop_back();
  if (number.empty()) return Error{kHint};
  ::setenv("DISPLAY", (":" + number).c_str(), 1);
  return display;
}

VirtualDisplay::~VirtualDisplay() {
  if (pid_ <= 0) return;
  ::kill(pid_, SIGTERM);
  int status = 0;
  ::waitpid(pid_, &status, 0);
}

}  // namespace avatara::render
