#pragma once
// The web monitor's live events (Server-Sent Events, docs/api.md): each has a rising id, a
// type (job, frame, tile, workers) and its JSON. The hub keeps the latest kKept, so a page that
// reconnects with Last-Event-ID gets what it missed (or, past that, reloads); every event
// stream waits on it for the next.
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace ribfarm::web {

struct Event {
  uint64_t id = 0;
  std::string type;
  nlohmann::json data;
};

// One event as a text/event-stream message.
std::string sseText(const Event& event);

class EventHub {
 public:
  static constexpr size_t kKept = 4096;

  void publish(std::string type, nlohmann::json data);
  // The kept events after id `after`, waiting up to `timeout` while there are none (and the
  // hub is not closed); empty on timeout.
  std::vector<Event> after(uint64_t after, std::chrono::milliseconds timeout);
  uint64_t lastId() const;
  // Wakes every waiter for good: the server is stopping.
  void close();
  bool closed() const;

 private:
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Event> kept_;
  uint64_t lastId_ = 0;
  bool closed_ = false;
};

}  // namespace ribfarm::web
