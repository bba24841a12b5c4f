#pragma once
// Which of the coordinators on one PostgreSQL database leads: the one holding the leader
// lease, a row (coordinator_leader: holder, advertised endpoint, epoch, expiry) that its
// holder renews every second, on a connection and thread of its own so a long turn cannot
// delay it. The expiry is the database's clock (its clock at each renewal + 5 s); a holder
// counts itself leading only until 3 s after it sent its last renewal that succeeded, on its
// own steady clock, so a leader cut off from the database has stopped leading 2 s before
// any standby can see its lease lapse and take it (epoch + 1). The others look twice a second.
// The three times are the coordinator's options (LeaseTimings); those are their defaults.
//
// Fencing beside the clocks: every turn of the leader reads the epoch with the row
// share-locked (StateStore::leaderEpoch) and commits only while it is its own; a takeover
// locks the row for update, so it waits for a turn in progress, and then ends the old
// holder's sessions (found by their application_name, the holder's name), so a stalled old
// leader's open transaction is rolled back and its locks go.
#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "server/LeaseTimings.h"

struct pg_conn;

namespace ribfarm::server {

// A turn found another coordinator's epoch in the lease row: it is rolled back, and this
// coordinator stops leading.
struct LeadershipLost : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class LeaderLease {
 public:
  using Clock = std::chrono::steady_clock;
  static constexpr std::chrono::milliseconds kStandbyLook{500};  // a standby's look at the row

  // Takes part in the election on the database at `conninfo`; `endpoint` is what a standby
  // tells peers to use while this one leads. `log` gets a line for each change.
  LeaderLease(std::string conninfo, std::string endpoint, std::function<void(const std::string&)> log,
              LeaseTimings timings = {});
  ~LeaderLease();  // stops; the lease, when held, is given up (expired now) for a standby
  LeaderLease(const LeaderLease&) = delete;
  LeaderLease& operator=(const LeaderLease&) = delete;

  // This coordinator's name: host, pid and a random part; its sessions' application_name.
  const std::string& holder() const { return holder_; }
  // The epoch held now; 0 while standing by.
  uint64_t epoch() const { return epoch_.load(); }
  // True while the lease of `epoch` is held and was renewed within LeaseTimings::lead.
  bool leading(uint64_t epoch) const {
    return epoch != 0 && epoch_.load() == epoch && Clock::now().time_since_epoch().count() < leadsUntil_.load();
  }
  // The endpoint the leader advertises, as last read; empty when none leads.
  std::string leader() const;
  // True once the first look at the lease is over (taken or not, or the database unreachable).
  bool looked() const { return looked_.load(); }
  // Leases this coordinator took from another holder.
  uint64_t takeovers() const { return takeovers_.load(); }
  // Stops leading under `epoch` (its coordinator ended): the lease is given up for the others.
  void stepDown(uint64_t epoch);

 private:
  void watch();
  bool connected();
  void makeTable();
  void tryTake();
  void renew();
  void release(uint64_t epoch);
  // The rows of `sql` run with text parameters; nullopt on an error, whose reason is logged
  // (once until it changes) and whose SQLSTATE goes to `sqlState`.
  using Rows = std::vector<std::vector<std::string>>;
  std::optional<Rows> query(const std::string& sql, const std::vector<std::string>& params = {},
                            std::string* sqlState = nullptr);
  void problem(const std::string& why);

  const std::string conninfo_, endpoint_, holder_;
  const std::function<void(const std::string&)> log_;
  const LeaseTimings timings_;
  pg_conn* conn_ = nullptr;  // the watch thread's
  std::atomic<uint64_t> epoch_{0};
  std::atomic<Clock::rep> leadsUntil_{0};
  std::atomic<uint64_t> takeovers_{0};
  std::atomic<bool> stop_{false}, looked_{false};
  std::atomic<uint64_t> releasing_{0};  // an epoch stepped down from, to give up in the row
  std::atomic<Clock::time_point> notBefore_{};  // no try to take before (after a step-down)
  mutable std::mutex mutex_;  // leader_
  std::string leader_;
  std::string lastProblem_;
  uint64_t seenEpoch_ = 0;  // the epoch whose leader was last logged
  std::thread thread_;
};

}  // namespace ribfarm::server
