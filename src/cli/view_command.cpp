#include "cli/view_command.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <functional>
#include <thread>

namespace boidloop::cli {

namespace {

// Set by the signal handler, read by the thread that stops the server: a handler may only touch
// a lock-free atomic, not the server itself.
std::atomic<bool> g_stop_requested{false};

extern "C" void request_stop(int) {
  g_stop_requested = true;
}

enum class HostKind { not_an_address, loopback, other };

// Numeric addresses only: a name would need a resolver, which may hang or answer differently
// from one run to the next.
HostKind host_kind(const std::string& host) {
  in_addr v4{};
  if (::inet_pton(AF_INET, host.c_str(), &v4) == 1)
    return (ntohl(v4.s_addr) >> 24) == 127 ? HostKind::loopback : HostKind::other;
  in6_addr v6{};
  if (::inet_pton(AF_INET6, host.c_str(), &v6) == 1)
    return IN6_IS_ADDR_LOOPBACK(&v6) ? HostKind::loopback : HostKind::other;
  return HostKind::not_an_address;
}

// host:port as a URL writes it (an IPv6 address in brackets).
std::string authority(const std::string& host, int port) {
  std::string out;
  if (host.find(':') != std::string::npos) {
    out += '[';
    out += host;
    out += ']';
  } else {
    out += host;
  }
  out += ':';
  out += std::to_string(port);
  return out;
}

bool has_index(const std::string& root) {
  std::error_code ec;
  return !root.empty() &&
         std::filesystem::is_regular_file(std::filesystem::path(root) / "index.html", ec);
}

// The message for a failed bind, on the option the user can change to fix it.
void report_bind_failure(const ViewOptions& o, int error) {
  const std::string where = authority(o.host, o.port);
  if (error == EADDRINUSE || error == EACCES)
    std::fprintf(stderr,
                 "boidloop view: error: --port %d: cannot listen on %s (in use, or not "
                 "allowed); choose another port, or --port 0 for any free one\n",
                 o.port, where.c_str());
  else
    std::fprintf(stderr,
                 "boidloop view: error: --host %s: cannot listen on %s (%s); give an address "
                 "of this machine, or leave --host out for %s\n",
                 o.host.c_str(), where.c_str(), std::strerror(error), kLoopbackHost);
}

// Serves until SIGINT or SIGTERM. `announce` runs once the signals are caught: whoever reads
// the address it prints may stop the server at once.
void serve_until_signalled(ViewServer& server, const std::function<void()>& announce) {
  g_stop_requested = false;
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  announce();
  std::thread watcher([&server] {
    while (!g_stop_requested) std::this_thread::sleep_for(std::chrono::milliseconds(100));
    server.stop();
  });
  server.listen();
  g_stop_requested = true;  // listen() ended on its own: let the watcher go
  watcher.join();
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
}

}  // namespace

CLI::App* add_view_command(CLI::App& app, ViewOptions& o) {
  CLI::App* cmd = app.add_subcommand(
      "view",
      "Serve the live viewer on http://127.0.0.1:PORT/ until Ctrl-C: the simulation running in "
      "the browser (WebAssembly), with a slider for every parameter, the measurements as it "
      "runs, and export of a picture or a config for `boidloop run`.");
  cmd->add_option("--port", o.port, "TCP port; 0 picks a free one")
      ->check(CLI::Range(0, 65535))
      ->capture_default_str();
  cmd->add_option("--host", o.host,
                  "IP address to listen on: 127.0.0.1 is this machine only; another (0.0.0.0: "
                  "every interface) lets other machines open the viewer, with a warning")
      ->capture_default_str();
  cmd->add_option("--root", o.root,
                  "directory of the built page (default: the installed page beside this "
                  "executable, else this build's web directory), read into memory at start (at "
                  "most 64 MiB)");
  cmd->footer("The page also works opened from disk: open " +
              (web_root().empty() ? std::string("<build>/web") : web_root()) +
              "/index.html in a browser.\n"
              "Example:\n"
              "  boidloop view --port 8080    then open http://127.0.0.1:8080/\n"
              "  boidloop view --host 0.0.0.0 other machines too: http://THIS-MACHINE:8080/");
  return cmd;
}

std::string web_root() {
#ifdef BOIDLOOP_INSTALLED_WEB
  // An installed boidloop serves its own copy of the page, which outlives the build tree.
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const std::filesystem::path installed =
        (exe.parent_path() / BOIDLOOP_INSTALLED_WEB).lexically_normal();
    if (has_index(installed.string())) return installed.string();
  }
#endif
#ifdef BOIDLOOP_WEB_DIR
  return BOIDLOOP_WEB_DIR;
#else
  return "";
#endif
}

int view_command(const ViewOptions& o) {
  const std::string root = o.root.empty() ? web_root() : o.root;
  if (!has_index(root)) {
    std::fprintf(stderr,
                 "boidloop view: error: --root %s: no index.html there; build the viewer (cmake "
                 "with emscripten installed, BOIDLOOP_WEB=ON) or name its directory with --root\n",
                 root.empty() ? "(none)" : root.c_str());
    return 2;
  }
  const HostKind kind = host_kind(o.host);
  if (kind == HostKind::not_an_address) {
    std::fprintf(stderr,
                 "boidloop view: error: --host %s: not an IP address; give one of this "
                 "machine's, such as %s (the default) or 0.0.0.0 (every interface)\n",
                 o.host.c_str(), kLoopbackHost);
    return 2;
  }
  if (kind == HostKind::other)
    std::fprintf(stderr,
                 "boidloop view: warning: --host %s: the viewer is then reachable from other "
                 "machines, and anyone who can reach this address can load the page\n",
                 o.host.c_str());

  ViewServer server(root);
  for (const auto& link : server.site().links_outside())
    std::fprintf(stderr, "boidloop view: warning: --root %s: %s not served: a link to outside it\n",
                 root.c_str(), link.c_str());
  const int port = server.bind(o.port, o.host);
  if (port < 0) {
    report_bind_failure(o, errno);
    return 2;
  }
  serve_until_signalled(server, [&] {
    std::printf("boidloop view: serving %s on http://%s/ (Ctrl-C stops)\n", root.c_str(),
                authority(o.host, port).c_str());
    std::fflush(stdout);
  });
  std::printf("boidloop view: stopped\n");
  return 0;
}

}  // namespace boidloop::cli
