// `boidloop view`: the files of the page served on 127.0.0.1, and the messages for a missing page
// or a port that cannot be had. (The page itself is tested in a browser: web/tests.)

#include "cli/view_command.hpp"

#include <gtest/gtest.h>
#include <httplib.h>

#include <string>
#include <thread>

#include "cli/cli_test_support.hpp"

namespace boidloop::cli {
namespace {

using testing::CliTest;
using testing::contains;

using ViewCommand = CliTest;

// A server of dir() on a free port, listening on its own thread until the test ends.
class Serving {
 public:
  explicit Serving(const std::string& root) : server_(root) {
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

TEST_F(ViewCommand, ServesThePageFilesOnLoopback) {
  write("index.html", "<!doctype html><title>t</title>");
  write("boidloop.js", "var x = 1;");
  Serving s(dir().string());
  ASSERT_GT(s.port(), 0);
  httplib::Client client("127.0.0.1", s.port());
  const auto index = client.Get("/");
  ASSERT_TRUE(index);
  EXPECT_EQ(index->status, 200);
  EXPECT_EQ(index->body, "<!doctype html><title>t</title>");
  const auto js = client.Get("/boidloop.js");
  ASSERT_TRUE(js);
  EXPECT_EQ(js->get_header_value("Content-Type"), "text/javascript");
  EXPECT_EQ(js->get_header_value("Cache-Control"), "no-store");
  const auto missing = client.Get("/no-such-file");
  ASSERT_TRUE(missing);
  EXPECT_EQ(missing->status, 404);
}

TEST_F(ViewCommand, RootWithoutIndexIsRefusedWithItsName) {
  const auto r = run({"view", "--root", dir().string(), "--port", "0"});
  ASSERT_TRUE(r.exited) << r;
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_TRUE(contains(r.err, "--root " + dir().string())) << r;
  EXPECT_TRUE(contains(r.err, "no index.html")) << r;
}

TEST_F(ViewCommand, PortInUseIsRefusedWithItsNumber) {
  write("index.html", "x");
  Serving taken(dir().string());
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

TEST_F(ViewCommand, HelpSaysHowToOpenThePage) {
  const auto r = run({"view", "--help"});
  ASSERT_EQ(r.exit_code, 0) << r;
  EXPECT_TRUE(contains(r.out, "127.0.0.1")) << r;
  EXPECT_TRUE(contains(r.out, "index.html")) << r;
  EXPECT_TRUE(contains(r.out, "--port")) << r;
}

}  // namespace
}  // namespace boidloop::cli
