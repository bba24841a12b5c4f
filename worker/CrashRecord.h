#pragma once
// "task killed its worker": a fatal signal (SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT) while a
// task renders leaves a note in the worker's cache directory naming the task's lease and the
// signal, written from the signal handler; the next worker process on that cache reports it in
// its hello, and the coordinator fails the attempt with the signal instead of "stopped
// answering". One renderer code path: the render runs in the worker's process as before, and
// arming costs a copy of a few bytes per task.
#include <optional>
#include <string>

#include "proto/ribfarm.pb.h"

namespace ribfarm::worker {

// Installs the handlers (on an alternate stack, for a stack overflow) for this process; the
// note goes to `file`. The ribfarm-worker daemon calls it; embedded workers do not.
void installCrashRecorder(const std::string& file);
// The task being rendered now (the note names it), and its end.
void renderingTask(const ribfarm::v1::TaskOffer& offer);
void renderingDone();
// The note an earlier process left in `file`, removed once read; nullopt when none.
std::optional<ribfarm::v1::TaskCrash> takeCrashRecord(const std::string& file);
// "signal 11, SIGSEGV"
std::string signalText(int signal);

}  // namespace ribfarm::worker
