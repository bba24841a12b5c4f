#include "tests/faults/NetnsTopology.h"

#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>

#include "tests/support/farm/FarmHarness.h"

namespace ribfarm::faults {
namespace fs = std::filesystem;

namespace {

constexpr const char* kIp = "/usr/sbin/ip";
constexpr const char* kIptables = "/usr/sbin/iptables";
constexpr const char* kUmount = "/usr/bin/umount";

bool processGone(pid_t pid) { return kill(pid, 0) != 0 && errno == ESRCH; }

// The test's link to the hub gets a /30 of 198.18.0.0/15 (the benchmarking range) chosen
// by the process id (pid_max is 32768 here, so every process has its own).
std::string dotted(uint32_t a) {
  return std::to_string(a >> 24) + "." + std::to_string((a >> 16) & 255) + "." + std::to_string((a >> 8) & 255) +
         "." + std::to_string(a & 255);
}

std::string rootSubnetAddress(int host) {
  const uint32_t base = (198u << 24) | (18u << 16);
  return dotted(base + (uint32_t(getpid()) % 32768u) * 4u + uint32_t(host));
}

// The test's link to coordinator host k (of at most 8) gets a /30 of 100.64.0.0/10 (the
// shared address space, unused here) chosen by the process id and k.
constexpr int kMaxCoordinatorHosts = 8;
std::string coordinatorSubnetAddress(int k, int host) {
  const uint32_t base = (100u << 24) | (64u << 16);
  return dotted(base + ((uint32_t(getpid()) % 32768u) * kMaxCoordinatorHosts + uint32_t(k)) * 4u + uint32_t(host));
}

// Coordinator host k's link to the hub is 10.0.(100 + k).0/24, its link to the database
// host 10.1.k.0/24 (workers' links are 10.0.i.0/24, i < 100).
std::string coordinatorHubSide(int k) { return "10.0." + std::to_string(100 + k) + ".1"; }
std::string coordinatorHostSide(int k) { return "10.0." + std::to_string(100 + k) + ".2"; }

std::atomic<int> liveTopologies{0};

}  // namespace

int runIn(const std::string& netns, const std::vector<std::string>& args, std::string& output) {
  std::vector<std::string> full;
  if (!netns.empty()) full = {kIp, "netns", "exec", netns};
  full.insert(full.end(), args.begin(), args.end());
  return test::runProgram(full, output);
}

void mustRun(const std::string& netns, const std::vector<std::string>& args) {
  std::string output;
  if (runIn(netns, args, output) == 0) return;
  std::string command = netns.empty() ? "" : "[netns " + netns + "] ";
  for (const std::string& a : args) command += a + " ";
  throw std::runtime_error(command + "failed: " + output);
}

std::string NetnsTopology::runPrefix() { return "ribfarm-faults-" + std::to_string(getpid()); }

NetnsTopology::NetnsTopology(int spokes) {
  // One at a time per process: the test's link uses the process's one /30.
  if (liveTopologies.fetch_add(1) != 0) {
    liveTopologies.fetch_sub(1);
    throw std::runtime_error("one NetnsTopology per process at a time");
  }
  static std::atomic<int> runs{0};
  run_ = std::to_string(runs++);
  const std::string prefix = runPrefix() + "-" + run_;
  hub_ = prefix + "-hub";
  char link[16];  // interface names hold 15 characters
  std::snprintf(link, sizeof link, "rf%dx%s", int(getpid()), run_.c_str());
  rootLink_ = link;
  hubFromTest_ = rootSubnetAddress(2);
  try {
    mustRun({}, {kIp, "netns", "add", hub_});
    mustRun({}, {kIp, "-n", hub_, "link", "set", "lo", "up"});
    mustRun({}, {kIp, "link", "add", rootLink_, "type", "veth", "peer", "name", "test0", "netns", hub_});
    mustRun({}, {kIp, "addr", "add", rootSubnetAddress(1) + "/30", "dev", rootLink_});
    mustRun({}, {kIp, "link", "set", rootLink_, "up"});
    mustRun({}, {kIp, "-n", hub_, "addr", "add", hubFromTest_ + "/30", "dev", "test0"});
    mustRun({}, {kIp, "-n", hub_, "link", "set", "test0", "up"});
    for (int i = 0; i < spokes; ++i) {
      const std::string ns = prefix + "-w" + std::to_string(i);
      const std::string hubSide = "w" + std::to_string(i);
      mustRun({}, {kIp, "netns", "add", ns});
      spokes_.push_back(ns);
      loss_.push_back(0);
      mustRun({}, {kIp, "-n", ns, "link", "set", "lo", "up"});
      mustRun({}, {kIp, "-n", hub_, "link", "add", hubSide, "type", "veth", "peer", "name", "eth0", "netns", ns});
      mustRun({}, {kIp, "-n", hub_, "addr", "add", hubAddressFromSpoke(i) + "/24", "dev", hubSide});
      mustRun({}, {kIp, "-n", hub_, "link", "set", hubSide, "up"});
      mustRun({}, {kIp, "-n", ns, "addr", "add", "10.0." + std::to_string(i) + ".2/24", "dev", "eth0"});
      mustRun({}, {kIp, "-n", ns, "link", "set", "eth0", "up"});
      // Beyond the hub: the coordinator hosts of a farm of several (the hub routes).
      mustRun({}, {kIp, "-n", ns, "route", "add", "default", "via", hubAddressFromSpoke(i)});
    }
  } catch (...) {
    teardown();
    throw;
  }
}

NetnsTopology::~NetnsTopology() { teardown(); }

int NetnsTopology::addCoordinatorHost() {
  const int k = coordinatorHostCount();
  if (k == kMaxCoordinatorHosts || !database_.empty())
    throw std::runtime_error("coordinator hosts: at most 8, all before the database host");
  const std::string ns = runPrefix() + "-" + run_ + "-c" + std::to_string(k);
  mustRun({}, {kIp, "netns", "add", ns});
  coordinators_.push_back(ns);
  mustRun({}, {kIp, "-n", ns, "link", "set", "lo", "up"});
  // Its link to the hub, which now forwards between its links.
  const std::string hubSide = "c" + std::to_string(k);
  mustRun({}, {kIp, "-n", hub_, "link", "add", hubSide, "type", "veth", "peer", "name", "eth0", "netns", ns});
  mustRun({}, {kIp, "-n", hub_, "addr", "add", coordinatorHubSide(k) + "/24", "dev", hubSide});
  mustRun({}, {kIp, "-n", hub_, "link", "set", hubSide, "up"});
  mustRun({}, {kIp, "-n", ns, "addr", "add", coordinatorHostSide(k) + "/24", "dev", "eth0"});
  mustRun({}, {kIp, "-n", ns, "link", "set", "eth0", "up"});
  mustRun({}, {kIp, "-n", ns, "route", "add", "default", "via", coordinatorHubSide(k)});
  mustRun(hub_, {"/usr/sbin/sysctl", "-qw", "net.ipv4.ip_forward=1"});
  // The test's link, whose address on the host's side the hub routes to it too.
  char link[16];
  std::snprintf(link, sizeof link, "rf%dc%s.%d", int(getpid()), run_.c_str(), k);
  mustRun({}, {kIp, "link", "add", link, "type", "veth", "peer", "name", "test0", "netns", ns});
  mustRun({}, {kIp, "addr", "add", coordinatorSubnetAddress(k, 1) + "/30", "dev", link});
  mustRun({}, {kIp, "link", "set", link, "up"});
  mustRun({}, {kIp, "-n", ns, "addr", "add", coordinatorAddress(k) + "/30", "dev", "test0"});
  mustRun({}, {kIp, "-n", ns, "link", "set", "test0", "up"});
  mustRun({}, {kIp, "-n", hub_, "route", "add", coordinatorAddress(k) + "/32", "via", coordinatorHostSide(k)});
  return k;
}

std::string NetnsTopology::coordinatorAddress(int k) const { return coordinatorSubnetAddress(k, 2); }

void NetnsTopology::addDatabaseHost() {
  if (!database_.empty()) throw std::runtime_error("the database host exists");
  database_ = runPrefix() + "-" + run_ + "-db";
  mustRun({}, {kIp, "netns", "add", database_});
  mustRun({}, {kIp, "-n", database_, "link", "set", "lo", "up"});
  for (int k = 0; k < coordinatorHostCount(); ++k) {
    const std::string side = "c" + std::to_string(k);
    mustRun({}, {kIp, "-n", database_, "link", "add", side, "type", "veth", "peer", "name", "db0", "netns",
                 coordinatorHost(k)});
    mustRun({}, {kIp, "-n", database_, "addr", "add", databaseAddressFrom(k) + "/24", "dev", side});
    mustRun({}, {kIp, "-n", database_, "link", "set", side, "up"});
    mustRun({}, {kIp, "-n", coordinatorHost(k), "addr", "add", "10.1." + std::to_string(k) + ".2/24", "dev", "db0"});
    mustRun({}, {kIp, "-n", coordinatorHost(k), "link", "set", "db0", "up"});
  }
}

std::string NetnsTopology::databaseAddressFrom(int k) const { return "10.1." + std::to_string(k) + ".1"; }

std::string NetnsTopology::databaseAddresses() const {
  std::string all;
  for (int k = 0; k < coordinatorHostCount(); ++k) all += (k ? "," : "") + databaseAddressFrom(k);
  return all;
}

void NetnsTopology::setDatabaseLink(int k, bool up) {
  mustRun({}, {kIp, "-n", database_, "link", "set", "c" + std::to_string(k), up ? "up" : "down"});
}

void NetnsTopology::teardown() {
  if (hub_.empty()) return;
  std::string ignored;
  for (const std::string& ns : spokes_) runIn({}, {kIp, "netns", "del", ns}, ignored);
  spokes_.clear();
  for (const std::string& ns : coordinators_) runIn({}, {kIp, "netns", "del", ns}, ignored);  // with the test's links
  coordinators_.clear();
  if (!database_.empty()) runIn({}, {kIp, "netns", "del", database_}, ignored);
  database_.clear();
  runIn({}, {kIp, "netns", "del", hub_}, ignored);  // takes the test's link with it
  hub_.clear();
  liveTopologies.fetch_sub(1);
}

std::string NetnsTopology::hubAddressFromSpoke(int i) const { return "10.0." + std::to_string(i) + ".1"; }

void NetnsTopology::setSpokeLink(int i, bool up) {
  mustRun({}, {kIp, "-n", spoke(i), "link", "set", "eth0", up ? "up" : "down"});
}

void NetnsTopology::setSpokeLoss(int i, double probability) {
  auto rules = [&](const char* action, double p) {
    std::ostringstream ps;
    ps << p;
    for (const char* chain : {"INPUT", "OUTPUT"})
      mustRun(spoke(i), {kIptables, action, chain, "-m", "statistic", "--mode", "random", "--probability", ps.str(),
                         "-j", "DROP"});
  };
  if (loss_.at(size_t(i)) > 0) rules("-D", loss_[size_t(i)]);
  loss_[size_t(i)] = 0;
  if (probability > 0) rules("-A", probability);
  loss_[size_t(i)] = probability;
}

void NetnsTopology::sweepStale() {
  static const std::regex owned("^ribfarm-faults-([0-9]+)-");
  std::string ignored;
  // Scratch mounts first (a tmpfs standing in for a full disk), then the namespaces.
  std::ifstream mounts("/proc/mounts");
  std::string device, point, rest;
  std::vector<std::string> stale;
  while (mounts >> device >> point && std::getline(mounts, rest)) {
    std::smatch m;
    if (point.rfind("/tmp/", 0) != 0) continue;
    const std::string name = point.substr(5);
    if (std::regex_search(name, m, owned) && processGone(pid_t(std::stol(m[1])))) stale.push_back(point);
  }
  for (const std::string& p : stale) runIn({}, {kUmount, "-l", p}, ignored);
  std::string list;
  runIn({}, {kIp, "netns", "list"}, list);
  std::istringstream lines(list);
  std::string line;
  while (std::getline(lines, line)) {
    const std::string name = line.substr(0, line.find(' '));
    std::smatch m;
    if (!std::regex_search(name, m, owned) || !processGone(pid_t(std::stol(m[1])))) continue;
    // What the run left running there (a database server: it does not die with the run).
    std::string pids;
    runIn({}, {kIp, "netns", "pids", name}, pids);
    std::istringstream each(pids);
    for (long pid; each >> pid;) kill(pid_t(pid), SIGKILL);
    runIn({}, {kIp, "netns", "del", name}, ignored);
  }
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator("/tmp", ec)) {
    std::smatch m;
    const std::string name = entry.path().filename().string();
    if (std::regex_search(name, m, owned) && processGone(pid_t(std::stol(m[1])))) fs::remove_all(entry.path(), ec);
  }
}

}  // namespace ribfarm::faults
