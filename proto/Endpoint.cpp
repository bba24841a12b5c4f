#include "proto/Endpoint.h"

#include <algorithm>
#include <charconv>

namespace ribfarm::proto {
namespace {

// "HOST:PORT" with a port 1..65535 (or "*", a port the system picks when binding).
bool hostAndPort(const std::string& text) {
  const size_t colon = text.rfind(':');
  if (colon == std::string::npos || colon == 0) return false;
  const std::string port = text.substr(colon + 1);
  if (port == "*") return true;
  int value = 0;
  auto [end, ec] = std::from_chars(port.data(), port.data() + port.size(), value);
  return ec == std::errc() && end == port.data() + port.size() && value >= 1 && value <= 65535;
}

}  // namespace

std::optional<std::string> parseEndpoint(const std::string& text, std::string& error) {
  const size_t scheme = text.find("://");
  if (scheme == std::string::npos && hostAndPort(text)) return "tcp://" + text;
  const std::string kind = scheme == std::string::npos ? std::string() : text.substr(0, scheme);
  const std::string rest = scheme == std::string::npos ? std::string() : text.substr(scheme + 3);
  if (kind == "tcp" && hostAndPort(rest)) return text;
  if ((kind == "ipc" || kind == "inproc") && !rest.empty()) return text;
  error = "\"" + text + "\" is not an endpoint: give tcp://HOST:PORT (or HOST:PORT), ipc://PATH or inproc://NAME";
  return std::nullopt;
}

std::vector<std::string> splitEndpoints(const std::string& list) {
  std::vector<std::string> out;
  for (size_t at = 0; at <= list.size();) {
    const size_t comma = std::min(list.find(',', at), list.size());
    out.push_back(list.substr(at, comma - at));
    at = comma + 1;
  }
  return out;
}

std::optional<std::string> parseEndpointList(const std::string& text, std::string& error) {
  std::string out;
  for (const std::string& one : splitEndpoints(text)) {
    auto endpoint = parseEndpoint(one, error);
    if (!endpoint) return std::nullopt;
    out += (out.empty() ? "" : ",") + *endpoint;
  }
  return out;
}

CLI::Validator endpointListOption() {
  return CLI::Validator(
      [](std::string& value) {
        std::string error;
        if (auto list = parseEndpointList(value, error)) value = *list;
        return error;
      },
      "ENDPOINT[,ENDPOINT...]");
}

CLI::Validator endpointOption() {
  return CLI::Validator(
      [](std::string& value) {
        std::string error;
        if (auto endpoint = parseEndpoint(value, error)) value = *endpoint;
        return error;
      },
      "ENDPOINT");
}

}  // namespace ribfarm::proto
