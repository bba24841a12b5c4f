#include "client/ri/CoordinatorSocket.h"

#include <netdb.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "client/ri/RiError.h"

namespace ribfarm::ri {

int connectToCoordinator(const std::string& url) {
  const std::string address = url.substr(kCoordinatorScheme.size());
  const size_t colon = address.rfind(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == address.size())
    throw RiError(RIE_NOFILE, RIE_SEVERE, "\"" + url + "\": expected ribfarm://HOST:PORT");
  const std::string host = address.substr(0, colon), port = address.substr(colon + 1);
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* found = nullptr;
  if (int rc = getaddrinfo(host.c_str(), port.c_str(), &hints, &found); rc != 0)
    throw RiError(RIE_NOFILE, RIE_SEVERE, "\"" + url + "\": " + gai_strerror(rc));
  int fd = -1, error = 0;
  for (addrinfo* a = found; a && fd < 0; a = a->ai_next) {
    fd = socket(a->ai_family, a->ai_socktype | SOCK_CLOEXEC, a->ai_protocol);
    if (fd >= 0 && connect(fd, a->ai_addr, a->ai_addrlen) != 0) {
      error = errno;
      ::close(fd);
      fd = -1;
    }
  }
  freeaddrinfo(found);
  if (fd < 0) throw RiError(RIE_NOFILE, RIE_SEVERE, "\"" + url + "\": " + std::strerror(error ? error : errno));
  return fd;
}

std::string coordinatorAnswer(int socket) {
  shutdown(socket, SHUT_WR);
  std::string answer;
  char buffer[512];
  for (ssize_t n; (n = read(socket, buffer, sizeof buffer)) != 0;) {
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) break;
    answer.append(buffer, size_t(n));
  }
  while (!answer.empty() && (answer.back() == '\n' || answer.back() == '\r')) answer.pop_back();
  return answer;
}

}  // namespace ribfarm::ri
