#include "server/Coordinator.h"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <set>

#include "farm/BlobHash.h"
#include "server/CrashReports.h"
#include "renderer/image/CropWindow.h"
#include "server/FrameAssembler.h"
#include "video/VideoError.h"
#include "server/FrameOutputs.h"
#include "server/FrameTiling.h"
#include "renderer/display/ImageWriter.h"
#include "server/JobControls.h"
#include "server/JobIntake.h"
#include "farm/JobPaths.h"
#include "server/JobStatusReport.h"
#include "server/JobSubmission.h"
#include "server/JobVideo.h"
#include "server/MessageLimits.h"
#include "renderer/image/RenderedImage.h"
#include "proto/SecureRandom.h"
#include "farm/StorageFault.h"
#include "server/StoragePause.h"
#include "server/TaskResults.h"
#include "farm/TileCodec.h"
#include "proto/Wire.h"

namespace ribfarm::server {
namespace fs = std::filesystem;
namespace v1 = ribfarm::v1;

namespace {

// libzmq numbers a ROUTER's peers from rand(), which it never seeds: every coordinator would
// give out the same routing ids, and a peer that named the next ones in advance would abort
// it (Wire.cpp). Seeded, the ids cannot be foretold; the coordinator never shows them.
zmq::socket_t routerSocket(zmq::context_t& context) {
  std::srand(proto::randomNumber());
  return zmq::socket_t(context, zmq::socket_type::router);
}

// A job's output directory and its video's are made at intake, so a path that cannot be one
// (a plain file on the way, no permission) fails the job at once instead of pausing it at
// its first frame.
std::string outputDirectoryError(const JobRecord& job) {
  const std::pair<std::string, fs::path> dirs[] = {{"output directory", job.outDir},
                                                   {"video " + job.video + ": directory", fs::path(job.video).parent_path()}};
  for (const auto& [what, dir] : dirs) {
    if (dir.empty()) continue;
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (!ec && access(dir.c_str(), W_OK) != 0) ec.assign(errno, std::generic_category());
    if (ec) return what + " " + dir.string() + ": cannot be written: " + ec.message();
  }
  return {};
}

// The output roots a coordinator is given; none: --stream-out's directory, else ".".
std::vector<std::string> rootsOf(const CoordinatorSettings& s) {
  if (!s.outputRoots.empty()) return s.outputRoots;
  return {s.streamOutDir.empty() ? std::string(".") : s.streamOutDir};
}

// --stream-out resolved inside the roots (its default: the first root).
std::string streamOutOf(const CoordinatorSettings& s, const OutputRoots& roots) {
  if (s.streamOutDir.empty()) return roots.roots().front().string();
  std::string resolved;
  const std::string error = roots.resolve(s.streamOutDir, "--stream-out", resolved);
  if (!error.empty()) throw std::runtime_error(error);
  return resolved;
}

}  // namespace

Coordinator::Coordinator(CoordinatorSettings settings, const LeaderLease* lease)
    : settings_(std::move(settings)),
      lease_(lease),
      epoch_(lease ? lease->epoch() : 0),
      roots_(rootsOf(settings_)),
      stateLock_(lease ? nullptr : std::make_unique<farm::DirectoryLock>(settings_.stateDir)),
      store_(std::make_unique<StateStore>(settings_.stateDatabase.empty() ? settings_.stateDir + "/state.sqlite"
                                                                         : settings_.stateDatabase,
                                          lease ? lease->holder() : "ribfarm-coordinator")),
      blobs_(std::make_unique<farm::BlobStore>(settings_.stateDir + "/blobs")),
      tileDir_(settings_.stateDir + "/tiles"),
      scheduler_(SchedulerSettings{settings_.retries, 3, store_->maxLeaseId() + 1}),
      router_(routerSocket(context_)),
      workers_(std::chrono::duration<double>(proto::kHeartbeatInterval).count(), proto::kHeartbeatLiveness, steadySeconds()),
      streams_(settings_.limits) {
  settings_.streamOutDir = streamOutOf(settings_, roots_);
  fs::create_directories(tileDir_);
  router_.set(zmq::sockopt::linger, 0);
  router_.set(zmq::sockopt::sndhwm, 0);
  router_.set(zmq::sockopt::rcvhwm, 0);
  // A message larger than any submission or result within the limits drops its connection
  // before it is read into memory; a submission within it gets the limit's error at intake.
  router_.set(zmq::sockopt::maxmsgsize, int64_t(largestMessage(settings_.limits)));
  // A fleet connecting at once (its start, this coordinator's restart) is accepted without
  // SYN retries: past ZeroMQ's 100 pending connections the kernel drops them, and each retry
  // waits twice as long, 30 s and more for some (the kernel caps this at somaxconn).
  router_.set(zmq::sockopt::backlog, 4096);
  auth_ = secureRouter(context_, router_, settings_.endpoint, settings_.curve, [this](const std::string& l) { log(l); });
  inprocPeers_ = "inproc-" + farm::hexOf(proto::randomBytes(16)) + "-";
  router_.bind(kInprocEndpoint);
  router_.bind(settings_.endpoint);  // last: endpoint() says it
  if (settings_.ribPort >= 0)
    ribPort_ = std::make_unique<RawRibListener>(settings_.ribHost, settings_.ribPort, settings_.limits.ribBytes,
                                                settings_.ribAccess, [this](const std::string& l) { log(l); });
  if (settings_.metricsPort >= 0)
    metrics_ = std::make_unique<MetricsServer>(settings_.metricsHost, settings_.metricsPort, counters_);
  counters_.leader = 1;
  counters_.leaderEpoch = epoch_;
  counters_.takeovers = lease ? lease->takeovers() : 0;
  restore();
}

Coordinator::~Coordinator() = default;

double Coordinator::steadySeconds() { return std::chrono::duration<double>(Clock::now().time_since_epoch()).count(); }

double Coordinator::epochSeconds() { return double(std::time(nullptr)); }

std::string Coordinator::endpoint() const { return router_.get(zmq::sockopt::last_endpoint); }

std::string Coordinator::stateName() const {
  return settings_.stateDatabase.empty() ? settings_.stateDir : store_->name() + ", files in " + settings_.stateDir;
}

void Coordinator::log(const std::string& line) const {
  if (settings_.verbose) std::fprintf(stderr, "ribfarm-coordinator: %s\n", line.c_str());
}

// ---- restart ----

void Coordinator::checkEpoch() {
  if (!lease_) return;
  const uint64_t stored = store_->leaderEpoch();
  if (stored != epoch_ || !leading())
    throw LeadershipLost("the leader lease is epoch " + std::to_string(stored) + " now, not this coordinator's " +
                         std::to_string(epoch_));
}

void Coordinator::restore() {
  if (lease_ && !leading()) throw LeadershipLost("the leader lease went before the state was loaded");
  store_->begin();
  store_->expireRunningAttempts(UINT64_MAX, "the coordinator restarted during the attempt");
  load();
  const size_t resumed = book_.jobs().size();  // only unfinished jobs are loaded
  for (auto& entry : book_.jobs()) {
    JobEntry& job = entry.second;
    for (auto& frameEntry : job.frames) frameTaskDone(job, frameEntry.second);
    for (auto& frameEntry : job.frames) takeProducedInputs(job, frameEntry.second);
    if (job.record.receiving) {
      // Its RIB connection ended with the coordinator: the rest of the scene is not coming,
      // and a job of part of a scene is not what the sender asked for. It fails as a stream
      // cut short does; the frames written stay.
      job.record.receiving = false;
      failJob(job, "its RIB stream " + job.record.sourceName + " was cut off by a coordinator restart after " +
                       std::to_string(job.frames.size()) + " frame(s) had arrived; the frames written stay; send "
                       "the scene again");
      continue;
    }
    updateJobState(job);
  }
  checkEpoch();
  store_->commit();
  if (resumed) log("restored " + std::to_string(resumed) + " unfinished job(s)");
}

void Coordinator::load() {
  for (JobRecord& r : store_->jobs()) {
    if (r.finished()) continue;  // read back when asked for (CoordinatorFinishedJobs.cpp)
    JobEntry& job = readStoredJob(std::move(r), book_);
    scheduler_.addJob(job.record.id, job.record.priority, job.record.retries);
    if (job.record.state == JobState::Paused) scheduler_.setJobState(job.record.id, JobRunState::Paused);
    for (auto& [number, frame] : job.frames) {
      frame.offer.ParseFromString(frame.record.task);
      if (auto rib = blobs_->get(frame.offer.rib().hash())) frame.outputs = frameOutputs(*rib, job.record.sourceName);
      const bool waiting = !missingInputs(frame).empty();  // its tasks are queued once it has them
      for (TaskId id : frame.tasks) {
        TaskRecord& task = book_.task(id)->record;
        // A done task whose tile is gone (the frame was written, or the tile never landed) is
        // rendered again unless its frame is written.
        if (task.state == TaskState::Done && frame.record.state == FrameState::Pending && !fs::exists(task.tile))
          task.state = TaskState::Pending;
        if (task.state == TaskState::Pending && frame.record.state == FrameState::Pending && !waiting)
          scheduler_.addTask(task.id, job.record.id, task.attempts);
      }
    }
  }
}

// ---- event loop ----

void Coordinator::run(const std::atomic<bool>& stop) {
  while (!stop.load() && leading()) {
    zmq::pollitem_t item{router_.handle(), 0, ZMQ_POLLIN, 0};
    if (!proto::pollFor(&item, 1, std::chrono::milliseconds(100)) && !(ribPort_ && ribPort_->pending())) continue;
    std::string requester;  // the client whose request is being handled
    try {
      store_->begin();
      if (staleLeasesBelow_)
        store_->expireRunningAttempts(staleLeasesBelow_, "the coordinator dropped the lease when its storage failed");
      // A bounded batch per turn, so heartbeats and dispatch keep their pace under load.
      for (int n = 0; n < 4096; ++n) {
        std::string dropped;
        auto in = proto::receiveEnvelope(router_, true, &dropped,
                                        [this](const std::string& peer, std::string_view bytes) { return oversized(peer, bytes); },
                                        inprocPeers_);
        for (auto& [peer, head, why] : oversizedResults_) result(peer, head, why);
        oversizedResults_.clear();
        if (!in) {
          if (!dropped.empty()) logDropped(dropped);
          if (!(router_.get(zmq::sockopt::events) & ZMQ_POLLIN)) break;
          continue;
        }
        const bool changesJobs = in->envelope.has_submit() || in->envelope.has_control();
        if (changesJobs) requester = in->peer;
        handle(in->peer, in->envelope);
        if (changesJobs) requester.clear();
      }
      takeStreams();
      dispatch();
      heartbeat();
      counters_.pendingTasks = scheduler_.pendingTasks();
      counters_.runningTasks = scheduler_.runningTasks();
      counters_.workers = workers_.size();
      checkEpoch();
      store_->commit();
      if (!leading()) {  // the lease went while the turn ran: its answers are another leader's to give
        log("the leader lease went during a turn: its answers are not sent");
        return;
      }
      staleLeasesBelow_ = 0;
      streamsCommitted();
      forgetFinishedJobs();
      counters_.jobsInMemory = book_.jobs().size();
      counters_.tasksInMemory = book_.tasks().size();
      sendOutbox();
    } catch (const farm::StorageFault& e) {
      storageFailed(e.what(), requester);
    } catch (const LeadershipLost& e) {
      store_->rollback();
      log("stops leading, the turn rolled back: " + std::string(e.what()));
      return;
    }
  }
}

void Coordinator::logDropped(const std::string& why) {
  const auto now = Clock::now();
  if (now - droppedLogged_ < std::chrono::seconds(1)) {
    ++droppedSince_;
    return;
  }
  log("dropped a message: " + why +
      (droppedSince_ ? " (" + std::to_string(droppedSince_) + " more dropped since the last such line)" : std::string()));
  droppedLogged_ = now;
  droppedSince_ = 0;
}

// Answers wait for the turn's commit: nothing is promised (a job accepted, a lease handed
// out) that a failed commit would take back.
void Coordinator::reply(const std::string& peer, v1::Envelope e) { outbox_.emplace_back(peer, std::move(e)); }

void Coordinator::revoke(const Lease& lease, const std::string& why) {
  v1::Envelope e;
  e.mutable_revoked()->set_lease_id(lease.leaseId);
  e.mutable_revoked()->set_reason(why);
  reply(lease.worker, std::move(e));
}

void Coordinator::sendOutbox() {
  for (auto& [peer, e] : outbox_) proto::sendEnvelope(router_, std::move(e), peer);
  outbox_.clear();
}

void Coordinator::handle(const std::string& peer, const v1::Envelope& e) {
  workers_.heard(peer, steadySeconds());
  const bool known = workers_.has(peer);
  switch (e.body_case()) {
    case v1::Envelope::kHello: hello(peer, e.hello()); return;
    case v1::Envelope::kResult: result(peer, e.result()); break;
    case v1::Envelope::kBlobRequest: blobs(peer, e.blob_request()); break;
    case v1::Envelope::kHeartbeat: break;
    case v1::Envelope::kGoodbye:
      if (known) workerLeft(peer, e.goodbye().reason());
      return;
    case v1::Envelope::kSubmit: submit(peer, e.submit()); return;
    case v1::Envelope::kControl: control(peer, e.control()); return;
    case v1::Envelope::kFetch: fetch(peer, e.fetch()); return;
    case v1::Envelope::kStatus: reply(peer, jobsStatus(e.status().job_id(), e.status().tasks())); return;
    case v1::Envelope::kListWorkers: {
      v1::Envelope out;
      *out.mutable_workers() = workers_.list(scheduler_, steadySeconds());
      reply(peer, std::move(out));
      return;
    }
    default: return;
  }
  // A worker message from a peer we do not know: it was declared lost, or we restarted.
  if (!known) {
    v1::Envelope out;
    out.mutable_reconnect()->set_reason("unknown worker: say hello again");
    reply(peer, std::move(out));
  }
}

// ---- workers ----

void Coordinator::hello(const std::string& peer, const v1::WorkerHello& h) {
  if (workers_.has(peer)) loseWorker(peer, "said hello again");
  const WorkerSession& w = workers_.join(peer, h, farm::hexOf(proto::randomBytes(8)), steadySeconds());
  scheduler_.addWorker(peer, int(w.hello.slots()));
  log("worker " + w.hello.host() + " (" + w.id + ") joined: " + std::to_string(h.cores()) + " cores, " +
      std::to_string(w.hello.slots()) + " slots, version " + w.hello.version());
  if (h.has_crashed()) taskKilledWorker(peer, h.crashed());
}

void Coordinator::taskKilledWorker(const std::string& peer, const v1::TaskCrash& crash) {
  const std::string what = killedWorkerText(crash.signal());
  for (const Lease& lease : scheduler_.liveLeases(crash.task_id())) {
    if (lease.leaseId != crash.lease_id() || lease.token != crash.fencing_token() || lease.secret != crash.lease_token())
      continue;
    const std::string dead = lease.worker;
    const std::string error = workers_.name(dead) + ": " + what;
    const Verdict v = scheduler_.complete(lease, false, steadySeconds());
    ++counters_.tasksFailed;
    store_->finishAttempt(lease.leaseId, AttemptOutcome::Failed, error);
    log("task " + std::to_string(lease.task) + ": " + error);
    if (TaskEntry* t = book_.task(lease.task)) {
      t->errors.push_back(error);
      if (v.kind == Verdict::Failed) taskFailed(*t, error);
    }
    if (dead != peer && workers_.has(dead)) loseWorker(dead, "was restarted after a " + what);
    return;
  }
  // The dead session was given up on first ("stopped answering"): its attempt's error is
  // rewritten, and its job's when that error became the job's.
  const std::optional<LostLease> lost = lostLeases_.claim(crash);
  if (!lost) return;
  const LostLease& l = *lost;
  const std::string error = l.name + ": " + what;
  store_->finishAttempt(crash.lease_id(), AttemptOutcome::Lost, error);
  log("task " + std::to_string(l.task) + ": " + error);
  if (TaskEntry* t = book_.task(l.task))
    for (std::string& e : t->errors)
      if (e == l.error) e = error;
  JobEntry* job = book_.job(l.job);
  std::optional<JobRecord> stored = job ? std::optional<JobRecord>(job->record) : store_->job(l.job);
  if (!stored) return;
  auto rewritten = rewrittenJobError(stored->error, l.error, error);
  if (!rewritten) return;
  stored->error = std::move(*rewritten);
  if (job) job->record.error = stored->error;
  store_->updateJob(*stored);
}

void Coordinator::loseWorker(const std::string& peer, const std::string& why) {
  const std::string name = workers_.name(peer);
  for (const Scheduler::Lost& lost : scheduler_.removeWorker(peer)) {
    const std::string error = name + " " + why;
    ++counters_.tasksFailed;
    store_->finishAttempt(lost.lease.leaseId, AttemptOutcome::Lost, error);
    lostLeases_.add(lost.lease.leaseId, {lost.lease.secret, lost.lease.task, lost.lease.job, name, error});
    TaskEntry* t = book_.task(lost.lease.task);
    if (!t) continue;
    t->errors.push_back(error);
    if (lost.verdict.kind == Verdict::Failed) taskFailed(*t, error);
    log("task " + std::to_string(lost.lease.task) + " requeued: " + error);
  }
  workers_.leave(peer);
}

void Coordinator::endFrame(FrameEntry& frame, FrameState state, TaskState taskState) {
  frame.record.state = state;
  store_->updateFrame(frame.record);
  for (TaskId id : frame.tasks) {
    TaskRecord& task = book_.task(id)->record;
    if (task.state != TaskState::Pending) continue;
    task.state = taskState;
    store_->updateTask(task);
  }
}

void Coordinator::workerLeft(const std::string& peer, const std::string& reason) {
  const std::string name = workers_.name(peer);
  log(name + " left: " + proto::utf8Text(reason));
  for (const Scheduler::Lost& lost : scheduler_.removeWorker(peer, false)) {
    store_->finishAttempt(lost.lease.leaseId, AttemptOutcome::Lost, name + " left (" + proto::utf8Text(reason) + ")");
    log("task " + std::to_string(lost.lease.task) + " requeued: " + name + " left");
  }
  workers_.leave(peer);
}

void Coordinator::heartbeat() {
  const double now = steadySeconds();
  if (!workers_.heartbeatDue(now)) return;
  scheduler_.reconsiderAll();  // running tasks may have become stragglers worth a copy
  for (const auto& entry : workers_.all()) {
    v1::Envelope beat;
    beat.mutable_heartbeat();
    reply(entry.first, std::move(beat));
  }
  const std::string silence = "no heartbeat for " + std::to_string(int(workers_.expirySeconds())) + " s";
  for (const WorkerId& peer : workers_.silent(now)) {
    ++counters_.workersLost;
    log(workers_.name(peer) + " lost: " + silence);
    loseWorker(peer, "stopped answering (" + silence + ")");
  }
  enforceTaskSeconds();
  failUnrunnable(now);
}

// An attempt past --max-task-seconds fails like any failed attempt (retried while retries
// last, since a slower host may be the cause); the worker's late result is then rejected.
void Coordinator::enforceTaskSeconds() {
  const double now = steadySeconds();
  for (const auto& entry : workers_.all())
    for (const Lease& lease : scheduler_.leasesOf(entry.first)) {
      TaskEntry* t = book_.task(lease.task);
      if (!t) continue;
      const JobEntry* job = book_.job(lease.job);
      const std::string error = checkTaskSeconds(settings_.limits, lease.task, now - lease.started, workers_.name(entry.first),
                                                 job ? job->record.taskSeconds : 0);
      if (error.empty()) continue;
      scheduler_.leaseExpired(entry.first);
      const Verdict v = scheduler_.complete(lease, false, now);
      revoke(lease, error);
      ++counters_.tasksFailed;
      store_->finishAttempt(lease.leaseId, AttemptOutcome::Failed, error);
      t->errors.push_back(error);
      log("job " + std::to_string(lease.job) + " frame " + std::to_string(t->record.frame) + " " + error);
      if (v.kind == Verdict::Failed) taskFailed(*t, error);
    }
}

void Coordinator::dispatch() {
  for (const WorkerId& peer : scheduler_.takeCandidates()) {
    const auto session = workers_.all().find(peer);
    if (session == workers_.all().end()) continue;
    while (auto lease = scheduler_.assign(peer, steadySeconds())) {
      TaskEntry& task = *book_.task(lease->task);
      JobEntry* job = book_.job(lease->job);
      FrameEntry& frame = job->frames[task.record.frame];
      task.record.attempts = lease->token;
      store_->updateTask(task.record);
      store_->addAttempt(
          {lease->leaseId, lease->task, lease->token, session->second.hello.host(), AttemptOutcome::Running, {}});
      v1::Envelope e;
      v1::TaskOffer* offer = e.mutable_offer();
      *offer = frame.offer;
      offer->set_task_id(lease->task);
      offer->set_lease_id(lease->leaseId);
      offer->set_fencing_token(lease->token);
      offer->set_lease_token(lease->secret);
      offer->set_job_id(lease->job);
      offer->set_frame(task.record.frame);
      offer->set_max_seconds(taskSecondsLimit(settings_.limits, job->record.taskSeconds));
      offer->set_max_memory_bytes(settings_.limits.taskMemoryBytes);
      offer->mutable_crop()->set_xmin(task.record.crop[0]);
      offer->mutable_crop()->set_xmax(task.record.crop[1]);
      offer->mutable_crop()->set_ymin(task.record.crop[2]);
      offer->mutable_crop()->set_ymax(task.record.crop[3]);
      if (job->record.state == JobState::Queued) {
        job->record.state = JobState::Running;
        store_->updateJob(job->record);
      }
      ++counters_.tasksDispatched;
      reply(peer, std::move(e));
    }
  }
}

void Coordinator::blobs(const std::string& peer, const v1::BlobRequest& r) {
  // A worker gets the files of the tasks it holds, each once a request: no other job's
  // files, and no reply bigger than what it asked for.
  std::set<std::string> leased, produced;
  for (const Lease& l : scheduler_.leasesOf(peer))
    if (const FrameEntry* frame = book_.frameOf(l.task)) {
      leased.insert(frame->offer.rib().hash());
      for (const v1::TaskFile& f : frame->offer.files()) {
        leased.insert(f.hash());
        for (const ProducedInput& in : frame->produced)
          if (in.path == f.path()) produced.insert(f.hash());
      }
    }
  for (const std::string& hash : std::set<std::string>(r.hashes().begin(), r.hashes().end())) {
    v1::Envelope e;
    v1::BlobReply* b = e.mutable_blob_reply();
    b->set_hash(hash);
    if (auto data = leased.count(hash) ? blobs_->get(hash) : std::nullopt) {
      ++counters_.blobsServed;
      counters_.producedFilesServed += produced.count(hash);
      counters_.blobBytesShipped += data->size();
      b->set_data(std::move(*data));
    } else {
      b->set_missing(true);
    }
    reply(peer, std::move(e));
  }
}

std::string Coordinator::oversized(const std::string& peer, std::string_view bytes) {
  if (bytes.size() <= kSmallMessageBytes) return {};
  const int body = envelopeBody(bytes);
  uint64_t limit = kSmallMessageBytes;
  std::string what = "the most for a message other than a job submission or a result";
  std::optional<v1::TaskResult> head;
  if (body == v1::Envelope::kSubmit) {
    limit = settings_.limits.ribBytes + kSmallMessageBytes;
    what = "the most for a job submission (--max-rib-bytes " + std::to_string(settings_.limits.ribBytes) + " plus 1 MiB)";
  } else if (body == v1::Envelope::kResult) {
    head = resultHead(bytes);
    const uint64_t pixels = head ? leasedPixels(scheduler_, book_, peer, *head) : 0;
    limit = resultBytesFor(pixels);
    what = pixels ? "the most for a result of task " + std::to_string(head->task_id()) + " (its window's " +
                        std::to_string(pixels) + " pixels at 20 bytes, plus 1 MiB)"
                  : "the most for a result of no task the sender holds";
  }
  if (bytes.size() <= limit) return {};
  const std::string why = "message of " + std::to_string(bytes.size()) + " bytes dropped unread: over " +
                          std::to_string(limit) + " bytes, " + what;
  if (head) {
    oversizedResults_.emplace_back(peer, std::move(*head), why);  // its verdict says why
  } else {
    v1::Envelope out;
    out.mutable_reply()->set_error(why);
    reply(peer, std::move(out));
  }
  return why;
}

void Coordinator::result(const std::string& peer, const v1::TaskResult& r, const std::string& dropped) {
  const ResultJudgement judged =
      judgeResult(scheduler_, book_, peer, r, dropped, settings_.limits, workers_.name(peer), steadySeconds());
  v1::Envelope answer;
  *answer.mutable_verdict() = judged.answer;
  reply(peer, std::move(answer));
  workers_.spent(peer, r.task_seconds(), r.wait_seconds());
  if (judged.verdict.kind == Verdict::Rejected) {
    ++counters_.resultsRejected;
    log("rejected a result from " + workers_.name(peer) + " for task " + std::to_string(r.task_id()) + ": " +
        judged.verdict.reason);
    return;
  }
  TaskEntry& task = *book_.task(r.task_id());
  JobEntry* job = book_.job(task.record.job);
  if (!job) return;
  if (judged.verdict.kind == Verdict::Accepted)
    resultAccepted(peer, r, judged.verdict, *job, task);
  else
    attemptFailed(peer, r, judged, task);
}

void Coordinator::resultAccepted(const std::string& peer, const v1::TaskResult& r, const Verdict& v, JobEntry& job,
                                 TaskEntry& task) {
  FrameEntry& frame = job.frames[task.record.frame];
  ++counters_.tasksDone;
  for (const Lease& other : v.superseded) {
    const std::string why = "another attempt of the task finished first";
    store_->finishAttempt(other.leaseId, AttemptOutcome::Superseded, why);
    revoke(other, why);
  }
  workers_.attemptEnded(peer, true);
  if (job.record.noop) {
    task.record.state = TaskState::Done;
    store_->updateTask(task.record);
    store_->finishAttempt(r.lease_id(), AttemptOutcome::Done, {});
    frameTaskDone(job, frame);
    if (frame.record.state != FrameState::Pending) updateJobState(job);  // while it is, the job goes on
    return;
  }
  std::string path = tileDir_ + "/" + std::to_string(task.record.id) + ".tile";
  if (!farm::writeFileAtomically(path, r.tile().SerializeAsString())) {
    // Without its tile the task is not done: it runs again.
    log("cannot write " + path + "; task " + std::to_string(task.record.id) + " is queued again");
    scheduler_.addTask(task.record.id, task.record.job, task.record.attempts);
    store_->finishAttempt(r.lease_id(), AttemptOutcome::Lost, "coordinator could not store the tile");
    if (auto problem = farm::storageProblem(tileDir_, r.tile().ByteSizeLong()))
      pauseForStorage(job, "tile of task " + std::to_string(task.record.id) + " (frame " +
                               std::to_string(frame.record.number) + "): cannot write " + *problem);
    return;
  }
  task.record.state = TaskState::Done;
  task.record.tile = path;
  store_->updateTask(task.record);
  store_->finishAttempt(r.lease_id(), AttemptOutcome::Done, r.warnings());
  // As the stored attempt says them once the job has left memory.
  if (!r.warnings().empty()) task.errors.push_back(workers_.name(peer) + ": " + r.warnings());
  frame.renderSeconds += r.render_seconds();
  frameTaskDone(job, frame);
  if (frame.record.state != FrameState::Pending) updateJobState(job);  // while it is, the job goes on
}

void Coordinator::attemptFailed(const std::string& peer, const v1::TaskResult& r, const ResultJudgement& judged,
                                TaskEntry& task) {
  workers_.attemptEnded(peer, false, judged.error);
  ++counters_.tasksFailed;
  const std::string attemptError = workers_.name(peer) + ": " + judged.error;
  store_->finishAttempt(r.lease_id(), AttemptOutcome::Failed, judged.error);
  task.errors.push_back(attemptError);
  log("task " + std::to_string(task.record.id) + " (job " + std::to_string(task.record.job) + " frame " +
      std::to_string(task.record.frame) + ") failed on " + attemptError);
  if (judged.verdict.kind == Verdict::Failed) taskFailed(task, judged.error);
}

// ---- jobs ----

void Coordinator::taskFailed(TaskEntry& task, const std::string& error) {
  task.record.state = TaskState::Failed;
  store_->updateTask(task.record);
  JobEntry* job = book_.job(task.record.job);
  if (!job) return;
  FrameEntry& frame = job->frames[task.record.frame];
  if (frame.record.state == FrameState::Pending) {
    frame.record.state = FrameState::Failed;
    store_->updateFrame(frame.record);
    recordFailure(job->record, "frame " + std::to_string(frame.record.number) + ": " + error);
    producerEnded(*job, frame);
  }
  updateJobState(*job);
}

void Coordinator::frameTaskDone(JobEntry& job, FrameEntry& frame) {
  if (frame.record.state != FrameState::Pending || !book_.tilesIn(frame)) return;
  if (!job.record.noop) {
    writeFrame(job, frame);
    return;
  }
  frame.record.state = FrameState::Done;
  store_->updateFrame(frame.record);
}

void Coordinator::writeFrame(JobEntry& job, FrameEntry& frame) {
  std::vector<image::RenderedImage> tiles;
  std::string error;
  for (TaskId id : frame.tasks) {
    v1::Tile tile;
    auto bytes = farm::readWholeFile(book_.task(id)->record.tile);
    if (!bytes || !tile.ParseFromString(*bytes)) {
      error = "tile of task " + std::to_string(id) + " is unreadable";
      break;
    }
    auto image = farm::decodeTile(tile, error);
    if (!image) break;
    tiles.push_back(std::move(*image));
  }
  AssembledFrame written;
  if (error.empty() && frame.outputs) written = server::writeFrame(*frame.outputs, tiles, job.record.outDir, frame.renderSeconds,
                                                                       frame.record.number);
  else if (error.empty()) written.error = "frame " + std::to_string(frame.record.number) + ": its RIB blob is missing";
  else written.error = error;
  if (error.empty() && !written.error.empty()) {
    size_t imageBytes = 0;  // what the frame's files need, about: its pixels as floats
    for (const image::RenderedImage& t : tiles) imageBytes += (t.rgba.size() + t.depth.size()) * sizeof(float);
    if (frameStorageFailed(job, frame, imageBytes, written.error)) return;
  }
  frame.record.written.clear();
  for (const std::string& f : written.files) frame.record.written += f + "\n";
  frame.record.state = written.error.empty() ? FrameState::Done : FrameState::Failed;
  store_->updateFrame(frame.record);
  if (!written.error.empty()) {
    recordFailure(job.record, written.error);
    log("job " + std::to_string(job.record.id) + ": " + written.error);
    if (job.video) job.video->frameFailed(frame.record.number, written.error);
  } else {
    log("job " + std::to_string(job.record.id) + " frame " + std::to_string(frame.record.number) + " written" +
        (written.files.empty() ? std::string() : ": " + written.files.front()));
    if (!job.record.video.empty() && !written.files.empty())
      appendToVideo(job, frame.record.number, written.files.front());
  }
  std::error_code ec;
  for (TaskId id : frame.tasks) fs::remove(book_.task(id)->record.tile, ec);
  producerEnded(job, frame);
}

void Coordinator::appendToVideo(JobEntry& job, int frame, const std::string& file) {
  try {
    if (!job.video) {
      VideoStart start = videoStart(job, frame);
      job.video = std::make_unique<video::OrderedFrameAppender>(job.record.video, std::move(start.frames), start.options);
      for (const auto& [number, image] : start.written) job.video->frameDone(number, image);
    }
    job.video->frameDone(frame, file);
  } catch (const video::VideoError& e) {
    std::error_code ec;
    const auto frameBytes = fs::file_size(file, ec);
    videoFailed(job, e.what(), ec ? size_t(1) << 20 : size_t(frameBytes));
  }
}

void Coordinator::videoFailed(JobEntry& job, const std::string& error, size_t bytes) {
  const std::string dir = fs::path(job.record.video).parent_path().string();
  if (auto problem = farm::storageProblem(dir.empty() ? "." : dir, bytes)) {
    // Like a frame that cannot be written: the job waits for space, and the video is made
    // again from the written frames (the unfinished one is removed with its appender).
    job.video.reset();
    pauseForStorage(job, "video " + job.record.video + ": cannot write " + *problem + " (" + error + ")");
    return;
  }
  recordFailure(job.record, "video: " + error);
  log("job " + std::to_string(job.record.id) + ": video: " + error);
}

void Coordinator::finishVideo(JobEntry& job) {
  if (!job.video) return;
  try {
    job.video->finish();
    log("job " + std::to_string(job.record.id) + ": video " + job.record.video + ": " +
        std::to_string(job.video->appended()) + " frames");
  } catch (const video::VideoError& e) {
    videoFailed(job, e.what(), size_t(1) << 16);  // what is left to write: the file's trailer
  }
  job.video.reset();
}

void Coordinator::updateJobState(JobEntry& job) {
  const FrameTally frames = book_.tally(job);
  const JobProgress progress = jobProgress(job.record, frames);
  if (progress == JobProgress::Continues) return;
  if (progress == JobProgress::FinishVideo) {
    if (!job.video && frames.done > 0) {
      const auto [frame, image] = firstFrameImage(job);
      appendToVideo(job, frame, image);
    }
    finishVideo(job);
    if (pausedForStorage(job.record)) return;  // the video waits for space and `ribfarm resume`
  }
  job.video.reset();  // a failed job's video is removed
  clearStoragePause(job.record);  // every frame is written: nothing waits for space any more
  job.record.state = endState(frames, job.record);
  job.record.ended = epochSeconds();
  store_->updateJob(job.record);
  if (!job.record.noop) keepWrittenOutputs(job);
  for (const Lease& l : scheduler_.removeJob(job.record.id)) revoke(l, "job " + std::string(toText(job.record.state)));
  log("job " + std::to_string(job.record.id) + " " + toText(job.record.state) + ": " + std::to_string(frames.done) + " of " +
      std::to_string(job.frames.size()) + " frames written");
}

void Coordinator::submit(const std::string& peer, const v1::JobSubmit& s) {
  v1::Envelope out;
  *out.mutable_reply() = acceptJob(s);
  reply(peer, std::move(out));
}

v1::Reply Coordinator::acceptJob(const v1::JobSubmit& submitted) {
  v1::Reply answer;
  // The attached files are the job's tree; each is a blob from now on.
  std::map<std::string, std::string> tree;  // path -> hash
  uint64_t jobBytes = submitted.rib().size();
  for (const v1::AttachedFile& f : submitted.files()) jobBytes += f.data().size();
  std::string error = checkJobBytes(settings_.limits, jobBytes);
  if (error.empty()) error = checkBlobStore(settings_.limits, blobs_->bytes(), jobBytes);
  for (const v1::AttachedFile& f : submitted.files()) {
    if (!error.empty()) break;
    if (!farm::isSafeRelativePath(f.path())) {
      error = "attached file \"" + f.path() + "\" is outside the job (absolute or with \"..\")";
      break;
    }
    tree[fs::path(f.path()).lexically_normal().string()] = blobs_->put(f.data());
    store_->addBlob(tree[fs::path(f.path()).lexically_normal().string()], f.data().size());
  }
  const std::string sourceName = submitted.source_name().empty() ? "<stdin>" : submitted.source_name();
  Intake intake;
  if (error.empty())
    intake = readJob(submitted.rib(), sourceName, submitted.frames(), [&](const std::string& path) -> std::optional<std::string> {
      auto it = tree.find(path);
      if (it == tree.end()) return std::nullopt;
      return blobs_->get(it->second);
    }, settings_.limits);
  else
    intake.error = error;
  JobEntry& job = createJob(submitted, intake.settings, intake.log, intake.error);
  answer.set_job_id(job.record.id);
  if (job.record.state != JobState::Failed) {
    std::string limit = limitsError(job, intake.frames, intake.frames.size());
    if (limit.empty()) limit = outputsError(job, intake.frames);
    if (limit.empty()) limit = blobStoreError(intake.frames);
    if (!limit.empty()) failJob(job, limit);
  }
  std::set<std::string> attached;  // kept only while a frame needs them
  for (const auto& [path, hash] : tree) attached.insert(hash);
  if (job.record.state == JobState::Failed) {
    collectBlobs(attached);
    answer.set_error(proto::utf8Text(job.record.error));
    return answer;
  }
  addFrames(job, intake.frames, tree, intake.frames.size());
  collectBlobs(attached);
  answer.set_ok(true);
  return answer;
}

JobEntry& Coordinator::createJob(const v1::JobSubmit& submitted, const RibJobSettings& rib,
                                         const std::string& intakeLog, std::string error) {
  JobDraft draft = draftJob(submitted, rib, settings_.retries, epochSeconds(), std::move(error));
  JobRecord& record = draft.record;
  error = std::move(draft.error);
  // Inside the output roots, resolved (links and "..") before anything is made there.
  if (error.empty() && !record.noop) error = roots_.resolve(record.outDir, "output directory", record.outDir);
  if (error.empty() && !record.noop && !record.video.empty())
    error = roots_.resolve(record.video, "video", record.video);
  if (error.empty() && !record.noop && !record.video.empty())
    if (auto owner = store_->outputOwner(record.video))
      error = "video " + record.video + " is job " + std::to_string(*owner) +
              "'s (a job never writes over another job's files): give this job another --video";
  if (error.empty() && !record.noop) error = outputDirectoryError(record);
  record.log = intakeLog;
  record.error = error;
  record.state = error.empty() ? JobState::Queued : JobState::Failed;
  if (!error.empty()) record.ended = record.created;
  record.id = store_->addJob(record);
  ++counters_.jobsSubmitted;
  JobEntry& job = book_.add(record);
  job.grid = draft.grid;
  job.expectedFrames = draft.expectedFrames;
  if (!error.empty()) {
    log("job " + std::to_string(record.id) + " (" + record.name + ") failed at intake: " + error);
    return job;
  }
  scheduler_.addJob(record.id, record.priority, record.retries);
  return job;
}

std::string Coordinator::limitsError(const JobEntry& job, const std::vector<IntakeFrame>& frames, size_t jobFrames) const {
  std::string error = checkFrameCount(settings_.limits, job.frames.size() + frames.size());
  size_t tasks = 0;
  for (const auto& [number, frame] : job.frames) tasks += frame.tasks.size();
  for (const IntakeFrame& f : frames) {
    if (!error.empty()) return error;
    const state::Options& o = f.outputs->options;
    error = checkResolution(settings_.limits, f.number, o.xResolution, o.yResolution);
    const Grid g = frameGrid(job.grid, jobFrames, workers_.size(), o);
    tasks += size_t(g[0]) * size_t(g[1]);
  }
  return error.empty() ? checkTaskCount(settings_.limits, tasks) : error;
}

void Coordinator::endEarly(JobEntry& job, JobState state, const std::string& why) {
  for (const Lease& l : scheduler_.setJobState(job.record.id, JobRunState::Cancelled)) {
    store_->finishAttempt(l.leaseId, AttemptOutcome::Cancelled, why);
    revoke(l, why);
  }
  scheduler_.removeJob(job.record.id);
  for (auto& [number, frame] : job.frames)
    if (frame.record.state == FrameState::Pending) endFrame(frame, FrameState::Cancelled, TaskState::Cancelled);
  job.video.reset();
  clearStoragePause(job.record);  // nothing waits for space any more
  job.record.state = state;
  job.record.ended = epochSeconds();
  store_->updateJob(job.record);
  keepWrittenOutputs(job);
}

void Coordinator::keepWrittenOutputs(const JobEntry& job) {
  // An ended job keeps the files it wrote; what it would have written is free again.
  store_->releaseOutputs(job.record.id);
  for (const auto& [number, frame] : job.frames)
    for (const std::string& file : writtenFiles(frame.record)) store_->claimOutput(file, job.record.id);
  if (job.record.state == JobState::Done && !job.record.video.empty()) store_->claimOutput(job.record.video, job.record.id);
}

std::string Coordinator::blobStoreError(const std::vector<IntakeFrame>& frames) const {
  uint64_t bytes = 0;
  for (const IntakeFrame& f : frames) bytes += f.rib.size();
  return checkBlobStore(settings_.limits, blobs_->bytes(), bytes);
}

std::string Coordinator::outputsError(const JobEntry& job, const std::vector<IntakeFrame>& frames) {
  if (job.record.noop) return {};
  for (const IntakeFrame& f : frames) {
    if (!f.outputs) continue;
    for (const std::string& file : display::displayFiles(*f.outputs, job.record.outDir)) {
      auto owner = store_->outputOwner(file);
      if (owner && *owner != job.record.id)
        return "frame " + std::to_string(f.number) + ": " + file + " is job " + std::to_string(*owner) +
               "'s (a job never writes over another job's files): give this job another " +
               (job.record.receiving ? "directory (Option \"ribfarm\" \"outdir\" \"NAME\" in the stream)" : "--out");
    }
  }
  return {};
}

void Coordinator::failJob(JobEntry& job, const std::string& error) {
  job.record.error = error;
  endEarly(job, JobState::Failed, error);
  log("job " + std::to_string(job.record.id) + " (" + job.record.name + ") failed: " + error);
}

void Coordinator::addFrames(JobEntry& job, std::vector<IntakeFrame>& frames, const std::map<std::string, std::string>& tree,
                            size_t jobFrames) {
  size_t taskCount = 0;
  if (!job.record.noop && !job.record.video.empty()) store_->claimOutput(job.record.video, job.record.id);
  for (IntakeFrame& f : frames) {
    FrameEntry& frame = job.frames[f.number];
    frame.outputs = f.outputs;
    v1::TaskOffer& offer = frame.offer;
    offer.set_noop(job.record.noop);
    std::string ribHash = blobs_->put(f.rib);
    store_->addBlob(ribHash, f.rib.size());
    offer.mutable_rib()->set_path("frame.rib");
    offer.mutable_rib()->set_hash(ribHash);
    offer.mutable_rib()->set_size(f.rib.size());
    // A dispatch benchmark's frames write nothing, so none waits for another.
    if (!job.record.noop) frame.produced = f.produced;
    for (const std::string& path : f.files) {
      // A frame before it writes what the job ships under this name: this frame reads that.
      if (std::any_of(frame.produced.begin(), frame.produced.end(), [&](const ProducedInput& in) { return in.path == path; }))
        continue;
      v1::TaskFile* file = offer.add_files();
      file->set_path(path);
      file->set_hash(tree.at(path));
    }
    frame.record = {job.record.id, f.number, FrameState::Pending, offer.SerializeAsString(), {}, inputsText(frame.produced)};
    store_->addFrame(frame.record);
    if (!job.record.noop && f.outputs)
      for (const std::string& file : display::displayFiles(*f.outputs, job.record.outDir))
        store_->claimOutput(file, job.record.id);

    const state::Options& o = f.outputs->options;
    for (const std::array<float, 4>& crop : taskCrops(o, frameGrid(job.grid, jobFrames, workers_.size(), o))) {
      TaskRecord t{0, job.record.id, f.number, crop, TaskState::Pending, 0, {}};
      t.id = store_->addTask(t);
      book_.addTask(t);
      frame.tasks.push_back(t.id);
      if (frame.produced.empty()) scheduler_.addTask(t.id, job.record.id);
      ++taskCount;
    }
    takeProducedInputs(job, frame);  // from frames written before it arrived (a stream)
  }
  log("job " + std::to_string(job.record.id) + " (" + job.record.name + "): " + std::to_string(frames.size()) +
      " frames, " + std::to_string(taskCount) + " tasks");
}

void Coordinator::takeStreams() {
  if (!ribPort_) return;
  for (const std::string& line : streams_.take(ribPort_->take())) log(line);
  const double now = steadySeconds();
  for (auto& entry : streams_.streams()) storeStream(entry.second, now);
}

void Coordinator::storeStream(OpenStream& open, double now) {
  if (open.waiting(now)) return;
  const std::string& sourceName = open.sourceName;
  // The listener cut the stream short (refused, over the limit, silent), or its RIB is bad:
  // frames that came already stay, its job fails, and the sender hears why.
  const bool cut = open.end && !open.end->error.empty();
  std::string error = cut ? open.end->error : open.intake->error();
  if (error.empty() && open.end && open.intake->framesRead() == 0) error = sourceName + ": no frames to render";
  JobEntry* job = book_.job(open.job);
  if (!job) {
    if (cut) {  // before its first frame: no job, only the answer
      open.ending = true;
      return;
    }
    // The job begins with its first frame, when the header's settings have been read.
    if (open.unstored.empty() && error.empty() && !open.end) return;
    v1::JobSubmit s;
    s.set_source_name(sourceName);
    s.set_out_dir(settings_.streamOutDir);
    job = &createJob(s, open.intake->settings(), open.intake->log(), error);
    job->record.receiving = !job->record.finished();
    store_->updateJob(job->record);
    open.job = job->record.id;
  }
  if (pausedForStorage(job->record)) return;  // its frames wait here for `ribfarm resume`
  // Whole frames unless ##Frames says there are fewer frames than workers.
  const size_t jobFrames =
      job->expectedFrames ? size_t(job->expectedFrames) : std::max(open.unstored.size(), workers_.size());
  if (error.empty() && !open.unstored.empty()) error = limitsError(*job, open.unstored, jobFrames);
  if (error.empty() && !open.unstored.empty()) error = outputsError(*job, open.unstored);
  if (error.empty() && !open.unstored.empty()) error = blobStoreError(open.unstored);
  if (!error.empty() && !job->record.finished()) {
    job->record.log = open.intake->log();
    failJob(*job, error);
  }
  if (job->record.finished()) {
    open.unstored.clear();
  } else if (!open.unstored.empty()) {
    addFrames(*job, open.unstored, {}, jobFrames);
    open.stored();
  }
  if (!open.end) return;
  job->record.receiving = false;
  job->record.log = open.intake->log();
  store_->updateJob(job->record);
  updateJobState(*job);
  open.ending = true;
}

void Coordinator::streamsCommitted() {
  for (EndedStream& ended : streams_.committed()) {
    const JobEntry* job = book_.job(ended.job);
    RawRibListener::answer(ended.end, streamAnswer(ended, job ? shownError(job->record) : std::string()));
  }
}

void Coordinator::control(const std::string& peer, const v1::JobControl& c) {
  v1::Envelope out;
  v1::Reply* answer = out.mutable_reply();
  answer->set_job_id(c.job_id());
  JobEntry* job = book_.job(c.job_id());
  std::optional<JobState> state;
  if (job) state = job->record.state;
  else if (auto stored = store_->job(c.job_id())) state = stored->state;  // a finished job is only there
  answer->set_error(controlRefusal(c, state));
  if (answer->error().empty() && job) {
    switch (c.action()) {
      case v1::JobControl::CANCEL:
        endEarly(*job, JobState::Cancelled, "job cancelled");
        break;
      case v1::JobControl::PAUSE:
        scheduler_.setJobState(c.job_id(), JobRunState::Paused);
        job->record.state = JobState::Paused;
        break;
      case v1::JobControl::RESUME:
        scheduler_.setJobState(c.job_id(), JobRunState::Active);
        job->record.state = scheduler_.runningTasks() ? JobState::Running : JobState::Queued;
        resumeAfterStorage(*job);
        break;
      case v1::JobControl::RETRY_FRAME: answer->set_error(retryFrame(*job, c)); break;
      case v1::JobControl::SET_PRIORITY:
        scheduler_.setPriority(c.job_id(), c.priority());
        job->record.priority = c.priority();
        break;
      default: break;  // refused above
    }
    store_->updateJob(job->record);
    if (answer->error().empty())
      log("job " + std::to_string(c.job_id()) + " " + toText(job->record.state) +
          (c.action() == v1::JobControl::SET_PRIORITY ? ", priority " + std::to_string(c.priority()) : std::string()));
  }
  answer->set_ok(answer->error().empty());
  reply(peer, std::move(out));
}

}  // namespace ribfarm::server
