// The web monitor's parts without sockets: the API's JSON from the protocol's answers, the
// actions read from their requests, the events a change between two samples makes, the
// token check, and the event hub.
#include <gtest/gtest.h>

#include "server/web/ApiJson.h"
#include "server/web/EventHub.h"
#include "server/web/StateDiff.h"
#include "server/web/WebAuth.h"
#include "server/web/WebSettings.h"

#include <filesystem>
#include <fstream>

using namespace ribfarm::web;
namespace v1 = ribfarm::v1;
using nlohmann::json;

namespace {

v1::JobStatus job(uint64_t id, const std::string& state, int tasksDone, int tasksTotal, double seconds) {
  v1::JobStatus j;
  j.set_job_id(id);
  j.set_name("shot <b>&\"1\"");
  j.set_state(state);
  j.set_priority(2);
  j.set_frames_total(4);
  j.set_frames_done(1);
  j.set_tasks_total(tasksTotal);
  j.set_tasks_done(tasksDone);
  j.set_tasks_running(1);
  j.set_seconds(seconds);
  return j;
}

v1::FrameStatus* frame(v1::JobStatus& j, int number, const std::string& state, int done) {
  v1::FrameStatus* f = j.add_frames();
  f->set_number(number);
  f->set_state(state);
  f->set_tasks(2);
  f->set_tasks_done(done);
  return f;
}

v1::TaskStatus* task(v1::FrameStatus& f, uint64_t id, const std::string& state, float x0, float x1) {
  v1::TaskStatus* t = f.add_task_list();
  t->set_task_id(id);
  t->set_state(state);
  t->mutable_crop()->set_xmin(x0);
  t->mutable_crop()->set_xmax(x1);
  t->mutable_crop()->set_ymin(0);
  t->mutable_crop()->set_ymax(1);
  t->set_attempts(1);
  return t;
}

}  // namespace

TEST(WebApiJson, AJobShowsItsProgressAndTheTimeLeftAtItsPace) {
  const json j = jobJson(job(7, "running", 3, 12, 30));
  EXPECT_EQ(j["id"], 7);
  EXPECT_EQ(j["name"], "shot <b>&\"1\"") << "texts pass as they are: the page escapes what it shows";
  EXPECT_EQ(j["state"], "running");
  EXPECT_DOUBLE_EQ(j["progress"].get<double>(), 0.25);
  EXPECT_DOUBLE_EQ(j["eta_seconds"].get<double>(), 90) << "9 tasks left at 10 s a task";
  EXPECT_EQ(j["frames"]["total"], 4);
  EXPECT_EQ(j["tasks"]["running"], 1);
  EXPECT_EQ(j["priority"], 2);
}

TEST(WebApiJson, NoTimeLeftIsGuessedWithoutAPace) {
  EXPECT_TRUE(jobJson(job(1, "running", 0, 12, 30))["eta_seconds"].is_null()) << "no task done yet";
  EXPECT_TRUE(jobJson(job(1, "paused", 3, 12, 30))["eta_seconds"].is_null());
  EXPECT_TRUE(jobJson(job(1, "done", 12, 12, 30))["eta_seconds"].is_null());
  v1::JobStatus streaming = job(1, "running", 3, 12, 30);
  streaming.set_receiving(true);
  EXPECT_TRUE(jobJson(streaming)["eta_seconds"].is_null()) << "more frames may come";
  EXPECT_DOUBLE_EQ(jobJson(job(1, "queued", 0, 0, 5))["progress"].get<double>(), 0) << "no tasks yet: no division";
}

TEST(WebApiJson, AJobsDetailHasItsFramesTasksAndAttempts) {
  v1::JobStatus j = job(3, "running", 1, 2, 4);
  v1::FrameStatus* f = frame(j, 5, "running", 1);
  f->add_files("/out/f5.tif");
  task(*f, 11, "done", 0, 0.5);
  v1::TaskStatus* t = task(*f, 12, "running", 0.5, 1);
  t->add_workers("worker r1 (ab)");
  t->add_errors("worker r2 (cd): cannot open \"x.tex\"");
  t->set_attempts(2);
  const json d = jobDetailJson(j);
  ASSERT_EQ(d["frames_list"].size(), 1u);
  const json& fj = d["frames_list"][0];
  EXPECT_EQ(fj["number"], 5);
  EXPECT_EQ(fj["files"], json::array({"/out/f5.tif"}));
  ASSERT_EQ(fj["task_list"].size(), 2u);
  EXPECT_EQ(fj["task_list"][1]["id"], 12);
  EXPECT_EQ(fj["task_list"][1]["crop"], json::array({0.5, 1.0, 0.0, 1.0}));
  EXPECT_EQ(fj["task_list"][1]["attempts"], 2);
  EXPECT_EQ(fj["task_list"][1]["workers"], json::array({"worker r1 (ab)"}));
  EXPECT_EQ(fj["task_list"][1]["errors"][0], "worker r2 (cd): cannot open \"x.tex\"");
}

TEST(WebApiJson, TheLogIsTheIntakeThenEachFramesErrors) {
  v1::JobStatus j = job(3, "running", 1, 2, 4);
  j.set_log("scene.rib:3: warning one\nscene.rib:9: warning two\n");
  frame(j, 2, "failed", 0)->add_errors("task 8: worker r1 (ab): scene.rib:4: ReadArchive: cannot find archive");
  const json log = jobLogJson(j);
  EXPECT_EQ(log["lines"], json::array({"scene.rib:3: warning one", "scene.rib:9: warning two",
                                       "frame 2: task 8: worker r1 (ab): scene.rib:4: ReadArchive: cannot find archive"}));
}

TEST(WebApiJson, AWorkerShowsItsTasksAndRecentFailures) {
  v1::WorkerInfo w;
  w.set_id("ab12");
  w.set_host("render1");
  w.set_cores(16);
  w.add_task_ids(40);
  w.set_running(1);
  w.set_tasks_failed(3);
  w.add_recent_errors("cannot open \"x.tex\"");
  const json j = workerJson(w);
  EXPECT_EQ(j["host"], "render1");
  EXPECT_EQ(j["cores"], 16);
  EXPECT_EQ(j["task_ids"], json::array({40}));
  EXPECT_EQ(j["tasks_failed"], 3);
  EXPECT_EQ(j["recent_errors"], json::array({"cannot open \"x.tex\""}));
}

TEST(WebApiJson, ActionsAreReadFromTheirPathAndBody) {
  auto pause = parseAction(4, "pause", "");
  ASSERT_TRUE(std::holds_alternative<v1::JobControl>(pause));
  EXPECT_EQ(std::get<v1::JobControl>(pause).action(), v1::JobControl::PAUSE);
  EXPECT_EQ(std::get<v1::JobControl>(pause).job_id(), 4u);
  EXPECT_EQ(std::get<v1::JobControl>(parseAction(4, "resume", "")).action(), v1::JobControl::RESUME);
  EXPECT_EQ(std::get<v1::JobControl>(parseAction(4, "cancel", "{}")).action(), v1::JobControl::CANCEL);
  auto retry = parseAction(4, "retry", R"({"frame": 12})");
  ASSERT_TRUE(std::holds_alternative<v1::JobControl>(retry));
  EXPECT_EQ(std::get<v1::JobControl>(retry).action(), v1::JobControl::RETRY_FRAME);
  EXPECT_EQ(std::get<v1::JobControl>(retry).frame(), 12);
  auto priority = parseAction(4, "priority", R"({"priority": -3})");
  ASSERT_TRUE(std::holds_alternative<v1::JobControl>(priority));
  EXPECT_EQ(std::get<v1::JobControl>(priority).action(), v1::JobControl::SET_PRIORITY);
  EXPECT_EQ(std::get<v1::JobControl>(priority).priority(), -3);
}

TEST(WebApiJson, AMalformedActionIsRefusedSayingWhy) {
  EXPECT_EQ(std::get<std::string>(parseAction(4, "explode", "")),
            "unknown action \"explode\" (pause, resume, cancel, retry, priority)");
  EXPECT_EQ(std::get<std::string>(parseAction(4, "retry", "")),
            "retry: the body must be a JSON object such as {\"frame\": 2}");
  EXPECT_EQ(std::get<std::string>(parseAction(4, "retry", "[1]")),
            "retry: the body must be a JSON object such as {\"frame\": 2}");
  EXPECT_EQ(std::get<std::string>(parseAction(4, "retry", R"({"frame": "2"})")), "retry: the body needs \"frame\", an integer");
  EXPECT_EQ(std::get<std::string>(parseAction(4, "priority", R"({"priority": 1.5})")),
            "priority: the body needs \"priority\", an integer");
  EXPECT_EQ(std::get<std::string>(parseAction(4, "priority", R"({"priority": 4294967296})")),
            "priority: \"priority\" 4294967296 is out of range");
  EXPECT_EQ(std::get<std::string>(parseAction(4, "priority", R"({"priority": -4294967296})")),
            "priority: \"priority\" -4294967296 is out of range");
}

TEST(WebStateDiff, TheFirstSampleSaysNothingThenChangesBecomeEvents) {
  StateDiff diff;
  v1::JobList list;
  *list.add_jobs() = job(1, "running", 1, 4, 10);
  std::vector<uint64_t> changed;
  EXPECT_TRUE(diff.jobs(list, changed).empty());
  EXPECT_EQ(changed, std::vector<uint64_t>{1}) << "its frames are read for the next comparison";
  diff.sampled();

  list.mutable_jobs(0)->set_seconds(11);  // only time passed
  changed.clear();
  EXPECT_TRUE(diff.jobs(list, changed).empty());
  EXPECT_TRUE(changed.empty());

  list.mutable_jobs(0)->set_tasks_done(2);
  auto events = diff.jobs(list, changed);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].type, "job");
  EXPECT_EQ(events[0].data["tasks"]["done"], 2);
  EXPECT_EQ(events[0].data["seconds"], 11);
  EXPECT_EQ(changed, std::vector<uint64_t>{1});
}

TEST(WebStateDiff, ABucketThatChangesStateIsATileEventAndItsFrameAFrameEvent) {
  StateDiff diff;
  v1::JobStatus j = job(1, "running", 0, 2, 1);
  v1::FrameStatus* f = frame(j, 1, "running", 0);
  task(*f, 10, "running", 0, 0.5);
  task(*f, 11, "pending", 0.5, 1);
  EXPECT_TRUE(diff.job(j).empty());
  diff.sampled();

  f->mutable_task_list(0)->set_state("done");
  f->set_tasks_done(1);
  auto events = diff.job(j);
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].type, "frame");
  EXPECT_EQ(events[0].data["tasks_done"], 1);
  EXPECT_EQ(events[1].type, "tile");
  EXPECT_EQ(events[1].data["task"], 10);
  EXPECT_EQ(events[1].data["state"], "done");
  EXPECT_EQ(events[1].data["crop"], json::array({0.0, 0.5, 0.0, 1.0}));
  EXPECT_TRUE(diff.job(j).empty()) << "nothing changed since";

  // A new frame's pending buckets are what the page reads with it; a bucket already running is news.
  v1::FrameStatus* next = frame(j, 2, "pending", 0);
  task(*next, 12, "pending", 0, 1);
  task(*next, 13, "running", 0, 1);
  events = diff.job(j);
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].type, "frame");
  EXPECT_EQ(events[1].data["task"], 13);
}

TEST(WebStateDiff, WorkersAreAnEventWhenMoreThanTheirIdleTimeChanged) {
  StateDiff diff;
  v1::WorkerList list;
  v1::WorkerInfo* w = list.add_workers();
  w->set_id("ab");
  w->set_host("r1");
  EXPECT_TRUE(diff.workers(list).empty());
  diff.sampled();
  w->set_idle_seconds(0.7);
  EXPECT_TRUE(diff.workers(list).empty());
  w->add_task_ids(9);
  auto events = diff.workers(list);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].type, "workers");
  EXPECT_EQ(events[0].data["workers"][0]["task_ids"], json::array({9}));
  list.clear_workers();
  EXPECT_EQ(diff.workers(list).size(), 1u) << "a worker that left";
}

TEST(WebAuth, WithoutATokenEveryRequestIsLetIn) {
  WebAuth open(std::nullopt);
  EXPECT_FALSE(open.required());
  EXPECT_TRUE(open.allows("", ""));
}

TEST(WebAuth, TheTokenComesAsBearerOrAsTheLoginCookie) {
  WebAuth auth(std::string("0123456789abcdef0123"));
  EXPECT_TRUE(auth.required());
  EXPECT_FALSE(auth.allows("", ""));
  EXPECT_TRUE(auth.allows("Bearer 0123456789abcdef0123", ""));
  EXPECT_FALSE(auth.allows("Bearer 0123456789abcdef012", "")) << "a prefix is not the token";
  EXPECT_FALSE(auth.allows("Bearer 0123456789abcdef01234", ""));
  EXPECT_FALSE(auth.allows("Basic 0123456789abcdef0123", ""));
  EXPECT_TRUE(auth.allows("", "theme=dark; ribfarm_token=0123456789abcdef0123"));
  EXPECT_FALSE(auth.allows("", "ribfarm_token=wrong; theme=dark"));
  EXPECT_FALSE(auth.allows("", "xribfarm_token=0123456789abcdef0123"));
  EXPECT_EQ(auth.cookie(false), "ribfarm_token=0123456789abcdef0123; Path=/; HttpOnly; SameSite=Strict");
  EXPECT_EQ(auth.cookie(true), "ribfarm_token=0123456789abcdef0123; Path=/; HttpOnly; SameSite=Strict; Secure");
}

TEST(WebSettings, BeyondLoopbackTheMonitorNeedsAToken) {
  std::string error;
  WebSettings s;
  EXPECT_FALSE(webToken(s, error));
  EXPECT_EQ(error, "") << "loopback needs none";
  s.host = "0.0.0.0";
  EXPECT_FALSE(webToken(s, error));
  EXPECT_EQ(error, "--http-host 0.0.0.0 is reached from other hosts: its API changes jobs, so it needs --http-token-file");
  const std::string file = testing::TempDir() + "web_token";
  std::ofstream(file) << "short\n";
  s.tokenFile = file;
  EXPECT_FALSE(webToken(s, error));
  EXPECT_NE(error.find("a token of 16 characters or more"), std::string::npos) << error;
  std::ofstream(file) << "0123456789abcdef0123\r\n";
  auto token = webToken(s, error);
  ASSERT_TRUE(token) << error;
  EXPECT_EQ(*token, "0123456789abcdef0123");
  s.certFile = "cert.pem";
  EXPECT_FALSE(webToken(s, error));
  EXPECT_EQ(error, "--http-cert and --http-key go together (the certificate and its private key, PEM files)");
  s.tokenFile = testing::TempDir() + "no_such_token";
  s.certFile.clear();
  EXPECT_FALSE(webToken(s, error));
  EXPECT_EQ(error, "--http-token-file " + s.tokenFile + ": cannot be read");
  std::filesystem::remove(file);
}

TEST(WebEventHub, AStreamGetsTheEventsAfterItsLastAndTheHubKeepsABoundedTail) {
  EventHub hub;
  hub.publish("job", {{"id", 1}});
  hub.publish("tile", {{"task", 2}});
  auto events = hub.after(1, std::chrono::milliseconds(0));
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].id, 2u);
  EXPECT_EQ(sseText(events[0]), "id: 2\nevent: tile\ndata: {\"task\":2}\n\n");
  EXPECT_TRUE(hub.after(2, std::chrono::milliseconds(0)).empty());
  hub.publish("job", {{"name", "two\nlines"}});
  EXPECT_EQ(sseText(hub.after(2, std::chrono::milliseconds(0))[0]), "id: 3\nevent: job\ndata: {\"name\":\"two\\nlines\"}\n\n")
      << "a newline in a text stays inside its data line";
  for (size_t n = 0; n < EventHub::kKept + 10; ++n) hub.publish("tile", {{"n", n}});
  events = hub.after(0, std::chrono::milliseconds(0));
  EXPECT_EQ(events.size(), EventHub::kKept);
  EXPECT_EQ(events.back().id, hub.lastId());
  hub.close();
  EXPECT_TRUE(hub.closed());
  EXPECT_TRUE(hub.after(hub.lastId(), std::chrono::hours(1)).empty()) << "a closed hub keeps no stream waiting";
}
