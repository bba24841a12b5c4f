// The farm's parallel efficiency and recovery, on local farms of real processes:
//  - a multi-frame job and a single-frame job (cut into buckets) on 1 worker, then on 2,
//    each worker rendering with one thread: efficiency = T1 / (2 T2), goal >= 0.9 on 2 cores;
//    with each process's CPU seconds over the job and each worker's time on tasks and idle
//    between them, so a shortfall can be put down to its cause;
//  - time from a worker's death (SIGKILL mid-task) to its task running on another worker,
//    goal <= 5 s (OpenCue's default marks a host down after 300 s);
//  - the main job (frames of the thesis animation, `ribfarm run` as deploy/main-job.sh runs
//    it) on 1 and 2 one-thread local workers against one ribrender process with 1 and 2
//    threads on the same RIB, the four commands in turns, median whole-process wall times:
//    the farm's 1-to-2-worker efficiency over ribrender's own 1-to-2-thread efficiency (the
//    machine's scaling), goal >= 0.98.
//   bench_farm_scaling [--frames N] [--size WxH] [--samples N] [--main-job-frames N] [--runs N]
#include <CLI/CLI.hpp>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <set>
#include <sstream>
#include <thread>
#include <vector>

#include "bench/support/ProcessCpu.h"
#include "bench/support/WholeProcess.h"
#include "client/farmclient/FarmClient.h"
#include "client/farmclient/LocalFarm.h"
#include "scenes/thesis/ThesisScene.h"

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using ribfarm::bench::cpuSeconds;
using ribfarm::farmclient::FarmClient;

namespace {

// The daemons of this build.
const ribfarm::farmclient::FarmPrograms kPrograms{RIBFARM_COORDINATOR_BIN, RIBFARM_WORKER_BIN};

std::string sceneRib(int frames, int width, int height, int samples) {
  std::ostringstream rib;
  rib << "Format " << width << " " << height << " 1\nPixelSamples " << samples << " " << samples
      << "\nProjection \"perspective\" \"fov\" 40\n";
  for (int f = 1; f <= frames; ++f) {
    rib << "FrameBegin " << f << "\nDisplay \"scaling." << f << ".tif\" \"file\" \"rgba\"\nTranslate 0 -0.5 " << 6 + 0.2 * f
        << "\nWorldBegin\nLightSource \"distantlight\" 1\nLightSource \"ambientlight\" 2 \"intensity\" 0.2\n"
        << "Surface \"plastic\"\nPolygon \"P\" [-4 0 -4 4 0 -4 4 0 4 -4 0 4]\n";
    for (int s = 0; s < 12; ++s)
      rib << "AttributeBegin\nTranslate " << -2.75 + 0.5 * s << " " << 0.4 + 0.1 * ((s + f) % 4) << " " << s % 3
          << "\nSphere 0.3 -0.3 0.3 360\nAttributeEnd\n";
    rib << "WorldEnd\nFrameEnd\n";
  }
  return rib.str();
}

ribfarm::v1::JobSubmit job(const std::string& rib, const std::string& out) {
  ribfarm::v1::JobSubmit j;
  j.set_name("scaling");
  j.set_rib(rib);
  j.set_out_dir(out);
  return j;
}

void waitWorkers(FarmClient& client, int n) {
  while (true) {
    auto list = client.workers();
    if (list && list->workers_size() == n) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

bool waitDone(FarmClient& client, uint64_t id) {
  while (true) {
    auto list = client.jobs(id);
    if (list && list->jobs_size()) {
      const std::string& s = list->jobs(0).state();
      if (s == "done") return true;
      if (s == "failed" || s == "cancelled") return false;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

// Where a job's time went on a local farm: its wall time, each process's CPU seconds over
// the job, and what each worker reported of its time on tasks and idle between them.
struct JobTiming {
  double seconds = -1;  // from submission to done; < 0: the job failed
  double coordinatorCpu = 0, clientCpu = 0;
  std::vector<double> workerCpu, taskSeconds, waitSeconds;  // per worker, in farm.workers() order
  double workersCpu() const {
    double sum = 0;
    for (double c : workerCpu) sum += c;
    return sum;
  }
};

// A job on a fresh local farm of `workers` one-thread workers.
JobTiming timeJob(const std::string& rib, int workers, const std::string& out) {
  ribfarm::farmclient::LocalFarm farm(kPrograms, workers, 1, false);
  FarmClient client(farm.endpoint(), std::chrono::seconds(60));
  waitWorkers(client, workers);
  JobTiming timing;
  const std::vector<pid_t> pids = farm.workers();
  const double coordinatorStart = cpuSeconds(farm.coordinator()), clientStart = cpuSeconds(getpid());
  std::vector<double> workerStart;
  for (pid_t pid : pids) workerStart.push_back(cpuSeconds(pid));
  auto start = Clock::now();
  auto reply = client.submit(job(rib, out));
  if (!reply || !reply->error().empty() || !waitDone(client, reply->job_id())) return timing;
  timing.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  timing.coordinatorCpu = cpuSeconds(farm.coordinator()) - coordinatorStart;
  timing.clientCpu = cpuSeconds(getpid()) - clientStart;
  for (size_t i = 0; i < pids.size(); ++i) timing.workerCpu.push_back(cpuSeconds(pids[i]) - workerStart[i]);
  timing.taskSeconds.assign(pids.size(), 0);
  timing.waitSeconds.assign(pids.size(), 0);
  if (auto list = client.workers())
    for (const auto& w : list->workers()) {
      const size_t i = size_t(std::stoi(w.host().substr(6)));  // LocalFarm names them local-I
      timing.taskSeconds[i] = w.task_seconds();
      timing.waitSeconds[i] = w.wait_seconds();
    }
  return timing;
}

void printTiming(const char* label, const JobTiming& t) {
  std::printf("  %s: %.2f s; CPU s: coordinator %.2f, this client %.2f, workers", label, t.seconds, t.coordinatorCpu,
              t.clientCpu);
  for (size_t i = 0; i < t.workerCpu.size(); ++i)
    std::printf(" %.2f (on tasks %.2f, idle between tasks %.2f)", t.workerCpu[i], t.taskSeconds[i], t.waitSeconds[i]);
  std::printf("\n");
}

// Seconds from SIGKILL of the worker holding a task to that task leased to the other worker.
double timeRecovery(const std::string& rib, const std::string& out) {
  ribfarm::farmclient::LocalFarm farm(kPrograms, 2, 1, false);
  FarmClient client(farm.endpoint(), std::chrono::seconds(60));
  waitWorkers(client, 2);
  auto reply = client.submit(job(rib, out));
  if (!reply || !reply->error().empty()) return -1;
  // The first worker in the list holding a task is the victim; its pid is in its name.
  uint64_t task = 0;
  std::string victim;
  // Tasks too short to be seen leased leave nothing to time.
  const auto giveUp = Clock::now() + std::chrono::seconds(60);
  while (!task) {
    if (Clock::now() > giveUp) return -1;
    auto list = client.workers();
    if (list)
      for (const auto& w : list->workers())
        if (w.task_ids_size()) {
          task = w.task_ids(0);
          victim = w.id();
          break;
        }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  auto list = client.workers();
  pid_t pid = 0;
  for (const auto& w : list->workers())
    if (w.id() == victim) {
      // LocalFarm names its workers local-I, in the order of farm.workers().
      pid = farm.workers()[size_t(std::stoi(w.host().substr(6)))];
    }
  kill(pid, SIGKILL);
  auto killed = Clock::now();
  while (Clock::now() < killed + std::chrono::seconds(60)) {
    auto now = client.workers();
    if (now)
      for (const auto& w : now->workers())
        if (w.id() != victim)
          for (uint64_t t : w.task_ids())
            if (t == task) return std::chrono::duration<double>(Clock::now() - killed).count();
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return -1;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// The main job's scaling against ribrender's on the same machine, in the same minutes: false
// when a command failed.
bool mainJobScaling(const std::string& dir, int frames, int runs) {
  ribfarm::thesis::SceneOptions options;
  options.frames = frames;
  options.outputDir = dir + "/thesis";
  const auto scene = ribfarm::thesis::writeThesisScene(options);
  struct Command {
    const char* name;
    std::vector<std::string> argv;
    std::vector<double> seconds;
  };
  const std::string& rib = scene.animationPath;
  std::vector<Command> commands{
      {"farm, 1 worker", {RIBFARM_BIN, "run", rib, "--workers", "1", "-t", "1", "-o", dir + "/farm1"}, {}},
      {"farm, 2 workers", {RIBFARM_BIN, "run", rib, "--workers", "2", "-t", "1", "-o", dir + "/farm2"}, {}},
      {"ribrender -t 1", {RIBRENDER_BIN, "-t", "1", "-o", dir + "/render1", rib}, {}},
      {"ribrender -t 2", {RIBRENDER_BIN, "-t", "2", "-o", dir + "/render2", rib}, {}}};
  for (int r = 0; r < runs; ++r)
    for (Command& c : commands) {
      const ribfarm::bench::ProcessRun run = ribfarm::bench::runProcess(c.argv);
      if (run.status != 0) {
        std::fprintf(stderr, "bench_farm_scaling: main job: %s failed\n", c.name);
        return false;
      }
      c.seconds.push_back(run.seconds);
    }
  std::printf("main job: %d frames of the thesis animation (%dx%d), median of %d runs in turns:\n", frames, options.width,
              options.height, runs);
  for (const Command& c : commands) std::printf("  %-16s %.2f s\n", c.name, median(c.seconds));
  const double farm = median(commands[0].seconds) / (2 * median(commands[1].seconds));
  const double render = median(commands[2].seconds) / (2 * median(commands[3].seconds));
  std::printf("  farm 1-to-2-worker efficiency %.3f, ribrender 1-to-2-thread efficiency %.3f, farm / ribrender %.3f "
              "(goal >= 0.98)\n",
              farm, render, farm / render);
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"bench_farm_scaling: parallel efficiency of 1 vs 2 workers, and recovery from a worker's death"};
  int frames = 8, samples = 4, mainJobFrames = 4, runs = 3;
  std::string size = "240x180";
  app.add_option("--frames", frames, "frames of the multi-frame job")->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--size", size, "frame size WxH")->capture_default_str();
  app.add_option("--samples", samples, "pixel samples per axis")->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--main-job-frames", mainJobFrames, "thesis frames of the main job's comparison (0: not run)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--runs", runs, "runs of each main-job command; the median is reported")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  int width = 0, height = 0;
  if (std::sscanf(size.c_str(), "%dx%d", &width, &height) != 2 || width < 1 || height < 1) {
    std::fprintf(stderr, "bench_farm_scaling: --size \"%s\" is not WxH\n", size.c_str());
    return 2;
  }
  const std::string dir = "/tmp/ribfarm-bench-scaling-" + std::to_string(getpid());
  fs::create_directories(dir);
  std::printf("cores: %u (the efficiency goal assumes 2 otherwise idle cores)\n", std::thread::hardware_concurrency());

  const std::string animation = sceneRib(frames, width, height, samples);
  const std::string still = sceneRib(1, width * 2, height * 2, samples);
  for (const auto& [name, rib] : {std::pair{"multi-frame", animation}, std::pair{"single-frame bucketed", still}}) {
    const JobTiming t1 = timeJob(rib, 1, dir + "/one");
    const JobTiming t2 = timeJob(rib, 2, dir + "/two");
    if (t1.seconds < 0 || t2.seconds < 0) {
      std::fprintf(stderr, "bench_farm_scaling: the %s job failed\n", name);
      return 1;
    }
    // The CPU figure holds under load from other processes: the work the workers did for the
    // job with 1 against 2 of them (1.0: splitting it cost them nothing).
    std::printf("%s job: 1 worker %.2f s, 2 workers %.2f s, efficiency %.2f (goal >= 0.9); worker CPU %.2f s vs %.2f s, "
                "CPU efficiency %.2f\n",
                name, t1.seconds, t2.seconds, t1.seconds / (2 * t2.seconds), t1.workersCpu(), t2.workersCpu(),
                t1.workersCpu() / t2.workersCpu());
    printTiming("1 worker", t1);
    printTiming("2 workers", t2);
  }
  double recovery = timeRecovery(sceneRib(4, width, height, samples * 2), dir + "/recovery");
  if (recovery < 0)
    std::printf("worker death to its task running elsewhere: not measured (no task was seen leased, or it never ran "
                "elsewhere, within 60 s)\n");
  else
    std::printf("worker death to its task running elsewhere: %.2f s (goal <= 5 s; heartbeat 1 s, lost after 3)\n", recovery);
  const bool mainJob = mainJobFrames == 0 || mainJobScaling(dir + "/main-job", mainJobFrames, runs);
  fs::remove_all(dir);
  return mainJob ? 0 : 1;
}
