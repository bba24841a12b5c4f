#include "server/web/ApiJson.h"

#include <algorithm>
#include <climits>

namespace ribfarm::web {
namespace v1 = ribfarm::v1;
using nlohmann::json;

namespace {

json strings(const google::protobuf::RepeatedPtrField<std::string>& texts) {
  json out = json::array();
  for (const std::string& t : texts) out.push_back(t);
  return out;
}

json taskJson(const v1::TaskStatus& t) {
  return {{"id", t.task_id()},
          {"state", t.state()},
          {"crop", {t.crop().xmin(), t.crop().xmax(), t.crop().ymin(), t.crop().ymax()}},
          {"attempts", t.attempts()},
          {"workers", strings(t.workers())},
          {"errors", strings(t.errors())}};
}

json frameJson(const v1::FrameStatus& f) {
  json tasks = json::array();
  for (const v1::TaskStatus& t : f.task_list()) tasks.push_back(taskJson(t));
  return {{"number", f.number()}, {"state", f.state()},         {"tasks", f.tasks()},
          {"tasks_done", f.tasks_done()}, {"files", strings(f.files())}, {"errors", strings(f.errors())},
          {"waiting", f.waiting()}, {"task_list", std::move(tasks)}};
}

}  // namespace

double etaSeconds(const v1::JobStatus& job) {
  const bool going = job.state() == "running" || job.state() == "queued";
  if (!going || job.receiving() || job.tasks_done() <= 0 || job.tasks_done() >= job.tasks_total()) return -1;
  return job.seconds() * double(job.tasks_total() - job.tasks_done()) / double(job.tasks_done());
}

json jobJson(const v1::JobStatus& job) {
  const double progress = job.tasks_total() > 0 ? double(job.tasks_done()) / double(job.tasks_total()) : 0.0;
  const double eta = etaSeconds(job);
  return {{"id", job.job_id()},
          {"name", job.name()},
          {"state", job.state()},
          {"priority", job.priority()},
          {"frames", {{"total", job.frames_total()}, {"done", job.frames_done()}, {"failed", job.frames_failed()},
                      {"expected", job.frames_expected()}}},
          {"tasks", {{"total", job.tasks_total()}, {"done", job.tasks_done()}, {"running", job.tasks_running()}}},
          {"progress", progress},
          {"seconds", job.seconds()},
          {"eta_seconds", eta < 0 ? json(nullptr) : json(eta)},
          {"error", job.error()},
          {"out_dir", job.out_dir()},
          {"video", job.video()},
          {"receiving", job.receiving()}};
}

json jobDetailJson(const v1::JobStatus& job) {
  json out = jobJson(job);
  json frames = json::array();
  for (const v1::FrameStatus& f : job.frames()) frames.push_back(frameJson(f));
  out["frames_list"] = std::move(frames);
  return out;
}

json jobLogJson(const v1::JobStatus& job) {
  json lines = json::array();
  for (size_t at = 0; at < job.log().size();) {
    const size_t end = std::min(job.log().find('\n', at), job.log().size());
    if (end > at) lines.push_back(job.log().substr(at, end - at));
    at = end + 1;
  }
  for (const v1::FrameStatus& f : job.frames())
    for (const std::string& e : f.errors()) lines.push_back("frame " + std::to_string(f.number()) + ": " + e);
  return {{"id", job.job_id()}, {"lines", std::move(lines)}};
}

json workerJson(const v1::WorkerInfo& w) {
  json tasks = json::array();
  for (uint64_t t : w.task_ids()) tasks.push_back(t);
  return {{"id", w.id()},
          {"host", w.host()},
          {"cores", w.cores()},
          {"memory_bytes", w.memory_bytes()},
          {"running", w.running()},
          {"task_ids", std::move(tasks)},
          {"tasks_done", w.tasks_done()},
          {"tasks_failed", w.tasks_failed()},
          {"recent_errors", strings(w.recent_errors())},
          {"idle_seconds", w.idle_seconds()},
          {"task_seconds", w.task_seconds()},
          {"wait_seconds", w.wait_seconds()}};
}

std::variant<v1::JobControl, std::string> parseAction(uint64_t job, const std::string& action, const std::string& body) {
  v1::JobControl c;
  c.set_job_id(job);
  if (action == "pause") c.set_action(v1::JobControl::PAUSE);
  else if (action == "resume") c.set_action(v1::JobControl::RESUME);
  else if (action == "cancel") c.set_action(v1::JobControl::CANCEL);
  else if (action == "retry") c.set_action(v1::JobControl::RETRY_FRAME);
  else if (action == "priority") c.set_action(v1::JobControl::SET_PRIORITY);
  else return "unknown action \"" + action + "\" (pause, resume, cancel, retry, priority)";
  const char* field = action == "retry" ? "frame" : action == "priority" ? "priority" : nullptr;
  if (!field) return c;
  const json parsed = json::parse(body, nullptr, false);
  if (parsed.is_discarded() || !parsed.is_object()) return action + ": the body must be a JSON object such as {\"" + field + "\": 2}";
  auto value = parsed.find(field);
  if (value == parsed.end() || !value->is_number_integer())
    return action + ": the body needs \"" + field + "\", an integer";
  const bool huge = value->is_number_unsigned() && value->get<uint64_t>() > uint64_t(INT_MAX);
  const int64_t n = huge ? int64_t(INT_MAX) + 1 : value->get<int64_t>();
  if (huge || n < INT_MIN || n > INT_MAX) return action + ": \"" + field + "\" " + value->dump() + " is out of range";
  if (action == "retry") c.set_frame(int(n));
  else c.set_priority(int(n));
  return c;
}

}  // namespace ribfarm::web
