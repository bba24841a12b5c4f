#include "server/LeaseTimings.h"

#include <cstdio>

namespace ribfarm::server {

std::string secondsText(std::chrono::milliseconds t) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", double(t.count()) / 1000.0);
  return text;
}

std::string LeaseTimings::problem() const {
  if (renewEvery.count() <= 0 || renewEvery >= lead)
    return "--lease-renew-seconds (" + secondsText(renewEvery) + ") must be above 0 and below --lease-lead-seconds (" +
           secondsText(lead) + ")";
  if (lead >= expiry)
    return "--lease-lead-seconds (" + secondsText(lead) + ") must be below --lease-expiry-seconds (" +
           secondsText(expiry) + "): the margin between them keeps two coordinators from leading at once";
  return {};
}

}  // namespace ribfarm::server
