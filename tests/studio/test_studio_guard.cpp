// noc studio's guard: the token, Host and Origin checks and the body bound every request passes
// before the page or the API sees it (src/noc/studio/studio_guard.hpp).
#include "noc/studio/studio_guard.hpp"

#include <catch2/catch.hpp>

#include <cctype>

using namespace noc::studio;

namespace {

const std::string kToken(64, 'a');

RequestFacts good() {
    RequestFacts r;
    r.method = "GET";
    r.host = "127.0.0.1:8123";
    r.token = kToken;
    return r;
}

} // namespace

TEST_CASE("studio guard: a request with the token from the studio's own address passes",
          "[studio]") {
    CHECK(check_request(good(), kToken, 8123).status == 200);
    RequestFacts r = good();
    r.host = "localhost:8123";
    r.origin = "http://localhost:8123";
    r.method = "POST";
    r.fetch_site = "same-origin";
    CHECK(check_request(r, kToken, 8123).status == 200);
    r.origin = "http://127.0.0.1:8123";
    CHECK(check_request(r, kToken, 8123).status == 200);
}

TEST_CASE("studio guard: no token, a wrong one or one of another length is refused", "[studio]") {
    RequestFacts r = good();
    r.token = "";
    CHECK(check_request(r, kToken, 8123).status == 403);
    r.token = std::string(63, 'a') + "b";
    CHECK(check_request(r, kToken, 8123).status == 403);
    r.token = kToken + "a";
    CHECK(check_request(r, kToken, 8123).status == 403);
    // A studio without a token refuses everything, even an empty token.
    r.token = "";
    CHECK(check_request(r, "", 8123).status == 403);
    CHECK(check_request(r, kToken, 8123).reason.find("token") != std::string::npos);
}

TEST_CASE("studio guard: a foreign Host (DNS rebinding) or another port is refused", "[studio]") {
    RequestFacts r = good();
    for (const char* host : {"evil.example:8123", "127.0.0.1:8124", "127.0.0.1", "",
                             "127.0.0.1:8123.evil.example", "0.0.0.0:8123", "[::1]:8123"}) {
        r.host = host;
        INFO(host);
        CHECK(check_request(r, kToken, 8123).status == 421);
    }
}

TEST_CASE("studio guard: a foreign Origin or a cross-site fetch is refused with the token",
          "[studio]") {
    RequestFacts r = good();
    r.method = "POST";
    for (const char* origin : {"http://evil.example", "http://127.0.0.1:8124",
                               "https://127.0.0.1:8123", "null", "http://localhost"}) {
        r.origin = origin;
        INFO(origin);
        CHECK(check_request(r, kToken, 8123).status == 403);
    }
    r.origin = "";
    r.fetch_site = "cross-site";
    CHECK(check_request(r, kToken, 8123).status == 403);
}

TEST_CASE("studio guard: bodies past the bound and other methods are refused", "[studio]") {
    RequestFacts r = good();
    r.method = "POST";
    r.body_bytes = kMaxStudioBody;
    CHECK(check_request(r, kToken, 8123).status == 200);
    r.body_bytes = kMaxStudioBody + 1;
    CHECK(check_request(r, kToken, 8123).status == 413);
    r.body_bytes = 0;
    for (const char* m : {"PUT", "DELETE", "OPTIONS", "PATCH", "TRACE"}) {
        r.method = m;
        CHECK(check_request(r, kToken, 8123).status == 405);
    }
}

TEST_CASE("studio guard: tokens are 64 hex digits, different every time", "[studio]") {
    const std::string a = random_token(), b = random_token();
    CHECK(a.size() == 64);
    CHECK(a != b);
    for (char c : a)
        CHECK(std::isxdigit(static_cast<unsigned char>(c)));
    CHECK(same_secret(a, a));
    CHECK_FALSE(same_secret(a, b));
    CHECK_FALSE(same_secret(a, a.substr(1)));
}
