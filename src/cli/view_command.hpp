#pragma once
// `boidloop view`: serves the browser viewer (the page in web/ and the engine compiled to
// WebAssembly) on 127.0.0.1 until Ctrl-C.

#include <CLI/CLI.hpp>
#include <memory>
#include <string>

namespace boidloop::cli {

struct ViewOptions {
  int port = 8080;   // 0: any free port
  std::string root;  // the built web directory; default web_root()
};

CLI::App* add_view_command(CLI::App& app, ViewOptions& o);

/// The web directory of this build (BOIDLOOP_WEB_DIR), or "" when the build has none.
std::string web_root();

/// An HTTP server of the files of one directory, on 127.0.0.1 only.
class ViewServer {
 public:
  explicit ViewServer(const std::string& root);
  ~ViewServer();
  /// Binds `port` (0: any free one); the port bound, or -1 when it cannot be had.
  int bind(int port);
  /// Serves until stop(); call after a successful bind().
  void listen();
  void stop();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Checks the root and port, prints the address, serves until SIGINT or SIGTERM; 0, or 2 for bad
/// input (no index.html in the root, a port that cannot be bound).
int view_command(const ViewOptions& o);

}  // namespace boidloop::cli
