#pragma once
// One line per fault case: the fault, how long the farm took to recover, the work redone,
// frames lost and duplicate completions. Printed, and appended to the file named by
// RIBFARM_FAULTS_REPORT (run-faults.sh collects the suite's report there).
#include <string>

#include "tests/faults/FarmLedger.h"

namespace ribfarm::faults {

struct FaultReport {
  std::string fault;      // what was done, with its parameters (seed, durations)
  double recoverSeconds = -1;  // < 0: not applicable
  std::string recoverMeaning;  // what the time measures
  double jobSeconds = 0;
  FarmLedger ledger;
  int framesLost = 0;
};

std::string formatReport(const FaultReport& r);
// Prints the line and appends it to $RIBFARM_FAULTS_REPORT when set.
void publish(const FaultReport& r);

}  // namespace ribfarm::faults
