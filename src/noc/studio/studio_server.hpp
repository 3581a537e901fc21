#pragma once
// The studio's HTTP server (cpp-httplib, Debian's libcpp-httplib-dev): bound to 127.0.0.1 only,
// every request through the guard (studio_guard.hpp) before the page or the API
// (studio_api.hpp) sees it.
#include "noc/studio/studio_session.hpp"

#include <memory>
#include <string>

namespace httplib {
class Server;
}

namespace noc::studio {

class StudioServer {
  public:
    // Binds 127.0.0.1:`port` (0: a free port); `token` "" makes a random one. Throws noc::Error
    // (Io) when the port cannot be bound.
    StudioServer(Session& session, int port, std::string token = {});
    ~StudioServer();
    StudioServer(const StudioServer&) = delete;
    StudioServer& operator=(const StudioServer&) = delete;

    int port() const { return port_; }
    const std::string& token() const { return token_; }
    // The page's address with the token: what `noc studio` prints.
    std::string url() const;
    // Serves until stop() (from another thread or a signal handler's thread).
    void run();
    void stop();

  private:
    Session* session_;
    std::string token_;
    int port_ = 0;
    std::unique_ptr<httplib::Server> server_;
};

} // namespace noc::studio
