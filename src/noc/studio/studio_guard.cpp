#include "noc/studio/studio_guard.hpp"

#include "noc/runtime/errors.hpp"

#include <cstdio>
#include <fstream>

namespace noc::studio {

std::string random_token() {
    unsigned char bytes[32] = {};
    std::ifstream in("/dev/urandom", std::ios::binary);
    if (!in.read(reinterpret_cast<char*>(bytes), sizeof bytes))
        throw Error(ErrorKind::Io, "noc studio: cannot read /dev/urandom for the session token");
    std::string hex;
    char two[3];
    for (unsigned char b : bytes) {
        std::snprintf(two, sizeof two, "%02x", b);
        hex += two;
    }
    return hex;
}

bool same_secret(const std::string& a, const std::string& b) {
    if (a.size() != b.size()) return false;
    unsigned char diff = 0;
    for (std::size_t i = 0; i < a.size(); ++i)
        diff |= static_cast<unsigned char>(a[i] ^ b[i]);
    return diff == 0;
}

Verdict check_request(const RequestFacts& r, const std::string& token, int port) {
    const std::string p = std::to_string(port);
    // Host: the loopback address or localhost at our port; any other name reached us through a
    // resolver that points it here (DNS rebinding).
    if (r.host != "127.0.0.1:" + p && r.host != "localhost:" + p)
        return {421, "refused: Host must be 127.0.0.1:" + p + " or localhost:" + p};
    // Origin: browsers send it on cross-origin requests and on every POST; a page of any other
    // origin is refused even with the token. Scripts (curl) send none.
    if (!r.origin.empty() && r.origin != "http://127.0.0.1:" + p &&
        r.origin != "http://localhost:" + p)
        return {403, "refused: Origin " + r.origin + " is not this studio's"};
    if (r.fetch_site == "cross-site") return {403, "refused: a cross-site request"};
    if (token.empty() || !same_secret(r.token, token))
        return {403, "refused: the session token is missing or wrong (use the URL noc studio "
                     "printed)"};
    if (r.body_bytes > kMaxStudioBody)
        return {413, "refused: a body of " + std::to_string(r.body_bytes) + " bytes (at most " +
                         std::to_string(kMaxStudioBody) + ")"};
    if (r.method != "GET" && r.method != "POST" && r.method != "HEAD")
        return {405, "refused: method " + r.method};
    return {};
}

} // namespace noc::studio
