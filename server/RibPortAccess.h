#pragma once
// Who may send raw RIB to the coordinator's RIB port: connections from the configured
// networks (IPv4 CIDR, e.g. 10.1.0.0/16), or from anywhere when the stream's first line is
// "##ribfarm-token TOKEN" with the configured token (a RIB structure comment, so the same
// bytes still read as RIB; the line is taken off before the RIB becomes a job). With
// neither configured only loopback may send. Also bounds the connections open at once and
// how long a connection may stay silent.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace ribfarm::server {

struct Ipv4Network {
  uint32_t address = 0;  // host byte order
  uint32_t mask = 0;
  bool contains(uint32_t a) const { return (a & mask) == address; }
};

// "A.B.C.D/N" or "A.B.C.D"; nullopt when it is neither.
std::optional<Ipv4Network> parseIpv4Network(const std::string& text);

struct RibPortAccess {
  std::vector<Ipv4Network> networks;  // empty (and no token): 127.0.0.0/8
  std::string token;                  // empty: no token accepted
  int maxConnections = 16;            // streams being read at once; more are refused
  int idleSeconds = 60;               // a stream silent this long is cut off
  // Once let in (token or network), a stream must average this many bytes a second from its
  // 10th second on, or it is cut off (0: no minimum): a trickle cannot hold a slot.
  int minBytesPerSecond = 1024;

  // Reads the CIDR list and the token file; nullopt with `error` when either is unusable.
  static std::optional<RibPortAccess> make(const std::vector<std::string>& networks, const std::string& tokenFile,
                                           int maxConnections, int idleSeconds, std::string& error);
  bool allows(uint32_t address) const;
  // The first line of a stream is the token line with this access's token (constant time).
  bool tokenMatches(const std::string& line) const;
};

constexpr const char* kRibTokenPrefix = "##ribfarm-token ";

}  // namespace ribfarm::server
