#pragma once
// The leader lease's times (LeaderLease.h), the coordinator's --lease-* options. Leading ends
// before the lease can lapse (lead < expiry: the margin between them is what keeps two
// coordinators from leading at once, with clocks that run at nearly the same rate), and a
// renewal is due before leading ends (renew < lead).
#include <chrono>
#include <string>

namespace ribfarm::server {

struct LeaseTimings {
  std::chrono::milliseconds renewEvery{1000};  // the leader's renewals
  std::chrono::milliseconds expiry{5000};      // the row's expiry after a renewal (the database's clock)
  std::chrono::milliseconds lead{3000};        // leading this long after a renewal's send (the leader's clock)
  // Empty when 0 < renewEvery < lead < expiry; else what is wrong, naming the options.
  std::string problem() const;
};

// "3" for 3000 ms, "2.5" for 2500: a time as the options and the log say it.
std::string secondsText(std::chrono::milliseconds t);

}  // namespace ribfarm::server
