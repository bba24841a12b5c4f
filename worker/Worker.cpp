#include "worker/Worker.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <thread>

#include "farm/BlobHash.h"
#include "farm/JobPaths.h"
#include "proto/Endpoint.h"
#include "proto/Wire.h"
#include "renderer/slexec/LanguageShader.h"
#include "worker/CrashRecord.h"

namespace ribfarm::worker {
namespace fs = std::filesystem;
namespace v1 = ribfarm::v1;

namespace {

std::string defaultHost() {
  char name[256] = {};
  gethostname(name, sizeof name - 1);
  return std::string(name) + ":" + std::to_string(getpid());
}

// The render thread changes the working directory during a render: every path the worker
// keeps must be absolute.
WorkerSettings absoluteCache(WorkerSettings s) {
  s.cacheDir = fs::absolute(s.cacheDir).lexically_normal().string();
  return s;
}

std::string secondsText(double seconds) {
  char text[32];
  std::snprintf(text, sizeof text, "%g s", seconds);
  return text;
}

uint64_t memoryBytes() { return uint64_t(sysconf(_SC_PHYS_PAGES)) * uint64_t(sysconf(_SC_PAGE_SIZE)); }

}  // namespace

Worker::Worker(WorkerSettings settings)
    : settings_(absoluteCache(std::move(settings))),
      endpoints_(proto::splitEndpoints(settings_.coordinator)),
      target_(endpoints_.front()),
      cache_(settings_.cacheDir + "/blobs", settings_.cacheBytes),
      scratch_(settings_.cacheDir + "/tasks-" + std::to_string(getpid())),
      wakeSend_(context_, zmq::socket_type::pair),
      wakeReceive_(context_, zmq::socket_type::pair) {
  if (settings_.host.empty()) settings_.host = defaultHost();
  slexec::confineShaderFilesToTheJob();  // workers read nothing from their disk but the job's files
  crashed_ = takeCrashRecord(settings_.cacheDir + "/crashed-task");
  if (crashed_)
    log("the worker before this one on " + settings_.cacheDir + " died rendering task " +
        std::to_string(crashed_->task_id()) + " (" + signalText(crashed_->signal()) + ")");
  fs::remove_all(scratch_);
  fs::create_directories(scratch_);
  const std::string wake = "inproc://results-" + std::to_string(reinterpret_cast<uintptr_t>(this));
  wakeReceive_.bind(wake);
  wakeSend_.connect(wake);
  renderThread_ = std::thread([this] { renderLoop(); });
}

Worker::~Worker() {
  {
    std::lock_guard lock(mutex_);
    quit_ = true;
    if (rendering_) rendering_->stop->request("the worker is stopping");
  }
  ready_.notify_all();
  renderThread_.join();
  std::error_code ec;
  fs::remove_all(scratch_, ec);
}

void Worker::log(const std::string& line) const {
  if (settings_.verbose) std::fprintf(stderr, "ribfarm-worker %s: %s\n", settings_.host.c_str(), line.c_str());
}

void Worker::send(v1::Envelope e) {
  if (socket_ && proto::sendEnvelope(*socket_, std::move(e))) lastSent_ = Clock::now();
}

void Worker::connect() {
  watch_.reset();
  socket_ = std::make_unique<zmq::socket_t>(context_, zmq::socket_type::dealer);
  socket_->set(zmq::sockopt::linger, 0);
  socket_->set(zmq::sockopt::sndhwm, 0);
  socket_->set(zmq::sockopt::rcvhwm, 0);
  if (settings_.curve) proto::applyCurveClient(*socket_, *settings_.curve);
  watch_ = std::make_unique<proto::ConnectionWatch>(context_, *socket_, target_,
                                                   settings_.curve ? &*settings_.curve : nullptr, "worker");
  socket_->connect(target_);
  // Tasks leased on the old connection are the coordinator's to hand out again.
  pending_.clear();
  {
    std::lock_guard lock(mutex_);
    queue_.clear();
  }
  v1::Envelope e;
  v1::WorkerHello* h = e.mutable_hello();
  h->set_host(settings_.host);
  h->set_cores(std::thread::hardware_concurrency());
  h->set_memory_bytes(memoryBytes());
  h->set_version(RIBFARM_VERSION);
  h->set_slots(uint32_t(std::max(1, settings_.slots)));
  if (crashed_) *h->mutable_crashed() = *crashed_;  // until the coordinator has heard it once
  send(std::move(e));
  lastHeard_ = Clock::now();
  log("connecting to " + target_);
}

void Worker::moveOn(const std::string& leader) {
  if (!leader.empty() && leader != target_) {
    target_ = leader;
    return;
  }
  const auto at = std::find(endpoints_.begin(), endpoints_.end(), target_);
  target_ = at == endpoints_.end() || at + 1 == endpoints_.end() ? endpoints_.front() : *(at + 1);
}

void Worker::run(const std::atomic<bool>& stop) {
  connect();
  while (!stop.load()) {
    zmq::pollitem_t items[] = {{socket_->handle(), 0, ZMQ_POLLIN, 0},
                               {wakeReceive_.handle(), 0, ZMQ_POLLIN, 0},
                               {watch_->monitor().handle(), 0, ZMQ_POLLIN, 0}};
    if (!proto::pollFor(items, 3, std::chrono::milliseconds(100))) continue;
    if (items[2].revents & ZMQ_POLLIN)
      if (auto failure = watch_->read(); failure && failure->message != problem_) {
        problem_ = failure->message;
        // A refused handshake is said even with --quiet: the worker cannot work until
        // someone fixes it. Nothing listening may be a coordinator restarting.
        if (settings_.verbose || failure->kind != proto::ConnectFailure::kNothingListening)
          std::fprintf(stderr, "ribfarm-worker %s: %s; trying again\n", settings_.host.c_str(), problem_.c_str());
      }
    if (items[0].revents & ZMQ_POLLIN)
      while (auto in = proto::receiveEnvelope(*socket_, false)) {
        lastHeard_ = Clock::now();
        backoff_ = std::chrono::milliseconds(250);
        if (in->envelope.has_not_leader()) {
          const v1::NotLeader& standby = in->envelope.not_leader();
          log("coordinator " + target_ + " stands by (" + standby.reason() + ")");
          // The leader it names is the one just left for its silence, or none leads: this
          // standby is asked again in a moment (it may be taking over). A leader left longer
          // ago than a silence takes is tried again: it may only have been starting.
          const bool leftJustNow = standby.leader() == silent_ &&
                                   Clock::now() - silentSince_ < proto::kHeartbeatInterval * proto::kHeartbeatLiveness;
          if (standby.leader().empty() || leftJustNow)
            std::this_thread::sleep_for(std::chrono::milliseconds(500));
          else
            moveOn(standby.leader());
          connect();
          break;
        }
        silent_.clear();
        if (!problem_.empty()) {
          problem_.clear();
          log("connected to " + target_);
        }
        if (in->envelope.has_reconnect()) {
          log("coordinator asks for a new hello: " + in->envelope.reconnect().reason());
          connect();
          break;
        }
        handle(in->envelope);
      }
    if (items[1].revents & ZMQ_POLLIN) {
      zmq::message_t m;
      while (wakeReceive_.recv(m, zmq::recv_flags::dontwait)) {
      }
    }
    watchRender();
    std::deque<v1::TaskResult> done;
    {
      std::lock_guard lock(mutex_);
      done.swap(results_);
    }
    for (v1::TaskResult& r : done) {
      v1::Envelope e;
      *e.mutable_result() = std::move(r);
      send(std::move(e));
    }
    const auto now = Clock::now();
    if (now - lastSent_ >= proto::kHeartbeatInterval) {
      v1::Envelope beat;
      beat.mutable_heartbeat();
      send(std::move(beat));
    }
    if (now - lastHeard_ > proto::kHeartbeatInterval * proto::kHeartbeatLiveness) {
      // Silence is news only when the connection did not say why.
      if (problem_.empty())
        log("coordinator silent for " + std::to_string(proto::kHeartbeatLiveness) + " s; reconnecting in " +
            std::to_string(backoff_.count()) + " ms");
      std::this_thread::sleep_for(backoff_);
      backoff_ = std::min(backoff_ * 2, std::chrono::milliseconds(4000));
      // On to the next coordinator given, or back to the one given from a leader a standby
      // named (a Service's pod that went away).
      if (endpoints_.size() > 1 || target_ != endpoints_.front()) {
        silent_ = target_;
        silentSince_ = Clock::now();
        moveOn();
      }
      connect();
    }
  }
  // Stopping: the coordinator hears it now, not after three silent heartbeats, and leases the
  // tasks in hand elsewhere. The socket waits a moment on close for the message to leave.
  v1::Envelope bye;
  bye.mutable_goodbye()->set_reason("stopping");
  send(std::move(bye));
  if (socket_) socket_->set(zmq::sockopt::linger, 1000);
}

void Worker::handle(const v1::Envelope& e) {
  crashed_.reset();  // the coordinator answers: it has the hello that told it
  switch (e.body_case()) {
    case v1::Envelope::kOffer: offer(e.offer()); break;
    case v1::Envelope::kBlobReply: blob(e.blob_reply()); break;
    case v1::Envelope::kRevoked: revoked(e.revoked()); break;
    case v1::Envelope::kVerdict:
      // A revoked lease's answer is rejected as expected: only the others are news.
      if (!e.verdict().accepted() && !revokedLeases_.erase(e.verdict().lease_id()))
        log("task " + std::to_string(e.verdict().task_id()) + " result rejected: " + e.verdict().reason());
      break;
    default: break;
  }
}

void Worker::fail(const v1::TaskOffer& o, const std::string& error) {
  v1::Envelope e;
  v1::TaskResult* r = e.mutable_result();
  *r = resultFor(o);
  r->set_ok(false);
  r->set_error(error);
  send(std::move(e));
}

void Worker::offer(const v1::TaskOffer& o) {
  if (o.noop()) {
    v1::Envelope e;
    v1::TaskResult* r = e.mutable_result();
    *r = resultFor(o);
    r->set_ok(true);
    send(std::move(e));
    return;
  }
  Pending p{o, {}};
  std::vector<const v1::TaskFile*> files{&o.rib()};
  for (const v1::TaskFile& f : o.files()) files.push_back(&f);
  v1::Envelope request;
  for (const v1::TaskFile* f : files) {
    if (!farm::isSafeRelativePath(f->path())) {
      fail(o, "task file \"" + f->path() + "\" is outside the job (absolute or with \"..\")");
      return;
    }
    // Checked against its hash each time: a cached file changed on disk is fetched again.
    if (!cache_.intact(f->hash()) && p.missing.insert(f->hash()).second)
      request.mutable_blob_request()->add_hashes(f->hash());
  }
  pending_[o.lease_id()] = std::move(p);
  if (request.has_blob_request()) send(std::move(request));
  startReady();
}

void Worker::blob(const v1::BlobReply& b) {
  std::string error;
  if (b.missing()) error = "the coordinator has no blob " + farm::hexOf(b.hash());
  else if (!cache_.putVerified(b.hash(), b.data())) error = "blob " + farm::hexOf(b.hash()) + " does not match its hash";
  for (auto it = pending_.begin(); it != pending_.end();) {
    if (!it->second.missing.erase(b.hash())) {
      ++it;
      continue;
    }
    if (!error.empty()) {
      fail(it->second.offer, error);
      it = pending_.erase(it);
    } else {
      ++it;
    }
  }
  startReady();
}

// A task not yet rendering is dropped and answered at once; one rendering stops, and its
// result follows from the render thread. Either answer frees the task's slot.
void Worker::revoked(const v1::LeaseRevoked& r) {
  const std::string why = "not rendered: " + r.reason();
  if (revokedLeases_.size() > 4096) revokedLeases_.clear();  // answers lost on the way
  revokedLeases_.insert(r.lease_id());
  if (auto p = pending_.find(r.lease_id()); p != pending_.end()) {
    fail(p->second.offer, why);
    pending_.erase(p);
    return;
  }
  std::optional<std::pair<v1::TaskOffer, std::string>> dropped;
  {
    std::lock_guard lock(mutex_);
    if (rendering_ && rendering_->offer->lease_id() == r.lease_id()) {
      rendering_->stop->request(r.reason());
      return;
    }
    auto queued = std::find_if(queue_.begin(), queue_.end(),
                               [&](const auto& task) { return task.first.lease_id() == r.lease_id(); });
    if (queued == queue_.end()) return;  // its result is on its way already
    dropped = std::move(*queued);
    queue_.erase(queued);
  }
  std::error_code ec;
  fs::remove_all(dropped->second, ec);
  fail(dropped->first, why);
}

void Worker::watchRender() {
  const auto now = Clock::now();
  if (now - lastWatched_ < std::chrono::milliseconds(100)) return;
  lastWatched_ = now;
  std::lock_guard lock(mutex_);
  if (!rendering_) return;
  const v1::TaskOffer& o = *rendering_->offer;
  const double seconds = std::chrono::duration<double>(now - rendering_->started).count();
  if (o.max_seconds() > 0 && seconds > o.max_seconds())
    rendering_->stop->request("it ran past the task's limit of " + secondsText(o.max_seconds()) + " (--max-task-seconds)");
  if (const uint64_t grown = rendering_->memory->growthNow(); o.max_memory_bytes() > 0 && grown > o.max_memory_bytes())
    rendering_->stop->request("its memory grew by " + std::to_string(grown) + " bytes, past the task's limit of " +
                              std::to_string(o.max_memory_bytes()));
}

// Tasks with every blob at hand get their sandbox (hard links into the cache, so eviction
// cannot pull a file from under a render) and go to the render thread.
void Worker::startReady() {
  for (auto it = pending_.begin(); it != pending_.end();) {
    if (!it->second.missing.empty()) {
      ++it;
      continue;
    }
    const v1::TaskOffer& o = it->second.offer;
    const std::string sandbox = scratch_ + "/" + std::to_string(o.lease_id());
    std::error_code ec;
    fs::remove_all(sandbox, ec);
    std::string error;
    std::vector<const v1::TaskFile*> files{&o.rib()};
    for (const v1::TaskFile& f : o.files()) files.push_back(&f);
    for (const v1::TaskFile* f : files) {
      if (!cache_.has(f->hash())) {
        error = "blob " + farm::hexOf(f->hash()) + " left the cache before its task started";
        break;
      }
      cache_.touch(f->hash());
      fs::path target = fs::path(sandbox) / f->path();
      fs::create_directories(target.parent_path(), ec);
      fs::create_hard_link(cache_.pathOf(f->hash()), target, ec);
      if (ec) fs::copy_file(cache_.pathOf(f->hash()), target, fs::copy_options::overwrite_existing, ec);
      if (ec) {
        error = "cannot place " + f->path() + " in the task's sandbox: " + ec.message();
        break;
      }
    }
    if (!error.empty()) {
      fail(o, error);
      fs::remove_all(sandbox, ec);
    } else {
      std::lock_guard lock(mutex_);
      queue_.emplace_back(o, sandbox);
      ready_.notify_one();
    }
    it = pending_.erase(it);
  }
}

void Worker::renderLoop() {
  std::optional<Clock::time_point> previousEnd;  // of the last task: the idle gap since
  while (true) {
    std::pair<v1::TaskOffer, std::string> task;
    TaskStop stop;
    std::optional<TaskMemory> memory;
    Clock::time_point start;
    {
      std::unique_lock lock(mutex_);
      ready_.wait(lock, [&] { return quit_ || !queue_.empty(); });
      if (quit_) return;
      task = std::move(queue_.front());
      queue_.pop_front();
      start = Clock::now();
      memory.emplace();
      rendering_ = Rendering{&task.first, start, &*memory, &stop};
    }
    const double waited = previousEnd ? std::chrono::duration<double>(start - *previousEnd).count() : 0;
    if (!task.first.noop()) renderingTask(task.first);
    v1::TaskResult r = renderTask(task.first, task.second, settings_.threads, stop);
    renderingDone();
    {
      std::lock_guard lock(mutex_);
      rendering_.reset();
    }
    r.set_peak_memory_bytes(memory->peakGrowth());
    std::error_code ec;
    fs::remove_all(task.second, ec);
    previousEnd = Clock::now();
    r.set_task_seconds(std::chrono::duration<double>(*previousEnd - start).count());
    r.set_wait_seconds(waited);
    {
      std::lock_guard lock(mutex_);
      results_.push_back(std::move(r));
    }
    wakeSend_.send(zmq::str_buffer("r"), zmq::send_flags::dontwait);
  }
}

}  // namespace ribfarm::worker
