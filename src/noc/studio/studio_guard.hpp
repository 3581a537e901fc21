#pragma once
// What every request to `noc studio` must show before any handler sees it (docs/studio.md,
// "Safety"): the session's token (the one printed in the URL), a Host naming the loopback address
// and port the studio listens on (so a DNS-rebound name is refused), an Origin, when the browser
// sends one, of that same address (so no other site's page can post to it), and a body within
// kMaxStudioBody. Pure functions over the request's facts: the server (studio_server.hpp) asks,
// the unit tests ask the same.
#include <cstddef>
#include <string>

namespace noc::studio {

// Request bodies larger than this are refused (a 512² paint target is 256 KiB; a style file at
// most kMaxStyleFileBytes, 1 MiB, and its JSON wrapping).
constexpr std::size_t kMaxStudioBody = std::size_t(4) << 20;

// 32 random bytes from the system's generator, as 64 hex digits. Throws noc::Error (Io) when
// there is no generator.
std::string random_token();

struct RequestFacts {
    std::string method;         // "GET", "POST", ...
    std::string host;           // the Host header ("" when absent)
    std::string origin;         // the Origin header ("" when absent)
    std::string fetch_site;     // Sec-Fetch-Site ("" when absent)
    std::string token;          // the X-Noc-Token header, else the query's token
    std::size_t body_bytes = 0; // the body's length
};

struct Verdict {
    int status = 200;   // 200: allowed; else the HTTP status to answer with
    std::string reason; // one line, for the answer's body
};

// Checks `r` against the session's token and the port the studio listens on.
Verdict check_request(const RequestFacts& r, const std::string& token, int port);

// Whether two strings are equal, in time that depends only on their lengths.
bool same_secret(const std::string& a, const std::string& b);

} // namespace noc::studio
