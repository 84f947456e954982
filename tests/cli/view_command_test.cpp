// `boidloop view`: the messages for a missing page, a bad --host or a port that cannot be had, and
// the running command's memory and connection cap under abuse. The server itself:
// view_server_test.cpp; the page: web/tests.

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
using testing::pattern_bytes;
using testing::Reply;
using testing::request_for;
using testing::roundtrip;
using testing::Serving;
using testing::SlowClients;
using testing::ViewProcess;

using ViewCommand = CliTest;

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
