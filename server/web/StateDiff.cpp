#include "server/web/StateDiff.h"

#include "server/web/ApiJson.h"

namespace ribfarm::web {
namespace v1 = ribfarm::v1;
using nlohmann::json;

std::vector<Change> StateDiff::jobs(const v1::JobList& list, std::vector<uint64_t>& changedJobs) {
  std::vector<Change> out;
  for (const v1::JobStatus& j : list.jobs()) {
    json shown = jobJson(j);
    json compared = shown;
    compared.erase("seconds");  // time passes every sample; it is sent with a change
    compared.erase("eta_seconds");
    std::string key = compared.dump();
    std::string& known = jobs_[j.job_id()];
    if (known == key) continue;
    known = std::move(key);
    changedJobs.push_back(j.job_id());
    if (!first_) out.push_back({"job", std::move(shown)});
  }
  return out;
}

std::vector<Change> StateDiff::job(const v1::JobStatus& detail) {
  std::vector<Change> out;
  const uint64_t id = detail.job_id();
  for (const v1::FrameStatus& f : detail.frames()) {
    std::string key = f.state() + " " + std::to_string(f.tasks_done()) + " " + std::to_string(f.files_size());
    std::string& known = frames_[id][f.number()];
    if (known != key) {
      known = std::move(key);
      if (!first_)
        out.push_back({"frame", {{"job", id}, {"frame", f.number()}, {"state", f.state()}, {"tasks", f.tasks()},
                                 {"tasks_done", f.tasks_done()}, {"files", f.files_size()}}});
    }
    for (const v1::TaskStatus& t : f.task_list()) {
      std::string& state = tasks_[id][t.task_id()];
      if (state == t.state()) continue;
      const bool unseen = state.empty();
      state = t.state();
      if (first_ || (unseen && t.state() == "pending")) continue;
      out.push_back({"tile", {{"job", id}, {"frame", f.number()}, {"task", t.task_id()}, {"state", t.state()},
                              {"crop", {t.crop().xmin(), t.crop().xmax(), t.crop().ymin(), t.crop().ymax()}},
                              {"attempts", t.attempts()}}});
    }
  }
  return out;
}

std::vector<Change> StateDiff::workers(const v1::WorkerList& list) {
  json all = json::array();
  for (const v1::WorkerInfo& w : list.workers()) all.push_back(workerJson(w));
  json compared = all;
  for (json& w : compared) w.erase("idle_seconds");
  std::string key = compared.dump();
  if (key == workers_) return {};
  workers_ = std::move(key);
  if (first_) return {};
  return {{"workers", {{"workers", std::move(all)}}}};
}

}  // namespace ribfarm::web
