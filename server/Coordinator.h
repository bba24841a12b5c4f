#pragma once
// The coordinator: one ZeroMQ ROUTER socket that workers and clients both talk to, in the
// manner of the ZeroMQ guide's Paranoid Pirate and Majordomo patterns. Workers say hello
// with their capacity and get task leases up to their free slots; heartbeats go both ways
// every second and a worker silent for three is lost, its leases expired and its tasks
// queued again. Jobs, frames, tasks and attempts live in SQLite or PostgreSQL (StateStore),
// blobs and returned tiles in files in the state directory, so a restart resumes every job where it was.
// The decisions are made by parts that know no sockets or clocks: Scheduler (leases),
// WorkerSessions (who is connected, heartbeats), JobBook (the jobs in memory), JobSubmission
// (a job's record from a submission), FrameTiling (a frame's tasks), TaskResults (what a
// result comes to), JobVideo (when a video begins and ends), JobControls (cancel, pause,
// resume refused), JobStatusReport (status), CrashReports (a worker killed by a task),
// StoragePause (a job waiting for space), StreamIntake (raw RIB streams); this class owns
// the sockets, the files and the turn's transaction, and routes each message to them. One of
// several coordinators on a PostgreSQL database leads only under a LeaderLease: it ends its
// run when the lease goes (CoordinatorReplica.h makes a new one when it comes back).
#include <atomic>
#include <chrono>
#include <map>
#include <optional>
#include <memory>
#include <string>
#include <string_view>
#include <tuple>
#include <vector>
#include <zmq.hpp>

#include "farm/BlobStore.h"
#include "farm/DirectoryLock.h"
#include "proto/ribfarm.pb.h"
#include "server/CrashReports.h"
#include "server/CurveAuth.h"
#include "server/JobBook.h"
#include "server/JobIntake.h"
#include "server/JobLimits.h"
#include "server/LeaderLease.h"
#include "server/LeaseTimings.h"
#include "server/Metrics.h"
#include "server/OutputRoots.h"
#include "server/RawRibListener.h"
#include "server/Scheduler.h"
#include "server/StateStore.h"
#include "server/StreamIntake.h"
#include "server/TaskResults.h"
#include "server/WorkerSessions.h"

namespace ribfarm::server {

struct CoordinatorSettings {
  std::string endpoint = "tcp://127.0.0.1:7370";  // where the ROUTER binds
  std::string stateDir = "ribfarm-state";  // blobs, tiles, and the SQLite database unless:
  std::string stateDatabase;  // a postgresql:// URI: the database there (StateDatabase.h)
  LeaseTimings lease;  // on a database: the leader lease's times (LeaderLease.h)
  int retries = 3;  // default attempts per task after the first
  bool verbose = true;  // log jobs, workers and frames on standard error
  // The raw RIB port (off when < 0; 0: a port the system picks), and where its jobs write.
  int ribPort = -1;
  std::string ribHost = "127.0.0.1";
  std::string streamOutDir;  // "": the first output root
  // Where jobs may write (OutputRoots.h); none given: --stream-out, else the working directory.
  std::vector<std::string> outputRoots;
  RibPortAccess ribAccess;
  // CURVE on the endpoint (required unless it is ipc or loopback), and the limits per job.
  CurveServerSettings curve;
  JobLimits limits;
  // Prometheus metrics over HTTP (off when < 0; 0: a port the system picks).
  int metricsPort = -1;
  std::string metricsHost = "127.0.0.1";
};

class Coordinator {
 public:
  // Locks and opens the state directory and restores what an earlier run left. Throws
  // std::runtime_error when the state (or another coordinator holds it) or the endpoint
  // cannot be opened. Under `lease` (held: its epoch is this coordinator's) the lease is the
  // lock, the state directory is not locked (standbys share it), and every turn commits
  // only under that epoch (LeadershipLost otherwise).
  explicit Coordinator(CoordinatorSettings settings, const LeaderLease* lease = nullptr);
  ~Coordinator();

  // Serves until `stop` becomes true (checked at least every 100 ms), or its lease is no
  // longer held: then a turn's answers are not sent.
  void run(const std::atomic<bool>& stop);
  // The endpoint as bound (tcp ports chosen by the system filled in).
  std::string endpoint() const;
  // Where its state is, as its log names it: the state directory, or the database and the files' directory.
  std::string stateName() const;
  // The raw RIB port as bound; 0 when off.
  int ribPort() const { return ribPort_ ? ribPort_->port() : 0; }
  int metricsPort() const { return metrics_ ? metrics_->port() : 0; }
  // In-process clients (the web monitor, server/web) reach the loop on this endpoint of the
  // ROUTER in context(), the protocol without transport security (inproc has none to give),
  // with routing ids that start with inprocPeers() (Wire.h: receiveEnvelope).
  static constexpr const char* kInprocEndpoint = "inproc://ribfarm-coordinator";
  zmq::context_t& context() { return context_; }
  const std::string& inprocPeers() const { return inprocPeers_; }

 private:
  using Clock = std::chrono::steady_clock;
  // The steady clock in seconds: the time the parts are given.
  static double steadySeconds();
  // Seconds since the epoch: when jobs were created and ended.
  static double epochSeconds();

  // Appends a written frame to the job's video, opening it (with the frames written before
  // a restart) on the first; a video error fails the job, the frames stay.
  void appendToVideo(JobEntry& job, int frame, const std::string& file);
  void finishVideo(JobEntry& job);
  // A video error: on a disk that cannot take `bytes` more now, the job pauses for storage
  // (its video made again on resume); otherwise the job's error, which fails it at its end.
  void videoFailed(JobEntry& job, const std::string& error, size_t bytes);
  void restore();
  // Under a lease: true while it is held, and the turn's commit is fenced by its epoch.
  bool leading() const { return !lease_ || lease_->leading(epoch_); }
  void checkEpoch();
  // Jobs, frames, tasks and attempts from the state database into memory and the scheduler;
  // reads only.
  void load();
  void handle(const std::string& peer, const ribfarm::v1::Envelope& e);
  void reply(const std::string& peer, ribfarm::v1::Envelope e);
  // Tells the lease's worker to stop its render: no result of it will count.
  void revoke(const Lease& lease, const std::string& why);
  // One line a second at most for messages dropped unread, counting the rest: a peer sending
  // junk in a loop cannot flood the log.
  void logDropped(const std::string& why);
  void sendOutbox();

  // storage faults (CoordinatorStorage.cpp): a full or failing disk pauses jobs, never ends
  // the coordinator or loses a finished frame.
  // The state database failed mid-turn: the turn is rolled back, memory reloaded from what
  // was committed, every unfinished job paused; `requester` hears its request was not applied.
  void storageFailed(const std::string& what, const std::string& requester);
  // The job waits for space (StoragePause.h): no new tasks start, running ones finish.
  void pauseForStorage(JobEntry& job, const std::string& what);
  // A frame's image could not be written: true (the job paused, the tiles kept) when its
  // output directory cannot take the bytes now, false when the failure is the frame's own.
  bool frameStorageFailed(JobEntry& job, FrameEntry& frame, size_t imageBytes, const std::string& error);
  // On resume: a storage pause's error is cleared and frames whose tiles all arrived are written.
  void resumeAfterStorage(JobEntry& job);

  // workers
  void hello(const std::string& peer, const ribfarm::v1::WorkerHello& h);
  // `dropped`: the result was too large to read (`r` holds its small fields); the attempt fails
  // for that reason, which the verdict gives. Judged by TaskResults, then stored:
  void result(const std::string& peer, const ribfarm::v1::TaskResult& r, const std::string& dropped = {});
  // its tile kept and its frame written once whole;
  void resultAccepted(const std::string& peer, const ribfarm::v1::TaskResult& r, const Verdict& v, JobEntry& job,
                      TaskEntry& task);
  // the attempt's error kept, the task failed when no retries are left.
  void attemptFailed(const std::string& peer, const ribfarm::v1::TaskResult& r, const ResultJudgement& judged,
                     TaskEntry& task);
  // Why a message of `bytes` from `peer` is over its type's size (MessageLimits.h), or "" to
  // read it; the sender is told (a reply, or a failed result's verdict).
  std::string oversized(const std::string& peer, std::string_view bytes);
  void blobs(const std::string& peer, const ribfarm::v1::BlobRequest& r);
  void loseWorker(const std::string& peer, const std::string& why);
  // A worker that said goodbye: its leases back to the queues, no attempt counted.
  void workerLeft(const std::string& peer, const std::string& reason);
  // A worker's hello says its process before died of a signal rendering a lease: the attempt
  // fails with "task killed its worker (signal N, NAME)" (its error rewritten, when the old
  // session was already given up on), and the dead session goes.
  void taskKilledWorker(const std::string& peer, const ribfarm::v1::TaskCrash& crash);
  void dispatch();
  void heartbeat();
  void enforceTaskSeconds();
  // Fails the pending tasks every connected worker is excluded from (CoordinatorUnrunnable.cpp).
  void failUnrunnable(double now);

  // jobs
  void submit(const std::string& peer, const ribfarm::v1::JobSubmit& s);
  ribfarm::v1::Reply acceptJob(const ribfarm::v1::JobSubmit& s);
  // A job record from a submission and the RIB's own settings; failed at once with `error`.
  JobEntry& createJob(const ribfarm::v1::JobSubmit& s, const RibJobSettings& rib, const std::string& intakeLog,
                 std::string error);
  // The per-job limit (frames, resolution, tasks) that adding `frames` would pass, or "".
  std::string limitsError(const JobEntry& job, const std::vector<IntakeFrame>& frames, size_t jobFrames) const;
  // Why a job's frames (or its video) would write over a file another job owns, or "".
  std::string outputsError(const JobEntry& job, const std::vector<IntakeFrame>& frames);
  // Why the frames' RIBs would pass --max-blob-store-bytes, or "".
  std::string blobStoreError(const std::vector<IntakeFrame>& frames) const;
  // An ended job's claims on its outputs: only the files it wrote (and its video, when done).
  void keepWrittenOutputs(const JobEntry& job);
  // Fails a job that has begun: its leases are cancelled, finished frames stay.
  void failJob(JobEntry& job, const std::string& error);
  // A job ends before its frames did (failed, cancelled): it leaves the scheduler, its live
  // leases are cancelled, its frames and tasks not done are "cancelled", its clock stops.
  void endEarly(JobEntry& job, JobState state, const std::string& why);
  // Frames, their offers and tasks; `jobFrames` is how many frames the job has, for auto tiles.
  void addFrames(JobEntry& job, std::vector<IntakeFrame>& frames, const std::map<std::string, std::string>& tree,
                 size_t jobFrames);
  void takeStreams();
  // Gives a stream's job what has arrived: its creation, frames, failure or end.
  void storeStream(OpenStream& open, double now);
  // After a turn's commit: streams' frames are stored, ended streams answered and closed.
  void streamsCommitted();
  void control(const std::string& peer, const ribfarm::v1::JobControl& c);
  // A failed frame renders again (CoordinatorRetry.cpp): "" when it does, else why not.
  std::string retryFrame(JobEntry& job, const ribfarm::v1::JobControl& c);
  // ribfarm fetch (CoordinatorFetch.cpp): the list of a job's written files, or a chunk of one.
  void fetch(const std::string& peer, const ribfarm::v1::FetchRequest& r);
  // finished jobs (CoordinatorFinishedJobs.cpp): they leave memory once committed and are read
  // back from the state database when a client asks about them.
  // The job's frames, tasks and attempt errors from the database into `book`.
  JobEntry& readStoredJob(JobRecord record, JobBook& book);
  // A book of the one finished job, or nullopt when there is no such job.
  std::optional<JobBook> storedJob(JobId id);
  void forgetFinishedJobs();
  // Removes the blobs among `candidates` that no job in memory (every unfinished one) names.
  void collectBlobs(std::set<std::string> candidates);
  // `status` for one job (with its frames, and their tasks when `tasks`) or, for 0, every job.
  ribfarm::v1::Envelope jobsStatus(JobId only, bool tasks = false);
  // frames that read earlier frames' files (CoordinatorFrameInputs.cpp):
  // The frame takes the files it reads from frames now written and, once it has them all,
  // queues its tasks; a frame it reads from that failed or was cancelled fails it.
  void takeProducedInputs(JobEntry& job, FrameEntry& frame);
  // A frame was written or failed: the frames that read its files take them, or fail.
  void producerEnded(JobEntry& job, const FrameEntry& producer);
  // A frame cannot render for `why` (it names the frame): it fails, with its tasks and the
  // frames that read from it.
  void readerFailed(JobEntry& job, FrameEntry& frame, const std::string& why);
  // Ends `frame` in `state`, and its tasks not yet run in `taskState`, stored.
  void endFrame(FrameEntry& frame, FrameState state, TaskState taskState);
  void taskFailed(TaskEntry& task, const std::string& error);
  void frameTaskDone(JobEntry& job, FrameEntry& frame);
  void writeFrame(JobEntry& job, FrameEntry& frame);
  void updateJobState(JobEntry& job);
  void log(const std::string& line) const;

  CoordinatorSettings settings_;
  const LeaderLease* lease_;
  const uint64_t epoch_;  // lease_'s when it was made
  OutputRoots roots_;
  std::unique_ptr<farm::DirectoryLock> stateLock_;  // one coordinator a state directory, unless leased
  std::unique_ptr<StateStore> store_;
  std::unique_ptr<farm::BlobStore> blobs_;
  std::string tileDir_;
  Scheduler scheduler_;
  zmq::context_t context_;
  std::unique_ptr<CurveAuth> auth_;  // the ZAP handler, when CURVE is on; closed before context_
  zmq::socket_t router_;
  std::string inprocPeers_;  // a random prefix: the routing ids of in-process clients
  std::unique_ptr<RawRibListener> ribPort_;
  WorkerSessions workers_;
  JobBook book_;
  StreamIntake streams_;
  std::vector<std::pair<std::string, ribfarm::v1::Envelope>> outbox_;  // sent after the turn's commit
  uint64_t staleLeasesBelow_ = 0;  // leases dropped with a failed turn, marked lost at the next
  Clock::time_point droppedLogged_{};
  uint64_t droppedSince_ = 0;
  LostLeases lostLeases_;  // of sessions given up on, for a crash report that comes after
  std::vector<std::tuple<std::string, ribfarm::v1::TaskResult, std::string>> oversizedResults_;  // peer, head, why
  FarmCounters counters_;
  std::unique_ptr<MetricsServer> metrics_;  // after counters_, which it reads
};

}  // namespace ribfarm::server
