#include "cli/view_server.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <httplib.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <string_view>
#include <thread>

#include "core/errors.hpp"
#include "io/fd.hpp"

namespace boidloop::cli {

namespace {

using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;
using std::chrono::seconds;

using namespace view_limits;

// Waits until `fd` is ready for `events`, for at most `timeout`; false on a timeout, an error,
// or when `stop_fd` is readable (the server is stopping). A negative timeout waits for ever.
bool wait_for(int fd, short events, int stop_fd, milliseconds timeout) {
  std::array<pollfd, 2> fds{{{fd, events, 0}, {stop_fd, POLLIN, 0}}};
  int ready = 0;
  do {
    ready = ::poll(fds.data(), fds.size(), static_cast<int>(timeout.count()));
  } while (ready < 0 && errno == EINTR);
  return ready > 0 && fds[1].revents == 0 && fds[0].revents != 0;
}

// One client's socket (non-blocking) as httplib reads and writes it, with the limits httplib
// 0.11 lacks: it grows a request line, and the list of headers, as long as the client sends,
// and its timeouts are per read, so a client sending a byte every few seconds would keep its
// worker for ever. Here a request head is at most kMaxRequestHead bytes and must arrive within
// kHeadDeadline, the answer must be written within kAnswerDeadline, and every wait ends when
// the server stops.
class ConnectionStream final : public httplib::Stream {
 public:
  ConnectionStream(int fd, int stop_fd) : fd_(fd), stop_fd_(stop_fd) {}

  // Waits up to kIdleTimeout for the next request, then starts its limits; false when none
  // came.
  bool next_request() {
    if (begin_ == end_) {
      deadline_ = Clock::now() + kIdleTimeout;
      if (!wait(POLLIN)) return false;
    }
    head_left_ = kMaxRequestHead;
    head_too_long_ = false;
    deadline_ = Clock::now() + kHeadDeadline;
    answering_ = false;
    return true;
  }

  // Whether the request went past kMaxRequestHead: the rest of it is still unread, and would be
  // taken for more requests.
  bool head_too_long() const { return head_too_long_; }

  bool is_readable() const override { return begin_ < end_ || wait(POLLIN); }
  bool is_writable() const override { return wait(POLLOUT); }

  ssize_t read(char* ptr, size_t size) override {
    if (head_left_ == 0) {
      head_too_long_ = true;
      return -1;
    }
    if (begin_ == end_) {
      const ssize_t got = fill();
      if (got <= 0) return got;
    }
    const size_t n = std::min({size, end_ - begin_, head_left_});
    std::memcpy(ptr, buffer_.data() + begin_, n);
    begin_ += n;
    head_left_ -= n;
    return static_cast<ssize_t>(n);
  }

  ssize_t write(const char* ptr, size_t size) override {
    if (!answering_) {
      answering_ = true;
      deadline_ = Clock::now() + kAnswerDeadline;
    }
    for (;;) {
      if (!wait(POLLOUT)) return -1;
      const ssize_t sent = ::send(fd_, ptr, size, MSG_NOSIGNAL);
      if (sent >= 0) return sent;
      if (errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR) return -1;
    }
  }

  // The handlers never ask who is calling.
  void get_remote_ip_and_port(std::string& ip, int& port) const override {
    ip.clear();
    port = -1;
  }
  void get_local_ip_and_port(std::string& ip, int& port) const override {
    ip.clear();
    port = -1;
  }
  int socket() const override { return fd_; }

 private:
  // Reads what the socket has into the buffer: the bytes read, 0 at the end of the stream, -1
  // on an error or when the wait ends.
  ssize_t fill() {
    for (;;) {
      if (!wait(POLLIN)) return -1;
      const ssize_t got = ::recv(fd_, buffer_.data(), buffer_.size(), 0);
      if (got >= 0) {
        begin_ = 0;
        end_ = static_cast<size_t>(got);
        return got;
      }
      if (errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR) return -1;
    }
  }

  bool wait(short events) const {
    const auto left = std::chrono::duration_cast<milliseconds>(deadline_ - Clock::now());
    const milliseconds timeout = std::min<milliseconds>(left, kIoTimeout);
    return timeout.count() > 0 && wait_for(fd_, events, stop_fd_, timeout);
  }

  int fd_;
  int stop_fd_;
  std::array<char, 4096> buffer_{};
  size_t begin_ = 0, end_ = 0;  // the bytes of buffer_ not yet read
  size_t head_left_ = 0;        // of the current request
  bool head_too_long_ = false;
  Clock::time_point deadline_{};
  bool answering_ = false;
};

// httplib's parsing of a request and writing of its answer, fed by our own connection loop:
// process_request() is protected for servers that bring their own streams.
class HttpEngine : public httplib::Server {
 public:
  using httplib::Server::process_request;
  // httplib writes a response body only while svr_sock_ holds a socket (INVALID_SOCKET means
  // it is shutting down). Ours is the listening socket; httplib would close it only in its own
  // listen() and stop(), which are never called.
  void set_listening_socket(int fd) { svr_sock_ = fd; }
};

// A request with a body: nothing here reads one, so the connection ends after the answer rather
// than take the body for the next request.
bool announces_body(const httplib::Request& req) {
  return req.has_header("Transfer-Encoding") ||
         (req.has_header("Content-Length") && req.get_header_value("Content-Length") != "0");
}

void serve_file(const SiteFile& file, httplib::Response& res) {
  res.status = 200;
  // The whole file, whatever Range asks (RFC 9110 lets a server ignore Range): the page's
  // files are small and fetched whole, and httplib 0.11 answers each range of a request with
  // its own copy of the bytes (1000 ranges of a 1 MB file: 1 GB in memory). Accept-Ranges says
  // so to the client; the connection loop clears the ranges httplib parsed.
  res.set_header("Accept-Ranges", "none");
  if (file.bytes.empty()) {
    res.set_header("Content-Type", file.mime);
    return;
  }
  // Streamed from the site's own bytes: no copy per request.
  res.set_content_provider(file.bytes.size(), file.mime,
                           [&file](size_t offset, size_t length, httplib::DataSink& sink) {
                             return sink.write(file.bytes.data() + offset, length);
                           });
}

void answer(const Site& site, const httplib::Request& req, httplib::Response& res) {
  // Never serve a stale engine.
  res.set_header("Cache-Control", "no-store");
  if (req.method != "GET" && req.method != "HEAD") {
    res.status = 405;
    res.set_header("Allow", "GET, HEAD");
  } else if (announces_body(req)) {
    res.status = 413;
  } else if (const SiteFile* file = site.find(req.path)) {
    serve_file(*file, res);
  } else {
    res.status = 404;
  }
  if (announces_body(req)) res.set_header("Connection", "close");
}

// Answers a client that finds every connection taken, without waiting for it.
void refuse_busy(int fd) {
  static constexpr std::string_view kBusy =
      "HTTP/1.1 503 Service Unavailable\r\nContent-Length: 0\r\nConnection: close\r\n\r\n";
  [[maybe_unused]] const ssize_t sent =
      ::send(fd, kBusy.data(), kBusy.size(), MSG_NOSIGNAL | MSG_DONTWAIT);
  ::close(fd);
}

// Errors of accept() that leave the listening socket usable.
bool accept_can_go_on(int error) {
  return error == EINTR || error == EAGAIN || error == EWOULDBLOCK || error == ECONNABORTED ||
         error == EPROTO || error == EPERM || error == EMFILE || error == ENFILE ||
         error == ENOBUFS || error == ENOMEM;
}

// httplib's pool, shut down (its threads joined) however listen() ends: a pool destroyed with
// threads running would end the process.
struct Workers {
  httplib::ThreadPool pool{kWorkers};
  Workers() = default;
  Workers(const Workers&) = delete;
  Workers& operator=(const Workers&) = delete;
  ~Workers() { pool.shutdown(); }
};

}  // namespace

struct ViewServer::Impl {
  explicit Impl(const std::string& root) : site(Site::load(root)) {
    if (::pipe2(stop_pipe.data(), O_CLOEXEC) != 0)
      throw EnvironmentError(std::string("view: cannot make a pipe: ") + std::strerror(errno));
    // Before routing, so for every request: httplib reads a request's body (without bound when
    // chunked) before it calls a GET or POST handler.
    engine.set_pre_routing_handler([this](const httplib::Request& req, httplib::Response& res) {
      answer(site, req, res);
      return httplib::Server::HandlerResponse::Handled;
    });
    // What httplib's Keep-Alive header tells the client; the connection loop enforces it.
    engine.set_keep_alive_max_count(kRequestsPerConnection);
    engine.set_keep_alive_timeout(kIdleTimeout.count());
    // No body is ever read; should httplib read one, it is no bigger than a head.
    engine.set_payload_max_length(kMaxRequestHead);
  }

  ~Impl() {
    engine.set_listening_socket(INVALID_SOCKET);
    io::close_fd(listen_fd);
    io::close_fd(stop_pipe[0]);
    io::close_fd(stop_pipe[1]);
  }

  // Takes the next connection and gives it to a worker; false once the server stops.
  bool accept_one(httplib::ThreadPool& workers) {
    if (!wait_for(listen_fd, POLLIN, stop_pipe[0], milliseconds(-1))) return false;
    const int fd = ::accept4(listen_fd, nullptr, nullptr, SOCK_NONBLOCK | SOCK_CLOEXEC);
    if (fd < 0) {
      const int error = errno;
      // Out of descriptors or memory: let the connections open now end first.
      if (error == EMFILE || error == ENFILE || error == ENOBUFS || error == ENOMEM)
        std::this_thread::sleep_for(milliseconds(10));
      return accept_can_go_on(error);
    }
    if (open_connections >= kMaxConnections) {
      refuse_busy(fd);
      return true;
    }
    ++open_connections;
    workers.enqueue([this, fd] {
      // An exception escaping a worker would end the process: it ends this connection only.
      try {
        serve_connection(fd);
      } catch (...) {
      }
      ::close(fd);
      --open_connections;
    });
    return true;
  }

  void serve_connection(int fd) {
    // The headers and the body go out as two writes: no waiting for the client's delayed ACK
    // between them.
    const int on = 1;
    ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &on, sizeof on);
    ConnectionStream stream(fd, stop_pipe[0]);
    for (std::size_t n = 1; n <= kRequestsPerConnection; ++n) {
      if (!stream.next_request()) return;
      bool client_closes = false;
      bool body_unread = false;
      const bool written =
          engine.process_request(stream, n == kRequestsPerConnection, client_closes,
                                 [&body_unread](httplib::Request& req) {
                                   req.ranges.clear();  // see serve_file
                                   body_unread = announces_body(req);
                                 });
      if (!written || client_closes || body_unread || stream.head_too_long()) return;
    }
  }

  Site site;
  HttpEngine engine;
  int listen_fd = -1;
  // stop() writes a byte to [1] and nothing reads it: [0] stays readable, which ends every
  // wait_for at once.
  std::array<int, 2> stop_pipe{-1, -1};
  std::atomic<int> open_connections{0};
};

ViewServer::ViewServer(const std::string& root) : impl_(std::make_unique<Impl>(root)) {}

ViewServer::~ViewServer() = default;

int ViewServer::bind(int port, const std::string& host) {
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  hints.ai_flags = AI_PASSIVE | AI_NUMERICHOST | AI_NUMERICSERV;
  addrinfo* found = nullptr;
  if (::getaddrinfo(host.c_str(), std::to_string(port).c_str(), &hints, &found) != 0) {
    errno = EADDRNOTAVAIL;
    return -1;
  }
  const std::unique_ptr<addrinfo, decltype(&::freeaddrinfo)> owned(found, &::freeaddrinfo);
  const int fd = ::socket(found->ai_family, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0) return -1;
  // SO_REUSEADDR alone: with SO_REUSEPORT a second viewer would bind a port already served and
  // never be told.
  const int yes = 1;
  ::setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
  sockaddr_storage bound{};
  socklen_t bound_size = sizeof bound;
  if (::bind(fd, found->ai_addr, found->ai_addrlen) != 0 || ::listen(fd, kListenBacklog) != 0 ||
      ::getsockname(fd, reinterpret_cast<sockaddr*>(&bound), &bound_size) != 0) {
    const int error = errno;
    ::close(fd);
    errno = error;
    return -1;
  }
  io::close_fd(impl_->listen_fd);  // bound before
  impl_->listen_fd = fd;
  impl_->engine.set_listening_socket(fd);
  return bound.ss_family == AF_INET6 ? ntohs(reinterpret_cast<sockaddr_in6*>(&bound)->sin6_port)
                                     : ntohs(reinterpret_cast<sockaddr_in*>(&bound)->sin_port);
}

void ViewServer::listen() {
  if (impl_->listen_fd < 0) return;
  Workers workers;
  while (impl_->accept_one(workers.pool)) {
  }
}

void ViewServer::stop() {
  const char byte = 1;
  [[maybe_unused]] const ssize_t written = ::write(impl_->stop_pipe[1], &byte, 1);
}

const Site& ViewServer::site() const {
  return impl_->site;
}

}  // namespace boidloop::cli
