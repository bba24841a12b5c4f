#pragma once
// A program run as a whole process with its output discarded, timed from fork to its end:
// what a user waits for, start-up included.
#include <string>
#include <vector>

namespace ribfarm::bench {

struct ProcessRun {
  double seconds = 0;
  bool ok = false;  // it ran and exited with status 0
};

ProcessRun runWholeProcess(const std::vector<std::string>& argv);

}  // namespace ribfarm::bench
