#pragma once
// Clients for the tests of `boidloop view`: raw HTTP over POSIX sockets to 127.0.0.1 (so that a
// test can send what no HTTP library would: a thousand ranges, a request that never ends), a
// crowd of slow clients, and the binary run as a server in a child process whose memory can be
// read from /proc.

#include <arpa/inet.h>
#include <fcntl.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cctype>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "cli/cli_test_support.hpp"
#include "cli/view_server.hpp"

namespace boidloop::cli::testing {

/// How long any one client waits on the server before it gives up.
inline constexpr std::chrono::seconds kClientTimeout{10};

/// A TCP connection to 127.0.0.1:port whose reads and writes give up after kClientTimeout; -1
/// when it cannot be made.
inline int connect_loopback(int port) {
  const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0) return -1;
  timeval limit{};
  limit.tv_sec = kClientTimeout.count();
  ::setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &limit, sizeof limit);
  ::setsockopt(fd, SOL_SOCKET, SO_SNDTIMEO, &limit, sizeof limit);
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_port = htons(static_cast<uint16_t>(port));
  to.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::connect(fd, reinterpret_cast<const sockaddr*>(&to), sizeof to) != 0) {
    ::close(fd);
    return -1;
  }
  return fd;
}

/// Sends all of `bytes`; false when the server stopped taking them (it may close a connection
/// that sends too much).
inline bool send_all(int fd, std::string_view bytes) {
  while (!bytes.empty()) {
    const ssize_t sent = ::send(fd, bytes.data(), bytes.size(), MSG_NOSIGNAL);
    if (sent <= 0) return false;
    bytes.remove_prefix(static_cast<size_t>(sent));
  }
  return true;
}

/// One answer as it came over the wire.
struct Reply {
  int status = 0;       // 0: no status line came
  std::string headers;  // the status line and headers, CRLF-separated
  std::string body;
  size_t wire_bytes = 0;   // everything received, headers included
  bool truncated = false;  // stopped reading at the cap

  /// The value of header `name` (case-insensitive), or "" when absent.
  std::string header(std::string_view name) const {
    size_t at = headers.find("\r\n");
    while (at != std::string::npos && at + 2 < headers.size()) {
      const size_t end = headers.find("\r\n", at + 2);
      const std::string line = headers.substr(at + 2, end - at - 2);
      const size_t colon = line.find(':');
      if (colon == name.size() &&
          std::equal(name.begin(), name.end(), line.begin(), [](char a, char b) {
            return std::tolower(static_cast<unsigned char>(a)) ==
                   std::tolower(static_cast<unsigned char>(b));
          }))
        return line.substr(line.find_first_not_of(' ', colon + 1));
      at = end;
    }
    return "";
  }
};

inline std::ostream& operator<<(std::ostream& os, const Reply& r) {
  return os << "status " << r.status << ", " << r.wire_bytes << " bytes\n" << r.headers;
}

/// Reads until the server closes the connection (or `cap` bytes, or kClientTimeout of silence)
/// and splits the answer into status, headers and body.
inline Reply receive_reply(int fd, size_t cap) {
  std::string raw;
  std::array<char, 65536> chunk{};
  Reply r;
  while (raw.size() < cap) {
    const ssize_t got = ::recv(fd, chunk.data(), chunk.size(), 0);
    if (got <= 0) break;
    raw.append(chunk.data(), static_cast<size_t>(got));
  }
  r.truncated = raw.size() >= cap;
  r.wire_bytes = raw.size();
  const size_t head_end = raw.find("\r\n\r\n");
  if (!raw.starts_with("HTTP/1.") || head_end == std::string::npos) return r;
  r.status = std::atoi(raw.c_str() + 9);
  r.headers = raw.substr(0, head_end);
  r.body = raw.substr(head_end + 4);
  return r;
}

/// Sends `request` on a new connection and reads the answer (at most `cap` bytes).
inline Reply roundtrip(int port, std::string_view request, size_t cap = size_t{64} << 20) {
  const int fd = connect_loopback(port);
  if (fd < 0) return {};
  Reply r;
  if (send_all(fd, request)) r = receive_reply(fd, cap);
  ::close(fd);
  return r;
}

/// A request for `path` that asks the server to close the connection after its answer, with
/// `extra` (lines ending in CRLF) among its headers.
inline std::string request_for(std::string_view path, std::string_view extra = "",
                               std::string_view method = "GET") {
  std::string r(method);
  r += ' ';
  r += path;
  r += " HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n";
  r += extra;
  r += "\r\n";
  return r;
}

/// `count` clients connected to the server that never finish a request: the first half send
/// nothing, the others send a request line a byte at a time, a byte every 100 ms, until this
/// object is destroyed.
class SlowClients {
 public:
  SlowClients(int port, int count) {
    for (int i = 0; i < count; ++i) {
      const int fd = connect_loopback(port);
      if (fd >= 0) (i < count / 2 ? silent_ : trickling_).push_back(fd);
    }
    trickler_ = std::thread([this] { trickle(); });
  }
  ~SlowClients() {
    stop_ = true;
    trickler_.join();
    for (int fd : silent_) ::close(fd);
    for (int fd : trickling_) ::close(fd);
  }
  SlowClients(const SlowClients&) = delete;
  SlowClients& operator=(const SlowClients&) = delete;

  int connected() const { return static_cast<int>(silent_.size() + trickling_.size()); }

 private:
  void trickle() {
    static constexpr std::string_view kEndless = "GET /index.html HTTP/1.1\r\nX-Slow: ";
    for (size_t i = 0; !stop_; ++i) {
      const char byte = i < kEndless.size() ? kEndless[i] : 'a';
      for (int fd : trickling_) ::send(fd, &byte, 1, MSG_NOSIGNAL | MSG_DONTWAIT);
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
  }

  std::vector<int> silent_, trickling_;
  std::atomic<bool> stop_{false};
  std::thread trickler_;
};

/// `boidloop view ARGS` running in a child process: the port it printed, its memory, and its
/// stderr once it has stopped (SIGTERM, as Ctrl-C would).
class ViewProcess {
 public:
  ViewProcess(const std::vector<std::string>& args, const fs::path& capture_dir)
      : err_file_(capture_dir / "view_stderr.txt") {
    std::vector<std::string> storage{boidloop_exe(), "view"};
    storage.insert(storage.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& s : storage) argv.push_back(s.data());
    argv.push_back(nullptr);
    std::array<int, 2> out{};
    if (::pipe2(out.data(), O_CLOEXEC) != 0) return;
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_adddup2(&actions, out[1], STDOUT_FILENO);
    posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, err_file_.c_str(),
                                     O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (posix_spawn(&pid_, argv[0], &actions, nullptr, argv.data(), environ) != 0) pid_ = -1;
    posix_spawn_file_actions_destroy(&actions);
    ::close(out[1]);
    // Kept open until stop(): the server's last line, written as it stops, needs a reader.
    out_fd_ = out[0];
    if (pid_ > 0) port_ = read_port(out_fd_);
  }

  ~ViewProcess() { stop(); }
  ViewProcess(const ViewProcess&) = delete;
  ViewProcess& operator=(const ViewProcess&) = delete;

  /// The port from the "serving ... on http://HOST:PORT/" line, or -1 when none came.
  int port() const { return port_; }

  /// A line of /proc/PID/status such as "VmHWM" (the peak resident memory), in KiB; -1 when
  /// the process is gone.
  long memory_kib(std::string_view field) const {
    std::ifstream in("/proc/" + std::to_string(pid_) + "/status");
    std::string line;
    while (std::getline(in, line))
      if (line.starts_with(field) && line.size() > field.size() && line[field.size()] == ':')
        return std::atol(line.c_str() + field.size() + 1);
    return -1;
  }

  /// Sends SIGTERM and waits; the exit code (-1 unless it exited).
  int stop() {
    if (pid_ > 0) {
      ::kill(pid_, SIGTERM);
      int status = 0;
      while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
      }
      pid_ = -1;
      if (WIFEXITED(status)) exit_code_ = WEXITSTATUS(status);
    }
    if (out_fd_ >= 0) ::close(out_fd_);
    out_fd_ = -1;
    return exit_code_;
  }

  /// What the server wrote to stderr (complete after stop()).
  std::string err() const { return read_file(err_file_); }

 private:
  static int read_port(int fd) {
    std::string out;
    const auto give_up = std::chrono::steady_clock::now() + kClientTimeout;
    std::array<char, 256> chunk{};
    while (out.find('\n') == std::string::npos && std::chrono::steady_clock::now() < give_up) {
      pollfd p{fd, POLLIN, 0};
      if (::poll(&p, 1, 100) <= 0) continue;
      const ssize_t got = ::read(fd, chunk.data(), chunk.size());
      if (got <= 0) break;
      out.append(chunk.data(), static_cast<size_t>(got));
    }
    std::smatch m;
    return std::regex_search(out, m, std::regex(R"(http://\S+:(\d+)/)")) ? std::stoi(m[1]) : -1;
  }

  fs::path err_file_;
  int out_fd_ = -1;
  pid_t pid_ = -1;
  int port_ = -1;
  int exit_code_ = -1;
};

// A server of `root` on a free port, listening on its own thread until the test ends.
class Serving {
 public:
  explicit Serving(const fs::path& root) : server_(root.string()) {
    port_ = server_.bind(0);
    if (port_ > 0) thread_ = std::thread([this] { server_.listen(); });
  }
  ~Serving() {
    server_.stop();
    if (thread_.joinable()) thread_.join();
  }
  int port() const { return port_; }

 private:
  ViewServer server_;
  int port_ = -1;
  std::thread thread_;
};

// `n` bytes that differ from one offset to the next, so that a body cut or repeated shows.
inline std::string pattern_bytes(size_t n) {
  std::string s(n, '\0');
  for (size_t i = 0; i < n; ++i) s[i] = static_cast<char>((i * 131 + i / 251) & 0xff);
  return s;
}

}  // namespace boidloop::cli::testing
