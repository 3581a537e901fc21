#include "noc/studio/studio_server.hpp"

#include "noc/runtime/errors.hpp"
#include "noc/studio/studio_api.hpp"
#include "noc/studio/studio_guard.hpp"

#include <httplib.h>

namespace noc::studio {

namespace {

void refuse(httplib::Response& res, int status, const std::string& why) {
    res.status = status;
    std::string line = why;
    for (char& c : line)
        if (c == '"' || c == '\\' || static_cast<unsigned char>(c) < 0x20) c = ' ';
    res.set_content("{\"error\": \"" + line + "\"}", "application/json");
}

} // namespace

StudioServer::StudioServer(Session& session, int port, std::string token)
    : session_(&session), token_(token.empty() ? random_token() : std::move(token)),
      server_(std::make_unique<httplib::Server>()) {
    httplib::Server& svr = *server_;
    svr.set_payload_max_length(kMaxStudioBody);
    svr.set_read_timeout(10, 0);
    svr.set_write_timeout(10, 0);
    auto handler = [this](const httplib::Request& req, httplib::Response& res) {
        RequestFacts f;
        f.method = req.method;
        f.host = req.get_header_value("Host");
        f.origin = req.get_header_value("Origin");
        f.fetch_site = req.get_header_value("Sec-Fetch-Site");
        f.token = req.has_header("X-Noc-Token") ? req.get_header_value("X-Noc-Token")
                                                : req.get_param_value("token");
        f.body_bytes = req.body.size();
        res.set_header("Cache-Control", "no-store");
        res.set_header("X-Content-Type-Options", "nosniff");
        res.set_header("Referrer-Policy", "no-referrer");
        const Verdict v = check_request(f, token_, port_);
        if (v.status != 200) return refuse(res, v.status, v.reason);
        if (req.path == "/" || req.path == "/index.html") {
            if (req.method != "GET") return refuse(res, 405, "the page is GET only");
            res.set_header("Content-Security-Policy",
                           "default-src 'none'; script-src 'unsafe-inline'; style-src "
                           "'unsafe-inline'; img-src data: blob:; connect-src 'self'; "
                           "frame-ancestors 'none'; form-action 'none'; base-uri 'none'");
            res.set_header("X-Frame-Options", "DENY");
            res.set_content(studio_page(token_), "text/html; charset=utf-8");
            return;
        }
        ApiRequest a;
        a.method = req.method;
        a.path = req.path;
        for (const auto& [k, val] : req.params)
            a.query[k] = val;
        a.query.erase("token");
        a.body = req.body;
        const ApiResponse r = handle_api(*session_, a);
        res.status = r.status;
        for (const auto& [k, val] : r.headers)
            res.set_header(k.c_str(), val);
        res.set_header("Access-Control-Expose-Headers",
                       "X-Noc-Width, X-Noc-Height, "
                       "X-Noc-Render-Ms, X-Noc-Frame-Ms, X-Noc-Bin-Ms, "
                       "X-Noc-Built");
        res.set_content(r.body, r.content_type.c_str());
    };
    svr.Get(".*", handler);
    svr.Post(".*", handler);
    // Other methods reach the guard too (and are refused there or by it).
    svr.Put(".*", handler);
    svr.Delete(".*", handler);
    svr.Options(".*", handler);
    svr.Patch(".*", handler);
    if (port == 0) {
        port_ = svr.bind_to_any_port("127.0.0.1");
        if (port_ <= 0) throw Error(ErrorKind::Io, "noc studio: cannot bind a port on 127.0.0.1");
    } else {
        if (port < 1 || port > 65535)
            throw Error(ErrorKind::InvalidArgument, "--port must be in [1, 65535]");
        if (!svr.bind_to_port("127.0.0.1", port))
            throw Error(ErrorKind::Io,
                        "noc studio: cannot bind 127.0.0.1:" + std::to_string(port) + " (in use?)");
        port_ = port;
    }
}

StudioServer::~StudioServer() = default;

std::string StudioServer::url() const {
    return "http://127.0.0.1:" + std::to_string(port_) + "/?token=" + token_;
}

void StudioServer::run() {
    server_->listen_after_bind();
}

void StudioServer::stop() {
    server_->stop();
}

} // namespace noc::studio
