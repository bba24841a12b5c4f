#include "server/RibPortAccess.h"

#include <arpa/inet.h>
#include <sodium.h>

#include <fstream>

namespace ribfarm::server {

std::optional<Ipv4Network> parseIpv4Network(const std::string& text) {
  const size_t slash = text.find('/');
  const std::string host = text.substr(0, slash);
  int bits = 32;
  if (slash != std::string::npos) {
    const std::string b = text.substr(slash + 1);
    if (b.empty() || b.size() > 2 || b.find_first_not_of("0123456789") != std::string::npos) return std::nullopt;
    bits = std::stoi(b);
    if (bits > 32) return std::nullopt;
  }
  in_addr a{};
  if (inet_pton(AF_INET, host.c_str(), &a) != 1) return std::nullopt;
  Ipv4Network n;
  n.mask = bits == 0 ? 0 : ~uint32_t(0) << (32 - bits);
  n.address = ntohl(a.s_addr) & n.mask;
  return n;
}

std::optional<RibPortAccess> RibPortAccess::make(const std::vector<std::string>& networks, const std::string& tokenFile,
                                                 int maxConnections, int idleSeconds, std::string& error) {
  RibPortAccess access;
  access.maxConnections = maxConnections;
  access.idleSeconds = idleSeconds;
  for (const std::string& text : networks) {
    auto n = parseIpv4Network(text);
    if (!n) {
      error = "--rib-allow \"" + text + "\" is not an IPv4 network like 10.0.0.0/8";
      return std::nullopt;
    }
    access.networks.push_back(*n);
  }
  if (!tokenFile.empty()) {
    std::ifstream in(tokenFile);
    std::getline(in, access.token);
    while (!access.token.empty() && (access.token.back() == '\r' || access.token.back() == ' ')) access.token.pop_back();
    if (!in && access.token.empty()) {
      error = "--rib-token-file " + tokenFile + ": cannot be read";
      return std::nullopt;
    }
    if (access.token.size() < 16) {
      error = "--rib-token-file " + tokenFile + ": the token must be at least 16 characters";
      return std::nullopt;
    }
  }
  return access;
}

bool RibPortAccess::allows(uint32_t address) const {
  if (networks.empty() && token.empty()) return (address >> 24) == 127;
  for (const Ipv4Network& n : networks)
    if (n.contains(address)) return true;
  return false;
}

bool RibPortAccess::tokenMatches(const std::string& line) const {
  const std::string expected = kRibTokenPrefix + token;
  if (token.empty() || line.size() != expected.size()) return false;
  return sodium_memcmp(line.data(), expected.data(), line.size()) == 0;
}

}  // namespace ribfarm::server
