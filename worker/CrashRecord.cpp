#include "worker/CrashRecord.h"

#include <fcntl.h>
#include <signal.h>
#include <string.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <vector>

#include "farm/BlobHash.h"

namespace ribfarm::worker {
namespace {

constexpr int kFatalSignals[] = {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT};

// What the handler writes: the armed task's line ("TASK LEASE TOKEN SECRET-HEX\n"), prepared
// before the render; two buffers, so arming never changes the one a handler may be reading.
struct Note {
  char text[256];
  size_t size;
};
Note notes[2];
std::atomic<int> armed{-1};  // the buffer in use, -1 when nothing renders
char noteFile[4096];
bool installed = false;

void writeAll(int fd, const char* data, size_t size) {
  while (size > 0) {
    const ssize_t n = write(fd, data, size);
    if (n <= 0) return;
    data += n;
    size -= size_t(n);
  }
}

void onFatal(int signal) {
  const int which = armed.load();
  if (which >= 0) {
    const int fd = open(noteFile, O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
    if (fd >= 0) {
      char number[16];
      size_t n = 0;
      int s = signal;
      char digits[16];
      do digits[n++] = char('0' + s % 10), s /= 10;
      while (s > 0 && n < sizeof digits);
      size_t k = 0;
      while (n > 0) number[k++] = digits[--n];
      number[k++] = ' ';
      writeAll(fd, number, k);
      writeAll(fd, notes[which].text, notes[which].size);
      close(fd);
    }
  }
  // The default action: the process ends by this signal, as it would have.
  ::signal(signal, SIG_DFL);
  raise(signal);
}

}  // namespace

void installCrashRecorder(const std::string& file) {
  if (installed || file.size() >= sizeof noteFile) return;
  std::memcpy(noteFile, file.c_str(), file.size() + 1);
  static std::vector<char> stack(size_t(1) << 16);
  stack_t alternate{};
  alternate.ss_sp = stack.data();
  alternate.ss_size = stack.size();
  sigaltstack(&alternate, nullptr);
  struct sigaction action{};
  action.sa_handler = onFatal;
  action.sa_flags = SA_ONSTACK | SA_RESETHAND;
  sigemptyset(&action.sa_mask);
  for (int s : kFatalSignals) sigaction(s, &action, nullptr);
  installed = true;
}

void renderingTask(const v1::TaskOffer& offer) {
  if (!installed) return;
  const int next = armed.load() == 0 ? 1 : 0;
  const int n = std::snprintf(notes[next].text, sizeof notes[next].text, "%llu %llu %llu %s\n",
                              static_cast<unsigned long long>(offer.task_id()),
                              static_cast<unsigned long long>(offer.lease_id()),
                              static_cast<unsigned long long>(offer.fencing_token()),
                              farm::hexOf(offer.lease_token().substr(0, 64)).c_str());
  notes[next].size = n > 0 ? std::min(size_t(n), sizeof notes[next].text - 1) : 0;
  armed.store(next);
}

void renderingDone() { armed.store(-1); }

std::optional<v1::TaskCrash> takeCrashRecord(const std::string& file) {
  std::ifstream in(file);
  if (!in) return std::nullopt;
  std::string line;
  std::getline(in, line);
  in.close();
  std::remove(file.c_str());
  std::istringstream words(line);
  int signal = 0;
  unsigned long long task = 0, lease = 0, token = 0;
  std::string secret;
  if (!(words >> signal >> task >> lease >> token >> secret)) return std::nullopt;
  v1::TaskCrash crash;
  crash.set_signal(signal);
  crash.set_task_id(task);
  crash.set_lease_id(lease);
  crash.set_fencing_token(token);
  std::string bytes;
  for (size_t i = 0; i + 1 < secret.size(); i += 2)
    bytes.push_back(char(std::strtol(secret.substr(i, 2).c_str(), nullptr, 16)));
  crash.set_lease_token(bytes);
  return crash;
}

std::string signalText(int signal) {
  const char* name = sigabbrev_np(signal);
  return "signal " + std::to_string(signal) + (name ? std::string(", SIG") + name : std::string());
}

}  // namespace ribfarm::worker
