// The web monitor of a real coordinator (and worker) on loopback: its JSON API answers from
// the loop, its actions change jobs as `ribfarm` does (and change the priority and retry a
// failed frame, which it adds), its token keeps out whoever lacks it, its thumbnails are
// PNGs of the written frames, and its event stream says what changes.
#include <gtest/gtest.h>
#include <httplib.h>
#include <sys/wait.h>

#include <atomic>
#include <cstdlib>
#include <mutex>
#include <nlohmann/json.hpp>
#include <thread>

#include "proto/CurveKeys.h"
#include "tests/support/farm/FarmHarness.h"

using namespace std::chrono_literals;
using ribfarm::test::FarmHarness;
using nlohmann::json;

namespace {

constexpr const char* kMonitorLine = "ribfarm-coordinator: web monitor on http://127.0.0.1:";

// A frame that renders in milliseconds.
std::string quickFrame(int n) {
  return "FrameBegin " + std::to_string(n) + "\nFormat 64 48 1\nDisplay \"quick" + std::to_string(n) +
         ".tif\" \"file\" \"rgba\"\nProjection \"perspective\" \"fov\" 40\nTranslate 0 0 4\nWorldBegin\n"
         "LightSource \"distantlight\" 1\nSurface \"plastic\"\nColor 1 0.2 0.1\nSphere 1 -1 1 360\nWorldEnd\nFrameEnd\n";
}

json getJson(httplib::Client& http, const std::string& path, int status = 200) {
  auto res = http.Get(path.c_str());
  EXPECT_TRUE(res) << path;
  if (!res) return {};
  EXPECT_EQ(res->status, status) << path << ": " << res->body;
  EXPECT_EQ(res->get_header_value("Content-Type"), "application/json") << path;
  return json::parse(res->body, nullptr, false);
}

json postJson(httplib::Client& http, const std::string& path, const std::string& body, int status) {
  auto res = http.Post(path.c_str(), body, "application/json");
  EXPECT_TRUE(res) << path;
  if (!res) return {};
  EXPECT_EQ(res->status, status) << path << ": " << res->body;
  return json::parse(res->body, nullptr, false);
}

// Whether the event stream so far has a job event saying a job is done.
// The job's end comes first among a sample's events, its frames', tiles' and workers' after it.
bool seenEveryKind(const std::string& stream) {
  for (const char* kind : {"event: workers", "event: tile", "event: frame"})
    if (stream.find(kind) == std::string::npos) return false;
  return true;
}

bool saysJobDone(const std::string& stream) {
  const std::string head = "event: job\ndata: ";
  for (size_t at = stream.find(head); at != std::string::npos; at = stream.find(head, at + 1)) {
    const size_t from = at + head.size(), end = stream.find('\n', from);
    if (end == std::string::npos) break;
    const json event = json::parse(stream.substr(from, end - from), nullptr, false);
    if (event.is_object() && event.value("state", "") == "done") return true;
  }
  return false;
}

}  // namespace

TEST(WebMonitor, TheApiListsJobsAndChangesTheirPriorityAndState) {
  FarmHarness farm;
  farm.startCoordinator({"--http-port", "0"});
  const int port = farm.loggedPort(kMonitorLine);
  ASSERT_GT(port, 0) << farm.coordinatorLog();
  httplib::Client http("127.0.0.1", port);
  EXPECT_EQ(getJson(http, "/api/v1/jobs"), json({{"jobs", json::array()}}));
  EXPECT_EQ(getJson(http, "/api/v1/workers"), json({{"workers", json::array()}}));

  // No worker: the job stays queued while the API changes it.
  const uint64_t id = farm.submit(farm.writeFile("two.rib", quickFrame(1) + quickFrame(2)), farm.dir() + "/out", "2x1");
  ASSERT_NE(id, 0u);
  const std::string job = "/api/v1/jobs/" + std::to_string(id);
  json list = getJson(http, "/api/v1/jobs");
  ASSERT_EQ(list["jobs"].size(), 1u) << list;
  EXPECT_EQ(list["jobs"][0]["id"], id);
  EXPECT_EQ(list["jobs"][0]["state"], "queued");
  EXPECT_EQ(list["jobs"][0]["tasks"]["total"], 4);

  json detail = getJson(http, job);
  ASSERT_EQ(detail["frames_list"].size(), 2u) << detail;
  const json& buckets = detail["frames_list"][0]["task_list"];
  ASSERT_EQ(buckets.size(), 2u) << detail;
  EXPECT_EQ(buckets[0]["state"], "pending");
  EXPECT_EQ(buckets[0]["crop"], json::array({0.0, 0.5, 0.0, 1.0}));
  EXPECT_EQ(buckets[1]["crop"], json::array({0.5, 1.0, 0.0, 1.0}));

  EXPECT_EQ(postJson(http, job + "/priority", R"({"priority": 7})", 200), json({{"ok", true}, {"job", id}}));
  EXPECT_EQ(getJson(http, job)["priority"], 7);
  EXPECT_EQ(postJson(http, job + "/pause", "", 200)["ok"], true);
  EXPECT_EQ(getJson(http, job)["state"], "paused");
  EXPECT_EQ(postJson(http, job + "/resume", "", 200)["ok"], true);
  EXPECT_EQ(getJson(http, job)["state"], "queued");
  EXPECT_EQ(postJson(http, job + "/retry", R"({"frame": 1})", 409)["error"],
            "job " + std::to_string(id) + " frame 1 is pending: only a failed frame is retried");
  EXPECT_EQ(postJson(http, job + "/retry", R"({"frame": 9})", 404)["error"], "job " + std::to_string(id) + " has no frame 9");
  EXPECT_EQ(postJson(http, "/api/v1/jobs/99/pause", "", 404)["error"], "no job 99");
  EXPECT_EQ(postJson(http, job + "/explode", "", 400)["error"],
            "unknown action \"explode\" (pause, resume, cancel, retry, priority)");
  EXPECT_EQ(getJson(http, "/api/v1/jobs/99", 404)["error"], "no job 99");
  auto big = http.Post((job + "/priority").c_str(), std::string(64 * 1024, ' '), "application/json");
  ASSERT_TRUE(big);
  EXPECT_EQ(big->status, 413) << "a body past the bound is not read";

  // The priority is the state store's: `ribfarm status` reads it too.
  auto stored = farm.jobStatus(id);
  ASSERT_TRUE(stored);
  EXPECT_EQ(stored->priority(), 7);
  EXPECT_EQ(postJson(http, job + "/cancel", "", 200)["ok"], true);
  EXPECT_EQ(getJson(http, job)["state"], "cancelled");
  EXPECT_EQ(postJson(http, job + "/pause", "", 409)["error"], "job " + std::to_string(id) + " is already cancelled");
}

TEST(WebMonitor, AWrittenFrameHasAThumbnailAndTheEventStreamFollowsTheJob) {
  FarmHarness farm;
  farm.startCoordinator({"--http-port", "0"});
  const int port = farm.loggedPort(kMonitorLine);
  ASSERT_GT(port, 0) << farm.coordinatorLog();

  // The stream is read on a thread of its own until it has seen the job end and every kind of
  // event.
  std::string stream;
  std::mutex streamMutex;
  std::atomic<bool> ended{false};
  httplib::Client events("127.0.0.1", port);
  events.set_read_timeout(60, 0);
  std::thread reader([&] {
    events.Get("/api/v1/events", [&](const char* data, size_t size) {
      std::lock_guard lock(streamMutex);
      stream.append(data, size);
      return !(saysJobDone(stream) && seenEveryKind(stream));
    });
    ended = true;
  });
  // However the test ends, the stream is closed and its reader joined.
  struct Closer {
    httplib::Client& client;
    std::thread& thread;
    ~Closer() {
      client.stop();
      if (thread.joinable()) thread.join();
    }
  } closer{events, reader};
  // Events start with the stream: the job comes after it is open.
  ASSERT_TRUE(FarmHarness::waitFor([&] {
    std::lock_guard lock(streamMutex);
    return stream.find(": ribfarm events") != std::string::npos;
  }, 30s));
  // The stream carries differences between samples, four a second: the job is seen waiting
  // before a worker comes, so its frame's and tiles' changes are differences the stream shows
  // however fast the render then is (a job that comes and ends within one sample is seen only
  // as its end).
  const uint64_t id = farm.submit(farm.writeFile("one.rib", quickFrame(1)), farm.dir() + "/out", "2x2");
  ASSERT_TRUE(FarmHarness::waitFor([&] {
    std::lock_guard lock(streamMutex);
    return stream.find("\"id\":" + std::to_string(id)) != std::string::npos;
  }, 30s)) << stream;
  farm.startWorker();
  ASSERT_TRUE(farm.waitWorkers(1, 30s));
  auto status = farm.waitJob(id, 60s);
  ASSERT_TRUE(status);
  ASSERT_EQ(status->state(), "done") << farm.coordinatorLog();
  ASSERT_TRUE(FarmHarness::waitFor([&] { return ended.load(); }, 30s)) << [&] {
    std::lock_guard lock(streamMutex);
    return stream;
  }();
  {
    std::lock_guard lock(streamMutex);
    EXPECT_NE(stream.find("event: workers"), std::string::npos) << stream;
    EXPECT_NE(stream.find("event: tile"), std::string::npos) << stream;
    EXPECT_NE(stream.find("event: frame"), std::string::npos) << stream;
    EXPECT_NE(stream.find("\"job\":" + std::to_string(id)), std::string::npos) << stream;
  }

  httplib::Client http("127.0.0.1", port);
  auto png = http.Get(("/api/v1/jobs/" + std::to_string(id) + "/frames/1/thumbnail").c_str());
  ASSERT_TRUE(png);
  ASSERT_EQ(png->status, 200) << png->body;
  EXPECT_EQ(png->get_header_value("Content-Type"), "image/png");
  ASSERT_GT(png->body.size(), 24u);
  EXPECT_EQ(png->body.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  // IHDR: the 64x48 frame as it is (no side past 160), big-endian width and height.
  EXPECT_EQ(png->body.substr(16, 8), std::string("\0\0\0\x40\0\0\0\x30", 8));
  auto missing = http.Get(("/api/v1/jobs/" + std::to_string(id) + "/frames/2/thumbnail").c_str());
  ASSERT_TRUE(missing);
  EXPECT_EQ(missing->status, 404);

  json workers = getJson(http, "/api/v1/workers");
  ASSERT_EQ(workers["workers"].size(), 1u);
  EXPECT_EQ(workers["workers"][0]["tasks_done"], 4);
  auto page = http.Get("/");
  ASSERT_TRUE(page);
  EXPECT_EQ(page->status, 200);
  EXPECT_NE(page->body.find("<script src=\"/monitor.js\""), std::string::npos);
}

TEST(WebMonitor, AFailedFrameIsRetriedWhileItsJobRuns) {
  FarmHarness farm;
  farm.startCoordinator({"--http-port", "0", "--retries", "0"});
  const int port = farm.loggedPort(kMonitorLine);
  ASSERT_GT(port, 0) << farm.coordinatorLog();
  // Frame 1 reads an archive nobody has and fails at once; frame 2 takes its time, so the job
  // is still running when frame 1 is retried. It fails again: the same RIB, a second attempt.
  const std::string slow = "FrameBegin 2\nFormat 480 360 1\nPixelSamples 6 6\nDisplay \"slow.tif\" \"file\" \"rgba\"\n"
                           "Projection \"perspective\" \"fov\" 40\nTranslate 0 0 4\nWorldBegin\n"
                           "LightSource \"distantlight\" 1\nSurface \"plastic\"\nSphere 1 -1 1 360\nWorldEnd\nFrameEnd\n";
  const std::string rib = farm.writeFile("scene.rib", "FrameBegin 1\nFormat 32 24 1\nDisplay \"f.tif\" \"file\" \"rgba\"\n"
                                                      "WorldBegin\nReadArchive \"city.rib\"\nWorldEnd\nFrameEnd\n" + slow);
  httplib::Client http("127.0.0.1", port);
  farm.startWorker();
  ASSERT_TRUE(farm.waitWorkers(1, 30s));
  const uint64_t id = farm.submit(rib, farm.dir() + "/out", "1x1");
  const std::string job = "/api/v1/jobs/" + std::to_string(id);
  ASSERT_TRUE(FarmHarness::waitFor([&] {
    auto s = farm.jobStatus(id);
    return s && s->frames_size() == 2 && s->frames(0).state() == "failed";
  }, 60s));
  json retried = postJson(http, job + "/retry", R"({"frame": 1})", 200);
  EXPECT_EQ(retried["ok"], true) << "frame 2 still renders: " << retried;
  auto status = farm.waitJob(id, 120s);
  ASSERT_TRUE(status);
  EXPECT_EQ(status->state(), "failed");
  json detail = getJson(http, job);
  const json& frame1 = detail["frames_list"][0];
  EXPECT_EQ(frame1["state"], "failed");
  EXPECT_EQ(frame1["task_list"][0]["attempts"], 2) << detail;
  EXPECT_EQ(frame1["task_list"][0]["errors"].size(), 2u) << detail;
  EXPECT_EQ(detail["frames_list"][1]["state"], "done");
  EXPECT_NE(farm.coordinatorLog().find("job " + std::to_string(id) + " frame 1 retried"), std::string::npos);
  json workers = getJson(http, "/api/v1/workers");
  ASSERT_EQ(workers["workers"].size(), 1u);
  ASSERT_EQ(workers["workers"][0]["recent_errors"].size(), 2u) << workers;
  EXPECT_NE(workers["workers"][0]["recent_errors"][0].get<std::string>().find("city.rib"), std::string::npos) << workers;
}

TEST(WebMonitor, WithATokenNothingIsAnsweredWithoutIt) {
  FarmHarness farm;
  const std::string token = "e3b0c44298fc1c149afbf4c8996fb924";
  const std::string file = farm.writeFile("web.token", token + "\n");
  farm.startCoordinator({"--http-port", "0", "--http-token-file", file});
  const int port = farm.loggedPort(kMonitorLine);
  ASSERT_GT(port, 0) << farm.coordinatorLog();
  httplib::Client http("127.0.0.1", port);
  for (const char* path : {"/api/v1/jobs", "/api/v1/workers", "/api/v1/events", "/", "/monitor.js"}) {
    auto res = http.Get(path);
    ASSERT_TRUE(res) << path;
    EXPECT_EQ(res->status, 401) << path;
  }
  auto action = http.Post("/api/v1/jobs/1/cancel", "", "application/json");
  ASSERT_TRUE(action);
  EXPECT_EQ(action->status, 401);
  EXPECT_EQ(json::parse(action->body)["error"],
            "this monitor needs its token: \"Authorization: Bearer TOKEN\", or open /login?token=TOKEN");
  EXPECT_EQ(http.Get("/api/v1/jobs", {{"Authorization", "Bearer " + token}})->status, 200);
  EXPECT_EQ(http.Get("/api/v1/jobs", {{"Authorization", "Bearer " + token + "x"}})->status, 401);
  EXPECT_EQ(http.Get(("/login?token=" + token.substr(1)).c_str())->status, 401);
  auto login = http.Get(("/login?token=" + token).c_str());
  ASSERT_TRUE(login);
  EXPECT_EQ(login->status, 303);
  const std::string cookie = login->get_header_value("Set-Cookie");
  EXPECT_EQ(cookie, "ribfarm_token=" + token + "; Path=/; HttpOnly; SameSite=Strict");
  EXPECT_EQ(http.Get("/", {{"Cookie", "ribfarm_token=" + token}})->status, 200);
}

TEST(WebMonitor, BeyondLoopbackWithoutATokenTheCoordinatorDoesNotStart) {
  FarmHarness farm;
  const pid_t pid = farm.startCoordinator({"--http-port", "0", "--http-host", "0.0.0.0"});
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2) << farm.coordinatorLog();
  EXPECT_NE(farm.coordinatorLog().find("--http-host 0.0.0.0 is reached from other hosts: its API changes jobs, so it "
                                       "needs --http-token-file"),
            std::string::npos)
      << farm.coordinatorLog();
}

TEST(WebMonitor, WithACertificateItServesHttps) {
  FarmHarness farm;
  const std::string cert = farm.dir() + "/cert.pem", key = farm.dir() + "/key.pem";
  const std::string make = "openssl req -x509 -newkey rsa:2048 -nodes -days 1 -subj /CN=127.0.0.1 -keyout " + key +
                           " -out " + cert + " 2>/dev/null";
  ASSERT_EQ(std::system(make.c_str()), 0) << "openssl (deploy/install-deps.sh) makes the test's certificate";
  const std::string token = farm.writeFile("web.token", "0123456789abcdef0123456789abcdef\n");
  farm.startCoordinator({"--http-port", "0", "--http-cert", cert, "--http-key", key, "--http-token-file", token});
  const int port = farm.loggedPort("ribfarm-coordinator: web monitor on https://127.0.0.1:");
  ASSERT_GT(port, 0) << farm.coordinatorLog();
  httplib::SSLClient https("127.0.0.1", port);
  https.enable_server_certificate_verification(false);  // self-signed
  auto jobs = https.Get("/api/v1/jobs", {{"Authorization", "Bearer 0123456789abcdef0123456789abcdef"}});
  ASSERT_TRUE(jobs) << httplib::to_string(jobs.error());
  EXPECT_EQ(jobs->status, 200);
  EXPECT_EQ(jobs->body, R"({"jobs":[]})");
  auto login = https.Get("/login?token=0123456789abcdef0123456789abcdef");
  ASSERT_TRUE(login);
  EXPECT_EQ(login->get_header_value("Set-Cookie"),
            "ribfarm_token=0123456789abcdef0123456789abcdef; Path=/; HttpOnly; SameSite=Strict; Secure");
  httplib::Client plain("127.0.0.1", port);
  auto refused = plain.Get("/api/v1/jobs");
  EXPECT_TRUE(!refused || refused->status != 200) << "plain HTTP on the HTTPS port gets nothing";
}

TEST(WebMonitor, ACertificateThatCannotBeReadStopsTheCoordinatorSayingSo) {
  FarmHarness farm;
  const std::string junk = farm.writeFile("junk.pem", "not a certificate\n");
  const pid_t pid = farm.startCoordinator({"--http-port", "0", "--http-cert", junk, "--http-key", junk});
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 1) << farm.coordinatorLog();
  EXPECT_NE(farm.coordinatorLog().find("--http-cert " + junk + " / --http-key " + junk +
                                       ": not a PEM certificate and its private key (or unreadable)"),
            std::string::npos)
      << farm.coordinatorLog();
}

TEST(WebMonitor, AnswersFromACoordinatorWhoseEndpointNeedsCurve) {
  // The monitor is a client of the loop in-process: CURVE guards the network endpoint, and the
  // monitor needs no key of its own.
  FarmHarness farm("tcp://0.0.0.0:*");
  const std::string coordinator = farm.dir() + "/coordinator", client = farm.dir() + "/client";
  ASSERT_EQ(ribfarm::proto::writeCurveKeyPair(coordinator, ribfarm::proto::generateCurveKeyPair()), "");
  ASSERT_EQ(ribfarm::proto::writeCurveKeyPair(client, ribfarm::proto::generateCurveKeyPair()), "");
  farm.startCoordinator({"--curve-key", coordinator + ".key", "--authorized-keys", client + ".pub", "--http-port", "0"});
  const int port = farm.loggedPort(kMonitorLine);
  ASSERT_GT(port, 0) << farm.coordinatorLog();
  ASSERT_NE(farm.coordinatorLog().find("CURVE on"), std::string::npos) << farm.coordinatorLog();
  httplib::Client http("127.0.0.1", port);
  EXPECT_EQ(getJson(http, "/api/v1/jobs"), json({{"jobs", json::array()}}));
  EXPECT_EQ(postJson(http, "/api/v1/jobs/4/pause", "", 404)["error"], "no job 4");
}
