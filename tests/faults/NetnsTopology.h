#pragma once
// A star of network namespaces for one fault run: a hub namespace (the coordinator's) with
// one veth link to each spoke namespace (a worker's), plus one link from the test's own
// namespace to the hub so the test can talk to the coordinator. Names carry the test's
// process id, so parallel runs never collide, and a run that was killed before it could
// clean up is swept by the next one (its pid is gone). Links can be cut and restored, and
// given random packet loss with iptables' statistic match (tc netem is unavailable here).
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

  // Deletes namespaces and unmounts scratch mounts left by fault runs whose process is gone.
  static void sweepStale();
  // The prefix every name and scratch directory of this process starts with.
  static std::string runPrefix();

 private:
  void teardown();

  std::string hub_, hubFromTest_, rootLink_;
  std::vector<std::string> spokes_;
  std::vector<double> loss_;
};

// Runs `args` in namespace `netns` (empty: this one); its exit status, output in `output`.
int runIn(const std::string& netns, const std::vector<std::string>& args, std::string& output);
// Same, throwing std::runtime_error with the command and its output when it does not exit 0.
void mustRun(const std::string& netns, const std::vector<std::string>& args);

}  // namespace ribfarm::faults
