#include "cli/view_command.hpp"

#include <httplib.h>
#include <sys/socket.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <thread>

namespace boidloop::cli {

namespace {

constexpr const char* kHost = "127.0.0.1";

// Set by the signal handler, read by the thread that stops the server: a handler may only touch
// a lock-free atomic, not the server itself.
std::atomic<bool> g_stop_requested{false};

extern "C" void request_stop(int) {
  g_stop_requested = true;
}

}  // namespace

struct ViewServer::Impl {
  httplib::Server server;
};

ViewServer::ViewServer(const std::string& root) : impl_(std::make_unique<Impl>()) {
  // SO_REUSEADDR alone: httplib's default adds SO_REUSEPORT, with which a second viewer would
  // bind a port already served and never be told.
  impl_->server.set_socket_options([](int sock) {
    int yes = 1;
    setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
  });
  impl_->server.set_mount_point("/", root);
  // The engine is JavaScript with the WebAssembly inside; say so, and never serve a stale one.
  impl_->server.set_file_extension_and_mimetype_mapping("js", "text/javascript");
  impl_->server.set_file_request_handler([](const httplib::Request&, httplib::Response& res) {
    res.set_header("Cache-Control", "no-store");
  });
}

ViewServer::~ViewServer() = default;

int ViewServer::bind(int port) {
  if (port == 0) return impl_->server.bind_to_any_port(kHost);
  return impl_->server.bind_to_port(kHost, port) ? port : -1;
}

void ViewServer::listen() {
  impl_->server.listen_after_bind();
}

void ViewServer::stop() {
  impl_->server.stop();
}

CLI::App* add_view_command(CLI::App& app, ViewOptions& o) {
  CLI::App* cmd = app.add_subcommand(
      "view",
      "Serve the live viewer on http://127.0.0.1:PORT/ until Ctrl-C: the simulation running in "
      "the browser (WebAssembly), with a slider for every parameter, the measurements as it "
      "runs, and export of a picture or a config for `boidloop run`.");
  cmd->add_option("--port", o.port, "TCP port on 127.0.0.1; 0 picks a free one")
      ->check(CLI::Range(0, 65535))
      ->capture_default_str();
  cmd->add_option("--root", o.root,
                  "directory of the built page (default: this build's web directory)");
  cmd->footer("The page also works opened from disk: open " +
              (web_root().empty() ? std::string("<build>/web") : web_root()) +
              "/index.html in a browser.\n"
              "Example:\n"
              "  boidloop view --port 8080    then open http://127.0.0.1:8080/");
  return cmd;
}

std::string web_root() {
#ifdef BOIDLOOP_WEB_DIR
  return BOIDLOOP_WEB_DIR;
#else
  return "";
#endif
}

int view_command(const ViewOptions& o) {
  const std::string root = o.root.empty() ? web_root() : o.root;
  const std::filesystem::path index = std::filesystem::path(root) / "index.html";
  std::error_code ec;
  if (root.empty() || !std::filesystem::is_regular_file(index, ec)) {
    std::fprintf(stderr,
                 "boidloop view: error: --root %s: no index.html there; build the viewer (cmake "
                 "with emscripten installed, BOIDLOOP_WEB=ON) or name its directory with --root\n",
                 root.empty() ? "(none)" : root.c_str());
    return 2;
  }
  ViewServer server(root);
  const int port = server.bind(o.port);
  if (port < 0) {
    std::fprintf(stderr,
                 "boidloop view: error: --port %d: cannot listen on %s:%d (in use, or not "
                 "allowed); choose another port, or --port 0 for any free one\n",
                 o.port, kHost, o.port);
    return 2;
  }
  std::printf("boidloop view: serving %s on http://%s:%d/ (Ctrl-C stops)\n", root.c_str(), kHost,
              port);
  std::fflush(stdout);

  g_stop_requested = false;
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  std::thread watcher([&server] {
    while (!g_stop_requested) std::this_thread::sleep_for(std::chrono::milliseconds(100));
    server.stop();
  });
  server.listen();
  g_stop_requested = true;  // listen() ended on its own: let the watcher go
  watcher.join();
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  std::printf("boidloop view: stopped\n");
  return 0;
}

}  // namespace boidloop::cli
