#include "server/CrashReports.h"

#include <cstring>

namespace ribfarm::server {

std::string killedWorkerText(int signal) {
  const char* abbrev = signal > 0 && signal < 65 ? sigabbrev_np(signal) : nullptr;
  return "task killed its worker (signal " + std::to_string(signal) + (abbrev ? std::string(", SIG") + abbrev : std::string()) +
         ")";
}

void LostLeases::add(uint64_t leaseId, LostLease lease) {
  leases_[leaseId] = std::move(lease);
  while (leases_.size() > kKept) leases_.erase(leases_.begin());
}

std::optional<LostLease> LostLeases::claim(const ribfarm::v1::TaskCrash& crash) {
  auto lost = leases_.find(crash.lease_id());
  if (lost == leases_.end() || lost->second.secret != crash.lease_token() || lost->second.task != crash.task_id())
    return std::nullopt;
  LostLease claimed = std::move(lost->second);
  leases_.erase(lost);
  return claimed;
}

std::optional<std::string> rewrittenJobError(const std::string& jobError, const std::string& was, const std::string& now) {
  const size_t at = jobError.find(": " + was);
  if (at == std::string::npos || at + 2 + was.size() != jobError.size()) return std::nullopt;
  return jobError.substr(0, at + 2) + now;
}

}  // namespace ribfarm::server
