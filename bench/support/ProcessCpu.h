#pragma once
// CPU seconds (user + system) a running process has used, from /proc/PID/stat; shared by the
// farm benchmarks that say where a job's time went.
#include <sys/types.h>

namespace ribfarm::bench {

// 0 when the process is gone or /proc cannot be read.
double cpuSeconds(pid_t pid);

}  // namespace ribfarm::bench
