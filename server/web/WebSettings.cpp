#include "server/web/WebSettings.h"

#include <fstream>

namespace ribfarm::web {

bool isLoopbackHost(const std::string& host) {
  return host == "localhost" || host == "::1" || host.rfind("127.", 0) == 0;
}

std::optional<std::string> webToken(const WebSettings& settings, std::string& error) {
  error.clear();
  if (settings.certFile.empty() != settings.keyFile.empty()) {
    error = "--http-cert and --http-key go together (the certificate and its private key, PEM files)";
    return std::nullopt;
  }
  if (settings.tokenFile.empty()) {
    if (!isLoopbackHost(settings.host))
      error = "--http-host " + settings.host + " is reached from other hosts: its API changes jobs, so it needs "
              "--http-token-file";
    return std::nullopt;
  }
  std::ifstream in(settings.tokenFile);
  std::string token;
  if (!in || !std::getline(in, token)) {
    error = "--http-token-file " + settings.tokenFile + ": cannot be read";
    return std::nullopt;
  }
  while (!token.empty() && (token.back() == '\r' || token.back() == ' ' || token.back() == '\t')) token.pop_back();
  const bool plain = token.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789._~+/=-") ==
                     std::string::npos;
  if (token.size() < 16 || !plain) {
    error = "--http-token-file " + settings.tokenFile + ": its first line must hold a token of 16 characters or more, letters, digits and ._~+/=- (ribfarm keygen's, or openssl rand -hex 32)";
    return std::nullopt;
  }
  return token;
}

}  // namespace ribfarm::web
