#pragma once
// One of the coordinators on one PostgreSQL database (--state postgresql://...), of which
// the one holding the LeaderLease leads. Standing by it binds the endpoint as a
// StandbyEndpoint (NotLeader to every request) and its metrics port (ribfarm_leader 0), and
// nothing else: no RIB port, no state written. Once it holds the lease it makes a Coordinator
// under it, which loads the state from the database as any start does, and leads until the
// lease goes or it is stopped; then it stands by again. A lone coordinator on PostgreSQL is
// one of these too: it leads as soon as no other does.
#include <atomic>
#include <functional>
#include <memory>
#include <string>

#include "server/Coordinator.h"

namespace ribfarm::server {

class CoordinatorReplica {
 public:
  // What serves beside a leading Coordinator (the web monitor) and ends with its term.
  using LeadingTerm = std::shared_ptr<void>;
  // `advertised`: the endpoint standbys name while this one leads. `leading` is called with
  // each Coordinator made, before it serves (the daemon says where it listens and starts
  // what moves with the leader); what it returns is released when the term ends.
  CoordinatorReplica(CoordinatorSettings settings, std::string advertised,
                     std::function<LeadingTerm(Coordinator&)> leading);

  // Stands by and leads, in turn, until `stop` becomes true; the lease is given up then.
  void run(const std::atomic<bool>& stop);

 private:
  void standBy(LeaderLease& lease, const std::atomic<bool>& stop);
  void log(const std::string& line) const;

  CoordinatorSettings settings_;
  std::string advertised_;
  std::function<LeadingTerm(Coordinator&)> leading_;
  FarmCounters standbyCounters_;  // what the metrics port says while standing by
};

}  // namespace ribfarm::server
