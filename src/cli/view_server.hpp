#pragma once
// The HTTP server of `boidloop view`: the files of one directory, read into memory at start
// (Site), served by cpp-httplib's request parsing over connections this server accepts and
// times itself, so that no client, slow, silent or abusive, can starve the others.

#include <chrono>
#include <cstddef>
#include <memory>
#include <string>

#include "cli/view_site.hpp"

namespace boidloop::cli {

/// The address the viewer listens on unless told another: this machine only.
inline constexpr const char* kLoopbackHost = "127.0.0.1";

/// The limits that keep the viewer answering whatever a client does. A browser loading the page
/// sends a few requests of under 2 KiB each on a few connections, so none of them comes near.
/// The workers outnumber many slow or silent clients, and each such client is dropped within
/// seconds, so it holds a worker only that long.
namespace view_limits {
inline constexpr std::size_t kWorkers = 128;              // connections served at once
inline constexpr int kMaxConnections = 512;               // open, served or waiting; more: 503
inline constexpr int kListenBacklog = 512;                // queued by the kernel before accept
inline constexpr std::size_t kMaxRequestHead = 16 << 10;  // request line and headers, bytes
inline constexpr std::size_t kRequestsPerConnection = 100;
inline constexpr std::chrono::seconds kIdleTimeout{5};      // for a request's first byte
inline constexpr std::chrono::seconds kIoTimeout{5};        // for a read or write to progress
inline constexpr std::chrono::seconds kHeadDeadline{10};    // first byte to last header
inline constexpr std::chrono::seconds kAnswerDeadline{60};  // for writing the answer
}  // namespace view_limits

/// Serves GET and HEAD of the site's files, always whole (Range is ignored), within
/// view_limits.
class ViewServer {
 public:
  /// Reads the files of `root`; throws as Site::load does.
  explicit ViewServer(const std::string& root);
  ~ViewServer();
  ViewServer(const ViewServer&) = delete;
  ViewServer& operator=(const ViewServer&) = delete;

  /// Binds `host` (a numeric IPv4 or IPv6 address) on `port` (0: any free one); the port
  /// bound, or -1 with errno as the call that failed left it.
  int bind(int port, const std::string& host = kLoopbackHost);
  /// Serves until stop(); returns at once unless bind() succeeded.
  void listen();
  /// Ends listen() and every connection; safe from any thread, before or during listen().
  void stop();

  const Site& site() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace boidloop::cli
