#include "server/web/EventSampler.h"

#include <map>
#include <string>

namespace ribfarm::web {
namespace v1 = ribfarm::v1;

EventSampler::EventSampler(CoordinatorLink& link, EventHub& hub) : link_(link), hub_(hub), thread_([this] { run(); }) {}

EventSampler::~EventSampler() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

void EventSampler::watching(int change) {
  std::unique_lock lock(mutex_);
  watchers_ += change;
  const uint64_t next = begun_ + 1;
  wanted_ = change > 0;
  wake_.notify_all();
  if (change > 0) wake_.wait_for(lock, std::chrono::seconds(10), [&] { return stop_ || done_ >= next; });
}

void EventSampler::run() {
  std::unique_lock lock(mutex_);
  while (!stop_) {
    wake_.wait(lock, [&] { return stop_ || watchers_ > 0; });
    if (stop_) break;
    const uint64_t number = ++begun_;
    wanted_ = false;
    lock.unlock();
    sample();
    lock.lock();
    done_ = number;
    wake_.notify_all();
    // The next sample after the interval, or at once for a stream that waits for one.
    wake_.wait_for(lock, kInterval, [&] { return stop_ || wanted_; });
  }
}

void EventSampler::sample() {
  v1::Envelope ask;
  ask.mutable_status();
  auto jobs = link_.ask(ask);
  if (!jobs || !jobs->has_jobs()) return;
  std::vector<uint64_t> changed;
  std::vector<Change> changes = diff_.jobs(jobs->jobs(), changed);
  std::map<uint64_t, std::string> states;
  for (const v1::JobStatus& j : jobs->jobs().jobs()) states[j.job_id()] = j.state();
  const auto finished = [](const std::string& s) { return s == "done" || s == "failed" || s == "cancelled"; };
  for (uint64_t id : changed) {
    // The first sample reads no job that has ended: a farm's history is not read back from
    // the database because a page opened.
    if (diff_.first() && finished(states[id])) continue;
    v1::Envelope one;
    one.mutable_status()->set_job_id(id);
    one.mutable_status()->set_tasks(true);
    auto detail = link_.ask(one);
    if (!detail || !detail->has_jobs() || detail->jobs().jobs_size() != 1) continue;
    const v1::JobStatus& job = detail->jobs().jobs(0);
    for (Change& c : diff_.job(job)) changes.push_back(std::move(c));
    if (finished(job.state())) diff_.forget(id);
  }
  v1::Envelope list;
  list.mutable_list_workers();
  if (auto workers = link_.ask(list); workers && workers->has_workers())
    for (Change& c : diff_.workers(workers->workers())) changes.push_back(std::move(c));
  diff_.sampled();
  for (Change& c : changes) hub_.publish(std::move(c.type), std::move(c.data));
}

}  // namespace ribfarm::web
