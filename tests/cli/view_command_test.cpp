// `boidloop view`: the files of the page served on 127.0.0.1, the messages for a missing page, a
// bad --host or a port that cannot be had, and a server that keeps answering under abuse (many
// ranges, slow clients, requests that never end, paths out of the root). (The page itself is
// tested in a browser: web/tests.)

#include "cli/view_command.hpp"

#include <gtest/gtest.h>
#include <httplib.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "cli/cli_test_support.hpp"
#include "cli/view_test_support.hpp"

namespace boidloop::cli {
namespace {

namespace fs = std::filesystem;
using testing::CliTest;
using testing::contains;
using testing::Reply;
using testing::request_for;
using testing::roundtrip;
using testing::SlowClients;
using testing::ViewProcess;

using ViewCommand = CliTest;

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
std::string pattern_bytes(size_t n) {
  std::string s(n, '\0');
  for (size_t i = 0; i < n; ++i) s[i] = static_cast<char>((i * 131 + i / 251) & 0xff);
  return s;
}

TEST_F(ViewCommand, ServesThePageFilesOnLoopback) {
  write("index.html", "<!doctype html><title>t</title>");
  write("boidloop.js", "var x = 1;");
  Serving s(dir());
  ASSERT_GT(s.port(), 0);
  httplib::Client client("127.0.0.1", s.port());
  const auto index = client.Get("/");
  ASSERT_TRUE(index);
  EXPECT_EQ(index->status, 200);
  EXPECT_EQ(index->body, "<!doctype html><title>t</title>");
  EXPECT_EQ(index->get_header_value("Content-Type"), "text/html");
  const auto js = client.Get("/boidloop.js");
  ASSERT_TRUE(js);
  EXPECT_EQ(js->get_header_value("Content-Type"), "text/javascript");
  EXPECT_EQ(js->get_header_value("Cache-Control"), "no-store");
  const auto missing = client.Get("/no-such-file");
  ASSERT_TRUE(missing);
  EXPECT_EQ(missing->status, 404);
}

TEST_F(ViewCommand, FilesAreServedAsTheyWereAtStartNotFromDisk) {
  write("index.html", "at start");
  write("sub/page.css", "body {}");
  Serving s(dir());
  write("index.html", "changed on disk");
  write("added.html", "added after start");
  fs::remove(path("sub/page.css"));
  EXPECT_EQ(roundtrip(s.port(), request_for("/")).body, "at start");
  const Reply css = roundtrip(s.port(), request_for("/sub/page.css"));
  EXPECT_EQ(css.status, 200) << css;
  EXPECT_EQ(css.body, "body {}");
  EXPECT_EQ(css.header("Content-Type"), "text/css");
  EXPECT_EQ(roundtrip(s.port(), request_for("/added.html")).status, 404);
}

TEST_F(ViewCommand, HeadGivesTheLengthAndTypeWithoutTheBody) {
  write("index.html", "x");
  write("engine.wasm", pattern_bytes(5000));
  Serving s(dir());
  const Reply head = roundtrip(s.port(), request_for("/engine.wasm", "", "HEAD"));
  EXPECT_EQ(head.status, 200) << head;
  EXPECT_EQ(head.header("Content-Length"), "5000");
  EXPECT_EQ(head.header("Content-Type"), "application/wasm");
  EXPECT_EQ(head.header("Cache-Control"), "no-store");
  EXPECT_EQ(head.body, "");
}

TEST_F(ViewCommand, MethodsOtherThanGetAndHeadAndRequestBodiesAreRefused) {
  write("index.html", "x");
  Serving s(dir());
  const Reply post = roundtrip(s.port(), request_for("/", "Content-Length: 0\r\n", "POST"));
  EXPECT_EQ(post.status, 405) << post;
  EXPECT_EQ(post.header("Allow"), "GET, HEAD");
  // The body is never read: the answer comes at once and the connection ends after it.
  const Reply with_body = roundtrip(s.port(), request_for("/", "Content-Length: 100000000\r\n"));
  EXPECT_EQ(with_body.status, 413) << with_body;
  EXPECT_EQ(with_body.header("Connection"), "close");
}

TEST_F(ViewCommand, AThousandRangesGetTheWholeFileOnce) {
  const std::string big = pattern_bytes(1 << 20);
  write("index.html", "x");
  write("big.bin", big);
  Serving s(dir());
  std::string ranges = "Range: bytes=0-";
  for (int i = 1; i < 1000; ++i) ranges += ",0-";
  ranges += "\r\n";
  // A client of the old server got 1000 copies (1 GB): read no more than 4 of them.
  const Reply many = roundtrip(s.port(), request_for("/big.bin", ranges), 4 * big.size());
  EXPECT_EQ(many.status, 200) << many;
  EXPECT_LT(many.wire_bytes, 2 * big.size()) << many;
  EXPECT_TRUE(many.body == big) << many;
  EXPECT_EQ(many.header("Accept-Ranges"), "none");
  // One range is ignored as well: the whole file, 200.
  const Reply one = roundtrip(s.port(), request_for("/big.bin", "Range: bytes=10-19\r\n"));
  EXPECT_EQ(one.status, 200) << one;
  EXPECT_TRUE(one.body == big) << one;
  const Reply past_end = roundtrip(s.port(), request_for("/big.bin", "Range: bytes=9999999-\r\n"));
  EXPECT_EQ(past_end.status, 200) << past_end;
  EXPECT_EQ(past_end.body.size(), big.size());
}

TEST_F(ViewCommand, SixtyFourSlowClientsDoNotStarveTwoHundredOthers) {
  const std::vector<std::pair<std::string, std::string>> files{
      {"/", "<!doctype html><title>t</title>"},
      {"/app.js", "let app = 1;\n"},
      {"/style.css", "body { margin: 0 }\n"},
      {"/boidloop.js", pattern_bytes(300000)}};
  write("index.html", files[0].second);
  for (size_t i = 1; i < files.size(); ++i) write(files[i].first.substr(1), files[i].second);
  Serving s(dir());
  ASSERT_GT(s.port(), 0);
  SlowClients slow(s.port(), 64);
  ASSERT_EQ(slow.connected(), 64);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // all taken by workers

  const auto start = std::chrono::steady_clock::now();
  std::atomic<int> right{0};
  std::vector<std::thread> clients;
  for (int i = 0; i < 200; ++i)
    clients.emplace_back([&, i] {
      const auto& [url, bytes] = files[static_cast<size_t>(i) % files.size()];
      const Reply r = roundtrip(s.port(), request_for(url));
      if (r.status == 200 && r.body == bytes) ++right;
    });
  for (auto& c : clients) c.join();
  const auto took = std::chrono::duration_cast<std::chrono::milliseconds>(
      std::chrono::steady_clock::now() - start);
  RecordProperty("ms_for_200_requests", static_cast<int>(took.count()));
  EXPECT_EQ(right, 200);
  EXPECT_LT(took, std::chrono::seconds(10));
}

TEST_F(ViewCommand, ServerMemoryStaysUnder64MiBUnderAbuse) {
  write("index.html", "<!doctype html><title>t</title>");
  write("big.bin", pattern_bytes(1 << 20));
  ViewProcess server({"--port", "0", "--root", dir().string()}, path(".capture"));
  ASSERT_GT(server.port(), 0) << server.err();
  const int port = server.port();

  std::string ranges = "Range: bytes=0-";
  for (int i = 1; i < 1000; ++i) ranges += ",0-";
  ranges += "\r\n";
  std::string many_headers;
  for (int i = 0; i < 100000; ++i) many_headers += "X: y\r\n";
  const std::string endless_line = "GET /" + std::string(size_t{10} << 20, 'a');
  std::string chunked = request_for("/", "Transfer-Encoding: chunked\r\n", "POST");
  for (int i = 0; i < 10; ++i) chunked += "100000\r\n" + std::string(0x100000, 'b') + "\r\n";
  // The ranges once: against the old server that alone took 1 GB.
  std::vector<std::string> abuse{request_for("/big.bin", ranges)};
  for (int copy = 0; copy < 3; ++copy)
    abuse.insert(abuse.end(), {request_for("/", many_headers), endless_line, chunked});
  {
    SlowClients slow(port, 64);
    std::vector<std::thread> clients;
    for (const auto& request : abuse)
      clients.emplace_back([port, &request] { roundtrip(port, request, size_t{4} << 20); });
    for (auto& c : clients) c.join();
  }
  const Reply after = roundtrip(port, request_for("/"));
  EXPECT_EQ(after.status, 200) << after;
  const long peak_kib = server.memory_kib("VmHWM");
  RecordProperty("peak_rss_kib", static_cast<int>(peak_kib));
  EXPECT_GT(peak_kib, 0);
  EXPECT_LT(peak_kib, 64 * 1024) << "VmRSS now " << server.memory_kib("VmRSS") << " KiB";
  EXPECT_EQ(server.stop(), 0) << server.err();
}

TEST_F(ViewCommand, ConnectionsPastTheCapAreAnsweredBusyAtOnce) {
  write("index.html", "page");
  // A child process: the connections' two ends would not both fit under a 1024-file limit.
  ViewProcess server({"--port", "0", "--root", dir().string()}, path(".capture"));
  ASSERT_GT(server.port(), 0) << server.err();
  std::vector<int> open;
  for (int i = 0; i < view_limits::kMaxConnections; ++i) {
    const int fd = testing::connect_loopback(server.port());
    ASSERT_GE(fd, 0) << "connection " << i;
    open.push_back(fd);
  }
  const auto start = std::chrono::steady_clock::now();
  const Reply busy = roundtrip(server.port(), request_for("/"));
  EXPECT_EQ(busy.status, 503) << busy;
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(2));
  for (int fd : open) ::close(fd);
  EXPECT_EQ(server.stop(), 0) << server.err();
}

TEST_F(ViewCommand, PathsOutOfTheRootAndLinksOutOfItAreNotServed) {
  write("secret.txt", "the secret");
  write("site/index.html", "page");
  write("site/sub/a.js", "a");
  fs::create_symlink(path("secret.txt"), path("site/link.txt"));
  fs::create_directory_symlink(dir(), path("site/linked_dir"));
  fs::create_symlink(path("site/index.html"), path("site/inside.html"));
  Serving s(path("site"));
  const std::vector<std::string> outside{"/../secret.txt",
                                         "/%2e%2e/secret.txt",
                                         "/sub/../../secret.txt",
                                         "/sub/%2e%2e/%2e%2e/secret.txt",
                                         "//secret.txt",
                                         path("secret.txt").string(),
                                         "../secret.txt",
                                         "http://127.0.0.1/../secret.txt",
                                         "/link.txt",
                                         "/linked_dir/secret.txt"};
  for (const auto& target : outside) {
    const Reply r = roundtrip(s.port(), request_for(target));
    EXPECT_TRUE(r.status == 404 || r.status == 400) << target << ": " << r;
    EXPECT_FALSE(contains(r.body, "the secret")) << target;
  }
  // A link whose target is inside the root is served.
  EXPECT_EQ(roundtrip(s.port(), request_for("/inside.html")).body, "page");
}

TEST_F(ViewCommand, LinkOutOfTheRootIsNamedWhenSkipped) {
  write("secret.txt", "the secret");
  write("site/index.html", "page");
  fs::create_symlink(path("secret.txt"), path("site/link.txt"));
  ViewProcess server({"--port", "0", "--root", path("site").string()}, path(".capture"));
  ASSERT_GT(server.port(), 0) << server.err();
  EXPECT_EQ(server.stop(), 0);
  EXPECT_TRUE(contains(server.err(), "link.txt not served: a link to outside it")) << server.err();
}

TEST_F(ViewCommand, RootWithoutIndexIsRefusedWithItsName) {
  const auto r = run({"view", "--root", dir().string(), "--port", "0"});
  ASSERT_TRUE(r.exited) << r;
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_TRUE(contains(r.err, "--root " + dir().string())) << r;
  EXPECT_TRUE(contains(r.err, "no index.html")) << r;
}

TEST_F(ViewCommand, RootTooBigToHoldIsRefusedAsBadInput) {
  write("index.html", "x");
  write("huge.bin", "");
  fs::resize_file(path("huge.bin"), kMaxSiteBytes + 1);  // sparse: no disk written
  const auto r = run({"view", "--root", dir().string(), "--port", "0"});
  ASSERT_TRUE(r.exited) << r;
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_TRUE(contains(r.err, "--root " + dir().string())) << r;
  EXPECT_TRUE(contains(r.err, "64 MiB")) << r;
}

TEST_F(ViewCommand, PortInUseIsRefusedWithItsNumber) {
  write("index.html", "x");
  Serving taken(dir());
  ASSERT_GT(taken.port(), 0);
  const std::string port = std::to_string(taken.port());
  const auto r = run({"view", "--root", dir().string(), "--port", port});
  ASSERT_TRUE(r.exited) << r;
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_TRUE(contains(r.err, "--port " + port + ": cannot listen on 127.0.0.1:" + port)) << r;
}

TEST_F(ViewCommand, PortOutOfRangeIsRefused) {
  const auto r = run({"view", "--port", "70000"});
  ASSERT_TRUE(r.exited) << r;
  EXPECT_NE(r.exit_code, 0) << r;
  EXPECT_TRUE(contains(r.err, "70000")) << r;
}

TEST_F(ViewCommand, HostThatIsNotAnAddressIsRefused) {
  write("index.html", "x");
  for (const std::string host : {"localhost", "127.0.0.1.5", "", "0.0.0.0:80"}) {
    const auto r = run({"view", "--root", dir().string(), "--port", "0", "--host", host});
    ASSERT_TRUE(r.exited) << r;
    EXPECT_EQ(r.exit_code, 2) << r;
    EXPECT_TRUE(contains(r.err, "--host " + host + ": not an IP address")) << r;
  }
}

TEST_F(ViewCommand, HostNotOfThisMachineIsRefusedAfterTheWarning) {
  write("index.html", "x");
  // 192.0.2.1 is for documentation (RFC 5737): no machine has it.
  const auto r = run({"view", "--root", dir().string(), "--port", "0", "--host", "192.0.2.1"});
  ASSERT_TRUE(r.exited) << r;
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_TRUE(contains(r.err, "--host 192.0.2.1: the viewer is then reachable from other machines"))
      << r;
  EXPECT_TRUE(contains(r.err, "--host 192.0.2.1: cannot listen on 192.0.2.1:0")) << r;
}

TEST_F(ViewCommand, EveryInterfaceIsServedWithAWarning) {
  write("index.html", "page");
  ViewProcess server({"--port", "0", "--root", dir().string(), "--host", "0.0.0.0"},
                     path(".capture"));
  ASSERT_GT(server.port(), 0) << server.err();
  EXPECT_EQ(roundtrip(server.port(), request_for("/")).body, "page");
  EXPECT_EQ(server.stop(), 0);
  EXPECT_TRUE(contains(server.err(),
                       "--host 0.0.0.0: the viewer is then reachable from other "
                       "machines"))
      << server.err();
}

TEST_F(ViewCommand, AnyLoopbackAddressIsServedWithoutAWarning) {
  write("index.html", "page");
  // All of 127.0.0.0/8 is this machine.
  ViewProcess server({"--port", "0", "--root", dir().string(), "--host", "127.0.0.2"},
                     path(".capture"));
  ASSERT_GT(server.port(), 0) << server.err();
  EXPECT_EQ(server.stop(), 0);
  EXPECT_EQ(server.err(), "");
}

TEST_F(ViewCommand, HelpSaysHowToOpenThePageAndWhoCanReachIt) {
  const auto r = run({"view", "--help"});
  ASSERT_EQ(r.exit_code, 0) << r;
  EXPECT_TRUE(contains(r.out, "127.0.0.1")) << r;
  EXPECT_TRUE(contains(r.out, "index.html")) << r;
  EXPECT_TRUE(contains(r.out, "--port")) << r;
  EXPECT_TRUE(contains(r.out, "--host")) << r;
  EXPECT_TRUE(contains(r.out, "other machines")) << r;
}

}  // namespace
}  // namespace boidloop::cli
