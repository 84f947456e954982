#pragma once
// `boidloop view`: serves the browser viewer (the page in web/ and the engine compiled to
// WebAssembly) on 127.0.0.1, or the address of --host, until Ctrl-C.

#include <CLI/CLI.hpp>
#include <string>

#include "cli/view_server.hpp"

namespace boidloop::cli {

struct ViewOptions {
  int port = 8080;                   // 0: any free port
  std::string root;                  // the built web directory; default web_root()
  std::string host = kLoopbackHost;  // a numeric IP address of this machine
};

CLI::App* add_view_command(CLI::App& app, ViewOptions& o);

/// The page `boidloop view` serves by default: the one `cmake --install` put beside this
/// executable (BOIDLOOP_INSTALLED_WEB, relative to its directory) when it is there, else this
/// build's web directory (BOIDLOOP_WEB_DIR), else "" (a build without the viewer).
std::string web_root();

/// Checks the root, host and port, prints the address, serves until SIGINT or SIGTERM; 0, or 2
/// for bad input (no index.html in the root, or too much there; a host that is not an address
/// of this machine; a port that cannot be bound), or 3 when a file of the root cannot be read.
int view_command(const ViewOptions& o);

}  // namespace boidloop::cli
