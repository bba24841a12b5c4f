#pragma once
// RiBegin("ribfarm://HOST:PORT"): the RIB goes to a coordinator's raw RIB port over TCP, as
// the context writes it, so the farm renders each frame while the program is still making
// the next. At the end of the stream the coordinator answers one line on the connection.
#include <string>
#include <string_view>

namespace ribfarm::ri {

constexpr std::string_view kCoordinatorScheme = "ribfarm://";

// Connects to the HOST:PORT after the scheme; the socket. Throws RiError (RIE_NOFILE) naming
// the address when it cannot.
int connectToCoordinator(const std::string& url);
// Ends the stream (half-closes the socket) and reads the coordinator's answer ("job N
// submitted" or "job N failed: ..."); the socket stays open for the caller to close.
std::string coordinatorAnswer(int socket);

}  // namespace ribfarm::ri
