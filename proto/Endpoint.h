#pragma once
// A ZeroMQ endpoint as a user gives it on a command line or in a config file: tcp://HOST:PORT,
// ipc://PATH or inproc://NAME, and HOST:PORT alone taken as tcp://HOST:PORT. Anything else
// is refused before it reaches libzmq, whose only word for it is "Invalid argument".
#include <CLI/CLI.hpp>

#include <optional>
#include <string>
#include <vector>

namespace ribfarm::proto {

// The endpoint `text` means; nullopt with `error` naming the accepted forms.
std::optional<std::string> parseEndpoint(const std::string& text, std::string& error);

// The CLI11 transform for an endpoint option: the value becomes parseEndpoint's, or the
// option is refused (a usage error naming it).
CLI::Validator endpointOption();

// Coordinators on one PostgreSQL database, of which one leads: "A,B" (each an endpoint as
// above) as a worker's or client's --coordinator takes them. endpointListOption() is its
// transform; splitEndpoints() the endpoints of a value it let through.
std::optional<std::string> parseEndpointList(const std::string& text, std::string& error);
CLI::Validator endpointListOption();
std::vector<std::string> splitEndpoints(const std::string& list);

}  // namespace ribfarm::proto
