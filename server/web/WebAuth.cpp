#include "server/web/WebAuth.h"

#include <algorithm>

namespace ribfarm::web {

bool WebAuth::matches(std::string_view candidate) const {
  if (!token_) return true;
  const std::string& token = *token_;
  // Every byte is looked at whatever the first difference: the time says nothing of the token.
  unsigned char difference = candidate.size() != token.size();
  for (size_t i = 0; i < token.size(); ++i) difference |= (i < candidate.size() ? candidate[i] : 0) ^ token[i];
  return difference == 0;
}

bool WebAuth::allows(std::string_view authorization, std::string_view cookie) const {
  if (!token_) return true;
  constexpr std::string_view bearer = "Bearer ";
  if (authorization.substr(0, bearer.size()) == bearer && matches(authorization.substr(bearer.size()))) return true;
  const std::string_view fromCookie = cookieValue(cookie, kTokenCookie);
  return !fromCookie.empty() && matches(fromCookie);
}

std::string WebAuth::cookie(bool secure) const {
  return std::string(kTokenCookie) + "=" + token_.value_or("") + "; Path=/; HttpOnly; SameSite=Strict" +
         (secure ? "; Secure" : "");
}

std::string_view cookieValue(std::string_view header, std::string_view name) {
  while (!header.empty()) {
    const size_t end = std::min(header.find(';'), header.size());
    std::string_view pair = header.substr(0, end);
    header.remove_prefix(std::min(end + 1, header.size()));
    while (!pair.empty() && pair.front() == ' ') pair.remove_prefix(1);
    if (pair.size() > name.size() && pair.substr(0, name.size()) == name && pair[name.size()] == '=')
      return pair.substr(name.size() + 1);
  }
  return {};
}

}  // namespace ribfarm::web
