#include "renderer/state/RunProgram.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <sstream>
#include <vector>

extern char** environ;

namespace ribfarm::state {
namespace {

// Writes everything, with SIGPIPE blocked on this thread so that a program that exits
// early yields EPIPE instead of killing the reader.
bool writeAll(int fd, const std::string& text) {
  sigset_t pipeSignal, old;
  sigemptyset(&pipeSignal);
  sigaddset(&pipeSignal, SIGPIPE);
  pthread_sigmask(SIG_BLOCK, &pipeSignal, &old);
  size_t done = 0;
  bool ok = true;
  while (done < text.size()) {
    ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      ok = false;
      break;
    }
    done += size_t(n);
  }
  if (!ok) {
    timespec zero{0, 0};
    sigtimedwait(&pipeSignal, nullptr, &zero);  // consume the SIGPIPE this write raised
  }
  pthread_sigmask(SIG_SETMASK, &old, nullptr);
  return ok;
}

}  // namespace

ProgramOutput runProgramProcedural(const std::string& program, double detail, const std::string& args,
                                   size_t maxBytes) {
  std::vector<std::string> words;
  std::istringstream split(program);
  for (std::string w; split >> w;) words.push_back(w);
  if (words.empty()) return {{}, "RunProgram was given no program"};
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);

  int toChild[2], fromChild[2];
  if (::pipe2(toChild, O_CLOEXEC) != 0) return {{}, std::string("pipe: ") + std::strerror(errno)};
  if (::pipe2(fromChild, O_CLOEXEC) != 0) {
    ::close(toChild[0]);
    ::close(toChild[1]);
    return {{}, std::string("pipe: ") + std::strerror(errno)};
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, toChild[0], 0);
  posix_spawn_file_actions_adddup2(&actions, fromChild[1], 1);
  pid_t pid = 0;
  int rc = posix_spawnp(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(toChild[0]);
  ::close(fromChild[1]);
  if (rc != 0) {
    ::close(toChild[1]);
    ::close(fromChild[0]);
    return {{}, "cannot run \"" + words[0] + "\": " + std::strerror(rc)};
  }

  ProgramOutput out;
  std::ostringstream request;
  request << detail << ' ' << args << '\n';
  bool sent = writeAll(toChild[1], request.str());
  ::close(toChild[1]);  // one request per run: end of input lets the program exit
  char buf[64 * 1024];
  bool ended = false;
  while (!ended) {
    ssize_t n = ::read(fromChild[0], buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    const char* end = static_cast<const char*>(std::memchr(buf, '\377', size_t(n)));
    ended = end != nullptr;
    out.rib.append(buf, ended ? size_t(end - buf) : size_t(n));
    if (out.rib.size() > maxBytes) {
      out.error = "\"" + words[0] + "\" wrote more than " + std::to_string(maxBytes) + " bytes";
      break;
    }
  }
  ::close(fromChild[0]);
  if (ended || !out.error.empty()) ::kill(pid, SIGTERM);  // done with it, whether it knows or not
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (!out.error.empty()) return out;
  if (!sent) out.error = "\"" + words[0] + "\" exited before reading its request";
  else if (!ended && !(WIFEXITED(status) && WEXITSTATUS(status) == 0))
    out.error = "\"" + words[0] + "\" failed (" +
                (WIFEXITED(status) ? "exit status " + std::to_string(WEXITSTATUS(status))
                                   : "signal " + std::to_string(WTERMSIG(status))) + ")";
  return out;
}

}  // namespace ribfarm::state
