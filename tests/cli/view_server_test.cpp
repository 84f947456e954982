// The viewer's HTTP server in this process: the page's files as they were at start, GET and HEAD
// only, and answers that stay right and prompt under abuse (a thousand ranges, slow clients,
// paths out of the root). The command around it: view_command_test.cpp.

#include "cli/view_server.hpp"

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

using ViewServerTest = CliTest;

TEST_F(ViewServerTest, ServesThePageFilesOnLoopback) {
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

TEST_F(ViewServerTest, FilesAreServedAsTheyWereAtStartNotFromDisk) {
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

TEST_F(ViewServerTest, HeadGivesTheLengthAndTypeWithoutTheBody) {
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

TEST_F(ViewServerTest, MethodsOtherThanGetAndHeadAndRequestBodiesAreRefused) {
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

TEST_F(ViewServerTest, AThousandRangesGetTheWholeFileOnce) {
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

TEST_F(ViewServerTest, SixtyFourSlowClientsDoNotStarveTwoHundredOthers) {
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

TEST_F(ViewServerTest, PathsOutOfTheRootAndLinksOutOfItAreNotServed) {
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

}  // namespace
}  // namespace boidloop::cli
