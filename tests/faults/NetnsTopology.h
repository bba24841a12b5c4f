#pragma once
// A star of network namespaces for one fault run: a hub namespace (the coordinator's) with
// one veth link to each spoke namespace (a worker's), plus one link from the test's own
// namespace to the hub so the test can talk to the coordinator. Names carry the test's
// process id, so parallel runs never collide, and a run that was killed before it could
// clean up is swept by the next one (its pid is gone). Links can be cut and restored, and
// given random packet loss with iptables' statistic match (tc netem is unavailable here).
//
// For a farm of several coordinators the hub is a router: each coordinator has a host
// namespace of its own with a link to the hub (the workers reach it through the hub) and
// one from the test's namespace, one address reached from both; a database host has a link
// to each coordinator host, which can be cut alone (the coordinator still reaches its workers).
#include <sys/types.h>

#include <string>
#include <vector>

namespace ribfarm::faults {

class NetnsTopology {
 public:
  // Creates the hub and `spokes` spoke namespaces. Throws std::runtime_error (with the
  // failing command and its output) when a namespace or link cannot be made.
  explicit NetnsTopology(int spokes);
  ~NetnsTopology();  // deletes every namespace (which deletes their links)
  NetnsTopology(const NetnsTopology&) = delete;
  NetnsTopology& operator=(const NetnsTopology&) = delete;

  const std::string& hub() const { return hub_; }
  const std::string& spoke(int i) const { return spokes_.at(size_t(i)); }
  int spokeCount() const { return int(spokes_.size()); }
  // The hub's address as the test's namespace reaches it, and as spoke i reaches it.
  const std::string& hubAddressFromTest() const { return hubFromTest_; }
  std::string hubAddressFromSpoke(int i) const;

  // Takes spoke i's link down (the hub sees silence, nothing is reset) or up again.
  void setSpokeLink(int i, bool up);
  // Drops `probability` of the packets in and out of spoke i; 0 removes the rule.
  void setSpokeLoss(int i, double probability);

  // Adds coordinator host k (0, 1, ... in order of the calls) and returns k.
  int addCoordinatorHost();
  const std::string& coordinatorHost(int k) const { return coordinators_.at(size_t(k)); }
  int coordinatorHostCount() const { return int(coordinators_.size()); }
  // Coordinator host k's address, the same from the test's namespace and from every spoke.
  std::string coordinatorAddress(int k) const;
  // Adds the database host, linked to every coordinator host added before.
  void addDatabaseHost();
  const std::string& databaseHost() const { return database_; }
  // The database host's address as coordinator host k reaches it, and every such address
  // ("A,B": what the database listens on).
  std::string databaseAddressFrom(int k) const;
  std::string databaseAddresses() const;
  // Takes the database host's end of its link to coordinator host k down (that host sees
  // silence) or up again.
  void setDatabaseLink(int k, bool up);

  // Deletes namespaces and unmounts scratch mounts left by fault runs whose process is gone.
  static void sweepStale();
  // The prefix every name and scratch directory of this process starts with.
  static std::string runPrefix();

 private:
  void teardown();

  std::string hub_, hubFromTest_, rootLink_, run_, database_;
  std::vector<std::string> spokes_, coordinators_;
  std::vector<double> loss_;
};

// Runs `args` in namespace `netns` (empty: this one); its exit status, output in `output`.
int runIn(const std::string& netns, const std::vector<std::string>& args, std::string& output);
// Same, throwing std::runtime_error with the command and its output when it does not exit 0.
void mustRun(const std::string& netns, const std::vector<std::string>& args);

}  // namespace ribfarm::faults
