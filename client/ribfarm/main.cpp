// ribfarm: the render farm's command line.
//   ribfarm run FILE [-o DIR|VIDEO] [--workers N]      a local farm for one job, then exits
//   ribfarm submit FILE|- [--name] [--priority] [--frames] [--buckets auto|CxR] [--out DIR] [--video FILE] [--wait]
//   ribfarm status [JOB] | watch JOB | logs JOB [FRAME] | cancel|pause|resume JOB | workers
//   ribfarm stream [FILE|-] [--host H] [--port P]     raw RIB to the coordinator's RIB port
//   ribfarm fetch JOB -o DIR                           a job's frames and video from the coordinator
//   ribfarm encode FRAMES... -o FILE                   frames into a video
//   ribfarm keygen [-o NAME]                           a CURVE key pair: NAME.key, NAME.pub
// With --coordinator-key and --key (or $RIBFARM_COORDINATOR_KEY and $RIBFARM_KEY) requests
// go over CURVE.
// Exit codes (docs/operations.md): 0 done, 1 a job failed or was cancelled (or a request was
// refused), 2 bad usage or input, 3 the coordinator did not answer, 4 it refused the keys, 5
// CURVE on one side only, 130/143 interrupted (run).
#include <CLI/CLI.hpp>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>

#include "client/farmclient/FarmClient.h"
#include "client/farmclient/JobFetch.h"
#include "client/farmclient/JobWatch.h"
#include "client/farmclient/JsonOutput.h"
#include "client/farmclient/KeygenCommand.h"
#include "client/farmclient/LocalFarm.h"
#include "proto/Endpoint.h"
#include "renderer/cli/CommandLine.h"
#include "video/EncodeCommand.h"

namespace v1 = ribfarm::v1;
namespace fs = std::filesystem;
using ribfarm::farmclient::FarmClient;
using ribfarm::cli::kExitCurveMismatch;
using ribfarm::cli::kExitFailed;
using ribfarm::cli::kExitKeysRefused;
using ribfarm::cli::kExitOk;
using ribfarm::cli::kExitUnreachable;
using ribfarm::cli::kExitUsage;

namespace {

// Ctrl-C or SIGTERM during `ribfarm run`: stop watching, so the local farm is taken down.
std::atomic<bool> interrupted{false};
volatile std::sig_atomic_t interruptSignal = 0;
void onInterrupt(int signal) {
  interruptSignal = signal;
  interrupted = true;
}

// Why the coordinator gave no reply: nothing listening, keys refused, CURVE required, or
// (after the timeout) no answer; the keys' two cases have exit codes of their own, since
// no retry mends them.
int unreachable(const FarmClient& client) {
  const ribfarm::proto::ConnectFailure& failure = client.failure();
  if (!interrupted) {
    std::fprintf(stderr, "ribfarm: %s\n",
                 failure.message.empty() ? ("the coordinator at " + client.endpoint() + " does not answer").c_str()
                                         : failure.message.c_str());
  }
  switch (failure.kind) {
    case ribfarm::proto::ConnectFailure::kKeysRefused: return kExitKeysRefused;
    case ribfarm::proto::ConnectFailure::kCurveRequired:
    case ribfarm::proto::ConnectFailure::kCurveUnexpected: return kExitCurveMismatch;
    default: return kExitUnreachable;
  }
}

void printJson(const google::protobuf::Message& m) { std::printf("%s\n", ribfarm::farmclient::jsonText(m).c_str()); }

bool isVideoName(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  return ext == ".mp4" || ext == ".avi" || ext == ".mkv" || ext == ".mov";
}

struct SubmitOptions {
  std::string file = "-", name, frames, buckets = "auto", out, video;
  int priority = 0;
  std::optional<int> retries;  // unset: the coordinator's --retries
  double maxTaskSeconds = 0;
};

void addSubmitOptions(CLI::App* cmd, SubmitOptions& o) {
  cmd->add_option("--name", o.name, "job name (default: the file name)");
  cmd->add_option("--priority", o.priority, "higher runs first");
  cmd->add_option("--frames", o.frames, "frames to render, e.g. 1-20,25");
  cmd->add_option("--buckets", o.buckets, "auto, or COLUMNSxROWS tiles per frame (1x1: whole frames)")->capture_default_str();
  cmd->add_option("--retries", o.retries, "attempts per task after the first; 0: none (default: the coordinator's)")->check(CLI::NonNegativeNumber);
  cmd->add_option("--max-task-seconds", o.maxTaskSeconds, "wall time of one task attempt (default: the coordinator's)")
      ->check(CLI::PositiveNumber);
}

// Submits and returns the job id, or an exit code (negated) on failure.
int64_t submitJob(FarmClient& client, const SubmitOptions& o, bool json) {
  ribfarm::farmclient::JobSource source = ribfarm::farmclient::readJobSource(o.file);
  if (!source.error.empty()) {
    std::fprintf(stderr, "ribfarm: %s\n", source.error.c_str());
    return -kExitUsage;
  }
  v1::JobSubmit job;
  job.set_name(o.name.empty() ? fs::path(source.sourceName).filename().string() : o.name);
  job.set_priority(o.priority);
  job.set_frames(o.frames);
  job.set_buckets(o.buckets);
  job.set_out_dir(fs::absolute(o.out.empty() ? fs::path(".") : fs::path(o.out)).lexically_normal().string());
  job.set_video(o.video.empty() ? std::string() : fs::absolute(o.video).string());
  job.set_source_name(source.sourceName);
  if (o.retries) job.set_retries(*o.retries);
  job.set_max_task_seconds(o.maxTaskSeconds);
  job.set_rib(std::move(source.rib));
  for (auto& [path, data] : source.files) {
    v1::AttachedFile* f = job.add_files();
    f->set_path(path);
    f->set_data(std::move(data));
  }
  auto reply = client.submit(job);
  if (!reply) return -unreachable(client);
  if (json) printJson(*reply);
  if (!reply->error().empty()) {
    std::fprintf(stderr, "ribfarm: job %llu failed: %s\n", static_cast<unsigned long long>(reply->job_id()),
                 reply->error().c_str());
    return -kExitFailed;
  }
  if (!json) std::printf("job %llu submitted\n", static_cast<unsigned long long>(reply->job_id()));
  return int64_t(reply->job_id());
}

int finalCode(const v1::JobStatus& j) { return j.state() == "done" ? kExitOk : kExitFailed; }

int waitJob(FarmClient& client, uint64_t id, bool json) {
  auto final = ribfarm::farmclient::watchJob(client, id, json);
  if (!final) return unreachable(client);
  if (json) printJson(*final);
  else ribfarm::farmclient::printJob(*final, final->state() != "done");
  return finalCode(*final);
}

// `ribfarm run`: a local farm for one job. Frames go to DIR (or next to a video, in
// NAME_frames/); the coordinator appends each to the video as soon as the frames before it
// are written.
int runLocal(SubmitOptions o, const std::string& output, int workers, int threads, bool verbose, bool json) {
  std::string video;
  if (isVideoName(output)) {
    video = output;
    fs::path p(output);
    o.out = (p.parent_path() / (p.stem().string() + "_frames")).string();
    o.video = video;
  } else {
    o.out = output;
  }
  // From here a signal only sets `interrupted`, so the local farm is always taken down.
  std::signal(SIGINT, onInterrupt);
  std::signal(SIGTERM, onInterrupt);
  ribfarm::farmclient::LocalFarm farm(ribfarm::farmclient::findFarmPrograms(), workers, threads, verbose);
  FarmClient client(farm.endpoint());
  // A signal may come during the submission too: its request then ends unanswered.
  const int64_t id = interrupted ? 0 : submitJob(client, o, json);
  std::optional<v1::JobStatus> final;
  if (id > 0) final = ribfarm::farmclient::watchJob(client, uint64_t(id), json, &interrupted);
  if (interrupted) {
    std::fprintf(stderr, "ribfarm: interrupted; stopping the local farm\n");
    return ribfarm::cli::exitForSignal(interruptSignal);
  }
  if (id < 0) return int(-id);
  if (!final) return unreachable(client);
  if (json) printJson(*final);
  else ribfarm::farmclient::printJob(*final, true);
  if (ribfarm::farmclient::stuck(*final))
    std::fprintf(stderr, "ribfarm: the local farm ends with the job; run it again once that is fixed\n");
  if (final->state() != "done") return kExitFailed;
  if (!video.empty() && !json) std::printf("video %s: %d frames\n", video.c_str(), final->frames_size());
  return kExitOk;
}

struct StreamOptions {
  std::string file = "-", host = "127.0.0.1", tokenFile;
  int port = 7371;
};

// What the command line asks for: each option's value, and the subcommands, to tell which
// one was given.
struct Invocation {
  std::string endpoint = "tcp://127.0.0.1:7370", coordinatorKey, ownKey;
  bool json = false;
  SubmitOptions submit;
  bool wait = false;
  SubmitOptions run;
  std::string runOutput = ".";
  int workers = 2, threads = 0;
  bool verbose = false;
  uint64_t job = 0;
  int frame = -1;
  StreamOptions stream;
  std::string fetchDir = ".";
  struct {
    CLI::App *submit, *run, *status, *watch, *logs, *cancel, *pause, *resume, *workers, *stream, *fetch;
  } command{};
};

void addConnectionOptions(CLI::App& app, Invocation& in) {
  app.add_option("-c,--coordinator", in.endpoint,
                 "the coordinator's endpoint, or several coordinators' A,B of which one leads (or $RIBFARM_COORDINATOR)")
      ->envname("RIBFARM_COORDINATOR")
      ->transform(ribfarm::proto::endpointListOption())
      ->capture_default_str();
  app.add_flag("--json", in.json, "print replies as JSON for scripts");
  app.add_option("--coordinator-key", in.coordinatorKey, "the coordinator's CURVE public key file (or $RIBFARM_COORDINATOR_KEY)")
      ->envname("RIBFARM_COORDINATOR_KEY");
  app.add_option("--key", in.ownKey, "this client's CURVE secret key file (or $RIBFARM_KEY)")->envname("RIBFARM_KEY");
}

void addSubmitCommands(CLI::App& app, Invocation& in) {
  auto* submit = in.command.submit = app.add_subcommand("submit", "submit a RIB file (or - for standard input) as a job");
  submit->add_option("file", in.submit.file, "RIB file, or -")->required();
  addSubmitOptions(submit, in.submit);
  submit->add_option("--out", in.submit.out, "directory for the frames (relative Display names)");
  submit->add_option("--video", in.submit.video, "video file the frames are appended to, in order");
  submit->add_flag("--wait", in.wait, "follow the job until it ends; the exit code tells how it ended");

  auto* run = in.command.run = app.add_subcommand("run", "render a RIB file on a local farm started for it, then exit");
  run->add_option("file", in.run.file, "RIB file, or -")->required();
  addSubmitOptions(run, in.run);
  run->add_option("-o,--output", in.runOutput, "directory for the frames, or a video file (.mp4, .avi, .mkv)")->capture_default_str();
  run->add_option("-w,--workers", in.workers, "local workers")->check(CLI::PositiveNumber)->capture_default_str();
  run->add_option("-t,--threads", in.threads, "render threads per worker (default: the cores shared out)")->check(CLI::NonNegativeNumber);
  run->add_flag("-v,--verbose", in.verbose, "show the coordinator's and workers' logs");
}

void addJobCommands(CLI::App& app, Invocation& in) {
  auto& command = in.command;
  command.status = app.add_subcommand("status", "every job, or one job with its frames");
  command.status->add_option("job", in.job, "job id");
  command.watch = app.add_subcommand("watch", "follow a job until it ends");
  command.watch->add_option("job", in.job, "job id")->required();
  command.logs = app.add_subcommand("logs", "a job's diagnostics and each failed attempt's error");
  command.logs->add_option("job", in.job, "job id")->required();
  command.logs->add_option("frame", in.frame, "only this frame");
  command.cancel = app.add_subcommand("cancel", "cancel a job");
  command.pause = app.add_subcommand("pause", "start no more tasks of a job");
  command.resume = app.add_subcommand("resume", "let a paused job go on");
  for (auto* c : {command.cancel, command.pause, command.resume}) c->add_option("job", in.job, "job id")->required();
  command.workers = app.add_subcommand("workers", "the workers and what they run");
}

void addTransferCommands(CLI::App& app, Invocation& in) {
  auto* stream = in.command.stream =
      app.add_subcommand("stream", "send raw RIB (standard input by default) to the coordinator's RIB port");
  stream->add_option("file", in.stream.file, "RIB file, or -")->capture_default_str();
  stream->add_option("--host", in.stream.host, "the coordinator's host")->capture_default_str();
  stream->add_option("--port", in.stream.port, "its RIB port (ribfarm-coordinator --rib-port)")->capture_default_str();
  stream->add_option("--token-file", in.stream.tokenFile, "a file holding the RIB port's token (--rib-token-file)");
  auto* fetch = in.command.fetch = app.add_subcommand("fetch", "copy a job's frames and video from the coordinator into a directory");
  fetch->add_option("job", in.job, "job id")->required();
  fetch->add_option("-o,--output", in.fetchDir, "directory for the files")->capture_default_str();
}

// `ribfarm stream`: the RIB, after the token when there is one, to the coordinator's RIB port.
int streamCommand(const StreamOptions& o) {
  ribfarm::farmclient::JobSource source = ribfarm::farmclient::readJobSource(o.file);
  if (!source.error.empty()) {
    std::fprintf(stderr, "ribfarm: %s\n", source.error.c_str());
    return kExitUsage;
  }
  if (!o.tokenFile.empty()) {
    std::ifstream in(o.tokenFile);
    std::string token;
    if (!std::getline(in, token) || token.empty()) {
      std::fprintf(stderr, "ribfarm: --token-file %s: cannot be read\n", o.tokenFile.c_str());
      return kExitUsage;
    }
    source.rib = "##ribfarm-token " + token + "\n" + source.rib;
  }
  std::string error;
  auto answer = ribfarm::farmclient::streamRib(o.host, o.port, source.rib, error);
  if (!answer) {
    std::fprintf(stderr, "ribfarm: %s\n", error.c_str());
    return kExitUnreachable;
  }
  // The RIB port answers "job N ..." or "error: ..."; anything else (nothing, a ZeroMQ
  // greeting) is another service.
  if (answer->rfind("job ", 0) != 0 && answer->rfind("error: ", 0) != 0) {
    std::fprintf(stderr, "ribfarm: %s:%d gave no RIB port's answer: is it the coordinator's --rib-port?\n", o.host.c_str(),
                 o.port);
    return kExitUnreachable;
  }
  std::printf("%s\n", answer->c_str());
  return answer->find(" submitted") != std::string::npos ? kExitOk : kExitFailed;
}

// Puts the client on CURVE when both key files are given; an exit code when they do not go
// together or cannot be read.
std::optional<int> useKeys(FarmClient& client, const std::string& coordinatorKey, const std::string& ownKey) {
  if (coordinatorKey.empty() != ownKey.empty()) {
    std::fprintf(stderr, "ribfarm: --coordinator-key and --key go together\n");
    return kExitUsage;
  }
  if (coordinatorKey.empty()) return std::nullopt;
  std::string error;
  auto keys = ribfarm::proto::loadCurveClientKeys(coordinatorKey, ownKey, error);
  if (!keys) {
    std::fprintf(stderr, "ribfarm: %s\n", error.c_str());
    return kExitUsage;
  }
  client.useCurve(*keys);
  return std::nullopt;
}

// A job's log, its error and each failed attempt's (of one frame when `frame` is not -1).
void printLogs(const v1::JobStatus& j, int frame) {
  if (!j.log().empty()) std::printf("%s", j.log().c_str());
  if (!j.error().empty()) std::printf("error: %s\n", j.error().c_str());
  for (const v1::FrameStatus& f : j.frames())
    if (frame < 0 || f.number() == frame)
      for (const std::string& e : f.errors()) std::printf("frame %d: %s\n", f.number(), e.c_str());
}

// `ribfarm status` and `ribfarm logs`: every job (job 0) or one.
int showJobs(FarmClient& client, uint64_t job, bool logs, int frame, bool json) {
  auto list = client.jobs(job);
  if (!list) return unreachable(client);
  if (job != 0 && list->jobs_size() == 0) {
    std::fprintf(stderr, "ribfarm: no job %llu\n", static_cast<unsigned long long>(job));
    return kExitFailed;
  }
  if (json) {
    printJson(*list);
    return kExitOk;
  }
  for (const v1::JobStatus& j : list->jobs()) {
    if (logs) printLogs(j, frame);
    else ribfarm::farmclient::printJob(j, job != 0);
  }
  return kExitOk;
}

int controlJob(FarmClient& client, uint64_t job, v1::JobControl::Action action, bool json) {
  auto reply = client.control(job, action);
  if (!reply) return unreachable(client);
  if (json) printJson(*reply);
  if (!reply->ok()) {
    std::fprintf(stderr, "ribfarm: %s\n", reply->error().c_str());
    return kExitFailed;
  }
  return kExitOk;
}

int fetchCommand(FarmClient& client, uint64_t job, const std::string& dir) {
  auto fetched = ribfarm::farmclient::fetchJob(client, job, dir);
  for (const std::string& f : fetched.files) std::printf("%s\n", f.c_str());
  if (fetched.unreachable) return unreachable(client);
  if (!fetched.error.empty()) {
    std::fprintf(stderr, "ribfarm: %s\n", fetched.error.c_str());
    return kExitFailed;
  }
  return kExitOk;
}

int showWorkers(FarmClient& client, bool json) {
  auto list = client.workers();
  if (!list) return unreachable(client);
  if (json) {
    printJson(*list);
    return kExitOk;
  }
  for (const v1::WorkerInfo& w : list->workers())
    std::printf("%s %s: %u cores, %u running, %llu done, %llu failed, last heard %.1f s ago\n", w.id().c_str(),
                w.host().c_str(), w.cores(), w.running(), static_cast<unsigned long long>(w.tasks_done()),
                static_cast<unsigned long long>(w.tasks_failed()), w.idle_seconds());
  return kExitOk;
}

// The subcommands that talk to a running coordinator.
int coordinatorCommand(const Invocation& in) {
  FarmClient client(in.endpoint);
  if (auto code = useKeys(client, in.coordinatorKey, in.ownKey)) return *code;
  const auto& command = in.command;
  if (command.submit->parsed()) {
    int64_t id = submitJob(client, in.submit, in.json);
    if (id < 0) return int(-id);
    return in.wait ? waitJob(client, uint64_t(id), in.json) : kExitOk;
  }
  if (command.watch->parsed()) return waitJob(client, in.job, in.json);
  if (command.status->parsed() || command.logs->parsed())
    return showJobs(client, in.job, command.logs->parsed(), in.frame, in.json);
  if (command.cancel->parsed()) return controlJob(client, in.job, v1::JobControl::CANCEL, in.json);
  if (command.pause->parsed()) return controlJob(client, in.job, v1::JobControl::PAUSE, in.json);
  if (command.resume->parsed()) return controlJob(client, in.job, v1::JobControl::RESUME, in.json);
  if (command.fetch->parsed()) return fetchCommand(client, in.job, in.fetchDir);
  if (command.workers->parsed()) return showWorkers(client, in.json);
  return kExitOk;  // encode and keygen ran in their callbacks
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"ribfarm: submit RenderMan RIB to a render farm, or render it on a local one"};
  app.require_subcommand(1);
  // The common options may follow the subcommand too (`ribfarm workers --json`).
  app.fallthrough();
  Invocation in;
  addConnectionOptions(app, in);
  addSubmitCommands(app, in);
  addJobCommands(app, in);
  addTransferCommands(app, in);
  ribfarm::video::addEncodeCommand(app);
  ribfarm::farmclient::addKeygenCommand(app);

  if (auto code = ribfarm::cli::parse(app, argc, argv)) return *code;

  if (in.command.run->parsed()) {
    try {
      return runLocal(in.run, in.runOutput, in.workers, in.threads, in.verbose, in.json);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "ribfarm: %s\n", e.what());
      return kExitFailed;
    }
  }
  if (in.command.stream->parsed()) return streamCommand(in.stream);
  return coordinatorCommand(in);
}
