#pragma once
// Who may use the web monitor, when it has a token: a request that brings it as
// "Authorization: Bearer TOKEN" (scripts), or as the cookie that GET /login?token=TOKEN sets
// (the page: an EventSource and an <img> send cookies, not headers). The cookie is HttpOnly
// and SameSite=Strict, so another site's page cannot make the browser act with it. Tokens are
// compared in constant time.
#include <optional>
#include <string>
#include <string_view>

namespace ribfarm::web {

inline constexpr const char* kTokenCookie = "ribfarm_token";

class WebAuth {
 public:
  // No token: every request is let in (loopback only, WebSettings.h).
  explicit WebAuth(std::optional<std::string> token) : token_(std::move(token)) {}

  bool required() const { return token_.has_value(); }
  // Whether a request with these header values (empty when absent) is let in.
  bool allows(std::string_view authorization, std::string_view cookie) const;
  // Whether `candidate` (the login query's) is the token.
  bool matches(std::string_view candidate) const;
  // The Set-Cookie value that carries the token, over HTTPS marked Secure.
  std::string cookie(bool secure) const;

 private:
  std::optional<std::string> token_;
};

// The value of cookie `name` in a Cookie header, or "".
std::string_view cookieValue(std::string_view header, std::string_view name);

}  // namespace ribfarm::web
