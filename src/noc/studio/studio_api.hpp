#pragma once
// The studio's JSON API (docs/studio.md has every route): a request, already past the guard
// (studio_guard.hpp), answered from the session. No sockets here, so the unit tests call it as
// the server does.
#include "noc/studio/studio_session.hpp"

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace noc::studio {

struct ApiRequest {
    std::string method; // GET or POST
    std::string path;   // "/api/render"
    std::map<std::string, std::string> query;
    std::string body;
};

struct ApiResponse {
    int status = 200;
    std::string content_type = "application/json";
    std::string body;
    std::vector<std::pair<std::string, std::string>> headers;
};

// The page (web/studio/, embedded at build time) with `token` written into it.
std::string studio_page(const std::string& token);

// Answers one request; never throws (errors are 4xx/5xx answers whose JSON body is
// {"error": "one line"}).
ApiResponse handle_api(Session& session, const ApiRequest& request);

// "#RRGGBB" or "#RRGGBBAA" into straight RGBA in [0, 1] (byte / 255, as `noc render --color`);
// throws InvalidArgument naming `what`.
void parse_hex_color(const std::string& s, float out[4], const std::string& what);

} // namespace noc::studio
