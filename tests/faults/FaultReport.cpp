#include "tests/faults/FaultReport.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>

namespace ribfarm::faults {

std::string formatReport(const FaultReport& r) {
  char recover[96];
  if (r.recoverSeconds < 0) std::snprintf(recover, sizeof recover, "n/a");
  else std::snprintf(recover, sizeof recover, "%.1f s (%s)", r.recoverSeconds, r.recoverMeaning.c_str());
  char line[1024];
  std::snprintf(line, sizeof line,
                "FAULT %-40s | recover %s | job %.1f s | redone %d attempts (%d of %d tasks re-run) | "
                "late results rejected %d | frames lost %d | duplicate completions %d",
                r.fault.c_str(), recover, r.jobSeconds, r.ledger.attemptsRedone, r.ledger.tasksRerun, r.ledger.tasks,
                r.ledger.resultsRejected, r.framesLost, r.ledger.duplicateCompletions);
  return line;
}

void publish(const FaultReport& r) {
  const std::string line = formatReport(r);
  std::printf("%s\n", line.c_str());
  std::fflush(stdout);
  if (const char* path = std::getenv("RIBFARM_FAULTS_REPORT")) std::ofstream(path, std::ios::app) << line << "\n";
}

}  // namespace ribfarm::faults
