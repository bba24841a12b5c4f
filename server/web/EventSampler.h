#pragma once
// Where the web monitor's events come from: while at least one event stream is open, a
// thread asks the coordinator four times a second for its job list and workers, and for the
// frames and tasks of each job whose counts changed, and publishes what StateDiff finds. The
// loop's share is answering those requests; with no page open nothing is asked.
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <thread>

#include "server/web/CoordinatorLink.h"
#include "server/web/EventHub.h"
#include "server/web/StateDiff.h"

namespace ribfarm::web {

class EventSampler {
 public:
  static constexpr std::chrono::milliseconds kInterval{250};

  EventSampler(CoordinatorLink& link, EventHub& hub);
  ~EventSampler();

  // An event stream opened (+1) or closed (-1). Opening waits (10 s at most) for a sample
  // begun after it, so what the page then reads from the API is what later events are
  // compared with: nothing changes unseen between the two.
  void watching(int change);

 private:
  void run();
  void sample();

  CoordinatorLink& link_;
  EventHub& hub_;
  StateDiff diff_;
  std::mutex mutex_;
  std::condition_variable wake_;
  int watchers_ = 0;
  uint64_t begun_ = 0, done_ = 0;  // samples begun, and the number of the last one done
  bool wanted_ = false;  // a stream opened: sample now
  bool stop_ = false;
  std::thread thread_;
};

}  // namespace ribfarm::web
