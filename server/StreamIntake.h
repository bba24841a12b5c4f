#pragma once
// The raw RIB streams being read, without sockets or clocks: each connection's pieces read
// into frames as they arrive, and each frame held until the turn that added it to its job
// has committed, so a turn rolled back (a full disk) loses no frame the sender has sent; a
// stream's end is answered once what it brought is stored. The coordinator makes the job
// and adds the frames (Coordinator::storeStream); this part keeps the books of each stream.
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "server/JobIntake.h"
#include "server/JobLimits.h"
#include "server/RawRibListener.h"
#include "server/Scheduler.h"

namespace ribfarm::server {

struct OpenStream {
  std::unique_ptr<IntakeStream> intake;
  JobId job = 0;                      // 0 until its first frame made the job
  std::string sourceName;             // "<stream HOST:PORT>", its job's and its messages'
  std::vector<IntakeFrame> unstored;  // read, not yet added to the job
  std::vector<IntakeFrame> storing;   // added in this turn, until its commit
  std::optional<RawRibStream> end;    // its last piece (ended or cut short): answered once stored
  bool ending = false;                // its end was recorded in this turn, until its commit
  double heldUntil = 0;               // its job could not be created: tried again from then
  // Nothing to do for it in this turn: its end awaits the commit, or its job is held.
  bool waiting(double now) const { return ending || now < heldUntil; }
  // Its frames went to its job in this turn: kept until the commit.
  void stored();
};

// A stream that ended, once its turn committed: its last piece and its job (0: none made).
struct EndedStream {
  RawRibStream end;
  JobId job = 0;
};

class StreamIntake {
 public:
  explicit StreamIntake(JobLimits limits);

  // Pieces from the listener, read into their streams' frames; a stream's first piece opens
  // it. Returns what to log: the listener's reasons for cutting streams short.
  std::vector<std::string> take(std::vector<RawRibStream> pieces);
  std::map<uint64_t, OpenStream>& streams() { return streams_; }
  // True while some stream still feeds `job`: it stays in memory.
  bool feeds(JobId job) const;

  // The turn committed: the frames stored stay stored, and the streams that ended leave.
  std::vector<EndedStream> committed();
  // The turn was rolled back: what it stored is stored again, in order, once its job may go
  // on. A stream whose job is gone (its creation was rolled back) makes a new one, from
  // `retryAt` on rather than on every turn.
  void rolledBack(const std::function<bool(JobId)>& jobKept, double retryAt);

 private:
  JobLimits limits_;
  std::map<uint64_t, OpenStream> streams_;  // by the listener's stream id
};

// The line a stream's sender reads at its end: its job submitted, its job's error, or why
// the listener cut it short.
std::string streamAnswer(const EndedStream& ended, const std::string& jobError);

}  // namespace ribfarm::server
