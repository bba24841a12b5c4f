#pragma once
// How the coordinator's web monitor (WebServer.h) is served: its port (off when < 0; 0: one
// the system picks), the address it binds, the token that guards it and the TLS certificate.
// On loopback it may go without a token; an address other hosts reach needs one, since the
// API's actions change jobs.
#include <optional>
#include <string>

namespace ribfarm::web {

struct WebSettings {
  int port = -1;
  std::string host = "127.0.0.1";
  std::string tokenFile;  // a file whose first line is the token; "": none (loopback only)
  std::string certFile, keyFile;  // PEM files: HTTPS; both or neither
  std::string cacheDir;  // where thumbnails are kept (the coordinator's state directory's "thumbnails")
};

// True for an address only this host reaches: 127.0.0.0/8, ::1, "localhost".
bool isLoopbackHost(const std::string& host);

// The token the settings' file gives (nullopt without a file), or `error` says why the
// settings cannot serve: a token file that cannot be read or is empty, no token beyond
// loopback, a certificate without its key or a key without its certificate.
std::optional<std::string> webToken(const WebSettings& settings, std::string& error);

}  // namespace ribfarm::web
