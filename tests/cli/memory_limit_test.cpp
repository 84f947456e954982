#include "cli/memory_limit.hpp"

#include <gtest/gtest.h>

#include <string>

#include "cli/cli_test_support.hpp"
#include "core/errors.hpp"

namespace boidloop::cli {
namespace {

using testing::contains;

TEST(MemoryLimit, SizesTakeTheirUnits) {
  EXPECT_EQ(parse_size("123"), 123.0);
  EXPECT_EQ(parse_size("64K"), 64.0 * 1024);
  EXPECT_EQ(parse_size("500M"), 500.0 * 1024 * 1024);
  EXPECT_EQ(parse_size("1.5GiB"), 1.5 * 1024 * 1024 * 1024);
  EXPECT_EQ(parse_size("2t"), 2.0 * 1024 * 1024 * 1024 * 1024);
  for (const char* bad : {"", "G", "-1G", "0", "8Q", "nanG", "1e999"})
    EXPECT_FALSE(parse_size(bad)) << bad;
}

TEST(MemoryLimit, TheMachineHasSomeMemoryAvailable) {
  const auto free = available_memory();
  ASSERT_TRUE(free);
  EXPECT_GT(*free, 16.0 * 1024 * 1024);
}

TEST(MemoryLimit, ARunAboveTheLimitIsRefusedNamingItsKeys) {
  Params p;
  p.n_boids = 10000000;
  try {
    check_memory(p, 1, "1G");
    FAIL() << "no refusal";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_TRUE(contains(m, "more than the 1.0 GiB --memory-limit allows")) << m;
    EXPECT_TRUE(contains(m, "n_boids = 10000000")) << m;
    EXPECT_TRUE(contains(m, "sample_every")) << m;
  }
  EXPECT_NO_THROW(check_memory(Params{}, 1, "1G"));
  EXPECT_THROW(check_memory(Params{}, 1000, "1G"), InputError);  // a thousand at once
  EXPECT_THROW(check_memory(Params{}, 1, "lots"), InputError);
}

class MemoryLimitCli : public testing::CliTest {};

// Out of memory once came as std::bad_alloc after many seconds; now at once, before any file.
TEST_F(MemoryLimitCli, RunAndSweepRefuseBeforeAnyFile) {
  const auto r =
      run({"run", "--set", "sample_every=1", "--set", "gsd_every=0", "--set", "t_max=100000000",
           "--set", "dt=0.001", "--quiet", "--out", path("out").string()});
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_TRUE(contains(r.err, "would need about")) << r;
  EXPECT_FALSE(std::filesystem::exists(path("out")));
  write("s.toml", "[vary.n_boids]\nvalues = [100, 400]\n");
  const auto s =
      run({"sweep", "s.toml", "--memory-limit", "1M", "--quiet", "--out", path("sweep").string()});
  EXPECT_EQ(s.exit_code, 2) << s;
  EXPECT_TRUE(contains(s.err, "--memory-limit allows")) << s;
  EXPECT_FALSE(std::filesystem::exists(path("sweep")));
}

}  // namespace
}  // namespace boidloop::cli
