#include "bench/support/PlotScript.h"

#include <spawn.h>
#include <sys/wait.h>

#include <cstdio>
#include <vector>

extern char** environ;

namespace ribfarm::bench {

namespace {

// What the scripts exit with when the interpreter has no matplotlib (bench/plots/labelled_scatter.py).
constexpr int kNoMatplotlib = 77;

}  // namespace

void drawPlot(const std::string& name, const std::string& csv, const std::string& png,
              const std::vector<std::string>& options) {
  std::vector<std::string> args{RIBFARM_PLOT_PYTHON, RIBFARM_PLOT_SCRIPTS "/" + name + ".py", csv, png};
  args.insert(args.end(), options.begin(), options.end());
  std::string command;
  std::vector<char*> argv;
  for (std::string& a : args) {
    command += (command.empty() ? "" : " ") + (a.find(' ') == std::string::npos ? a : "'" + a + "'");
    argv.push_back(a.data());
  }
  argv.push_back(nullptr);
  std::fflush(stdout);  // the table before whatever the script says
  pid_t pid = 0;
  int status = -1;
  const bool started = posix_spawn(&pid, argv[0], nullptr, nullptr, argv.data(), environ) == 0;
  if (started) waitpid(pid, &status, 0);
  if (started && WIFEXITED(status) && WEXITSTATUS(status) == 0) {
    std::printf("drew %s (bench/plots/%s.py)\n", png.c_str(), name.c_str());
    return;
  }
  const std::string why = !started ? "no " RIBFARM_PLOT_PYTHON
                          : WIFEXITED(status) && WEXITSTATUS(status) == kNoMatplotlib
                              ? "no matplotlib: install python3-matplotlib"
                              : "bench/plots/" + name + ".py failed";
  std::fprintf(stderr, "%s not drawn (%s); draw it with: %s\n", png.c_str(), why.c_str(), command.c_str());
}

}  // namespace ribfarm::bench
