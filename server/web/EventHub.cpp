#include "server/web/EventHub.h"

namespace ribfarm::web {

std::string sseText(const Event& event) {
  // dump() writes one line: newlines inside texts are escaped, so "data:" holds it all.
  return "id: " + std::to_string(event.id) + "\nevent: " + event.type + "\ndata: " +
         event.data.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n\n";
}

void EventHub::publish(std::string type, nlohmann::json data) {
  {
    std::lock_guard lock(mutex_);
    kept_.push_back({++lastId_, std::move(type), std::move(data)});
    if (kept_.size() > kKept) kept_.pop_front();
  }
  changed_.notify_all();
}

std::vector<Event> EventHub::after(uint64_t after, std::chrono::milliseconds timeout) {
  std::unique_lock lock(mutex_);
  changed_.wait_for(lock, timeout, [&] { return closed_ || lastId_ > after; });
  std::vector<Event> out;
  for (const Event& e : kept_)
    if (e.id > after) out.push_back(e);
  return out;
}

uint64_t EventHub::lastId() const {
  std::lock_guard lock(mutex_);
  return lastId_;
}

void EventHub::close() {
  {
    std::lock_guard lock(mutex_);
    closed_ = true;
  }
  changed_.notify_all();
}

bool EventHub::closed() const {
  std::lock_guard lock(mutex_);
  return closed_;
}

}  // namespace ribfarm::web
