#include "io/checkpoint.hpp"

#include <gtest/gtest.h>

#include <unistd.h>
#include "io_test_support.hpp"

#include <bit>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <string_view>

#include "io/atomic_file.hpp"
#include "io/gsd.hpp"

namespace boidloop::io {
namespace {

namespace fs = std::filesystem;

using testing::Contains;

// A new file each time (rewriting a file in place can make the file system flush it to disk).
void spit(const fs::path& p, std::string_view bytes) {
  fs::remove(p);
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

// Every bit pattern, NaNs, infinities, subnormals and -0 included.
State random_state(int n_boids, int n_nodes, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  State s;
  s.resize(n_boids, n_nodes);
  for (auto* v : {&s.x, &s.y, &s.vx, &s.vy, &s.nx, &s.ny, &s.ux, &s.uy})
    for (double& d : *v) d = std::bit_cast<double>(rng());
  s.step = static_cast<std::int64_t>(rng() >> 1);
  return s;
}

bool bits_equal(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::bit_cast<std::uint64_t>(a[i]) != std::bit_cast<std::uint64_t>(b[i])) return false;
  return true;
}

Params unusual_params() {
  Params p;
  p.n_boids = 37;
  p.n_nodes = 23;
  p.d_align = 0.1 + 0.2;  // 0.30000000000000004
  p.alpha_bend = 1.2345678901234567e-3;
  p.k_spring = 12345.678901234567;
  p.start = Start::still;
  p.integrator = Integrator::explicit_euler;
  p.pair_precision = PairPrecision::mixed;
  p.seed = 9007199254740991ull;
  p.sample_every = 7;
  return p;
}

class CheckpointFile : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("boidloop_checkpoint_test_" + std::string(info->name()) +
                                        "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  std::string error_of(const std::string& p) const {
    try {
      read_checkpoint(p);
    } catch (const FormatError& e) {
      return e.what();
    }
    ADD_FAILURE() << "no error reading " << p;
    return "";
  }

  fs::path dir_;
};

TEST_F(CheckpointFile, RoundTripsBitForBit) {
  ASSERT_FALSE(validate(unusual_params()).has_value());
  for (const auto& [nb, nn] : std::vector<std::pair<int, int>>{{37, 23}, {0, 5}, {1, 0}, {0, 0}}) {
    const Params p = unusual_params();
    const State s = random_state(nb, nn, static_cast<std::uint64_t>(nb * 100 + nn));
    write_checkpoint(path("c.ckpt"), p, s);
    EXPECT_FALSE(fs::exists(temporary_name(path("c.ckpt"))));
    const Checkpoint c = read_checkpoint(path("c.ckpt"));
    EXPECT_EQ(c.params, p);
    EXPECT_EQ(hash(c.state), hash(s));
    EXPECT_EQ(c.state.step, s.step);
    EXPECT_TRUE(bits_equal(c.state.x, s.x) && bits_equal(c.state.vy, s.vy) &&
                bits_equal(c.state.nx, s.nx) && bits_equal(c.state.uy, s.uy));
  }
  const Checkpoint d = parse_checkpoint(checkpoint_bytes(Params{}, State{}), "x");
  EXPECT_EQ(d.params, Params{});
  EXPECT_EQ(d.state, State{});
}

TEST_F(CheckpointFile, LayoutIsAsDocumented) {
  State s;
  s.resize(1, 2);
  s.x[0] = 1.0;
  s.uy[1] = -2.0;
  s.step = 5;
  const std::string b = checkpoint_bytes(Params{}, s);
  EXPECT_EQ(b.substr(0, 8), std::string("\x89"
                                        "BLCK\r\n\x1a",
                                        8));
  EXPECT_EQ(b.substr(8, 8), std::string("\2\0\0\0\0\0\0\0", 8));
  const std::string_view payload = std::string_view(b).substr(32);
  std::uint64_t size = 0, sum = 0;
  for (int i = 7; i >= 0; --i) {
    size = size << 8 | static_cast<unsigned char>(b[16 + i]);
    sum = sum << 8 | static_cast<unsigned char>(b[24 + i]);
  }
  EXPECT_EQ(size, payload.size());
  EXPECT_EQ(sum, fnv1a64(payload));
  // The payload ends with the 12 doubles of 1 boid and 2 nodes (x first, uy of node 1 last),
  // then the counts of no samples and no modes.
  EXPECT_EQ(b.substr(b.size() - 16), std::string(16, '\0'));
  EXPECT_EQ(b.substr(b.size() - 16 - 8, 8), std::string("\0\0\0\0\0\0\0\xc0", 8));
  EXPECT_EQ(b.substr(b.size() - 16 - 12 * 8, 8), std::string("\0\0\0\0\0\0\xf0\x3f", 8));
}

std::vector<std::uint64_t> bits(const std::vector<double>& v) {
  std::vector<std::uint64_t> out;
  for (const double d : v) out.push_back(std::bit_cast<std::uint64_t>(d));
  return out;
}

// The samples come back to the bit: a restarted run continues the time series and analysis of
// the run that did not stop.
TEST_F(CheckpointFile, SamplesRoundTripExactly) {
  const State s = random_state(4, 9, 2);
  std::vector<ClassifySample> samples;
  for (int k = 0; k < 3; ++k) {
    State at = random_state(4, 9, 10 + k);
    at.step = 10 * k;
    samples.push_back(make_sample(at, 0.01 * k, 6));
  }
  samples[1].obs.escaped = 3;
  samples[2].obs.rotation = -1;
  const Checkpoint c = parse_checkpoint(checkpoint_bytes(unusual_params(), s, samples), "c");
  ASSERT_EQ(c.samples.size(), samples.size());
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const ClassifySample &a = samples[k], &b = c.samples[k];
    EXPECT_EQ(a.step, b.step);
    EXPECT_EQ(std::bit_cast<std::uint64_t>(a.t), std::bit_cast<std::uint64_t>(b.t));
    EXPECT_EQ(a.obs.polarization, b.obs.polarization);
    EXPECT_EQ(a.obs.max_spring_strain, b.obs.max_spring_strain);
    EXPECT_EQ(a.obs.escaped, b.obs.escaped);
    EXPECT_EQ(a.obs.rotation, b.obs.rotation);
    EXPECT_EQ(a.modes.cx, b.modes.cx);
    EXPECT_EQ(bits(a.modes.amplitude), bits(b.modes.amplitude));
    EXPECT_EQ(bits(a.modes.phase), bits(b.modes.phase));
  }
  samples[1].modes.amplitude.pop_back();
  EXPECT_THROW(checkpoint_bytes(Params{}, s, samples), std::invalid_argument);
}

// Checkpoints of version 1 (no samples) still restart.
TEST_F(CheckpointFile, VersionOneIsRead) {
  const State s = random_state(3, 5, 4);
  std::string b = checkpoint_bytes(Params{}, s);
  b.resize(b.size() - 16);  // no sample counts
  b[8] = 1;
  const std::uint64_t size = b.size() - 32, sum = fnv1a64(std::string_view(b).substr(32));
  for (int i = 0; i < 8; ++i) {
    b[16 + i] = static_cast<char>(size >> (8 * i));
    b[24 + i] = static_cast<char>(sum >> (8 * i));
  }
  const Checkpoint c = parse_checkpoint(b, "v1.ckpt");
  EXPECT_EQ(c.state.x, s.x);
  EXPECT_TRUE(c.samples.empty());
}

TEST_F(CheckpointFile, Fnv1a64KnownValues) {
  EXPECT_EQ(fnv1a64(""), 0xcbf29ce484222325ull);
  EXPECT_EQ(fnv1a64("a"), 0xaf63dc4c8601ec8cull);
  EXPECT_EQ(fnv1a64("foobar"), 0x85944171f73967e8ull);
}

TEST_F(CheckpointFile, ReplacesAnOldCheckpoint) {
  write_checkpoint(path("c.ckpt"), Params{}, random_state(3, 5, 1));
  const State s = random_state(4, 6, 2);
  write_checkpoint(path("c.ckpt"), unusual_params(), s);
  EXPECT_EQ(hash(read_checkpoint(path("c.ckpt")).state), hash(s));
  EXPECT_THROW(write_checkpoint(path("no/such/dir/c.ckpt"), Params{}, s), std::runtime_error);
}

TEST_F(CheckpointFile, EveryCutIsReported) {
  const std::string full = checkpoint_bytes(unusual_params(), random_state(5, 7, 3));
  for (std::size_t size = 0; size < full.size(); ++size) {
    try {
      parse_checkpoint(std::string_view(full).substr(0, size), "c.ckpt");
      FAIL() << "no error at size " << size;
    } catch (const FormatError& e) {
      const std::string what = e.what();
      ASSERT_TRUE(Contains(what, "c.ckpt: "));
      if (size == 0)
        ASSERT_TRUE(Contains(what, "empty"));
      else
        ASSERT_TRUE(Contains(what, "truncated checkpoint")) << size << ": " << what;
    }
  }
}

TEST_F(CheckpointFile, EveryCorruptByteIsReported) {
  const std::string full = checkpoint_bytes(unusual_params(), random_state(5, 7, 4));
  std::mt19937 rng(5);
  for (std::size_t at = 0; at < full.size(); ++at) {
    std::string bytes = full;
    bytes[at] = static_cast<char>(bytes[at] ^ static_cast<char>(1 + rng() % 255));
    EXPECT_THROW(parse_checkpoint(bytes, "c.ckpt"), FormatError) << "byte " << at;
  }
  std::string longer = full + "x";
  try {
    parse_checkpoint(longer, "c.ckpt");
    FAIL();
  } catch (const FormatError& e) {
    EXPECT_TRUE(Contains(e.what(), "1 unexpected bytes after the payload"));
  }
  std::string flipped = full;
  flipped[full.size() - 1] ^= 1;
  try {
    parse_checkpoint(flipped, "c.ckpt");
    FAIL();
  } catch (const FormatError& e) {
    EXPECT_TRUE(Contains(e.what(), "checksum mismatch"));
  }
}

TEST_F(CheckpointFile, VersionAndWrongKinds) {
  std::string b = checkpoint_bytes(Params{}, State{});
  b[8] = 3;
  try {
    parse_checkpoint(b, "c.ckpt");
    FAIL();
  } catch (const FormatError& e) {
    EXPECT_TRUE(Contains(e.what(), "version 3 is not supported"));
  }
  spit(path("p.ckpt"), std::string("\x89PNG\r\n\x1a\n", 8) + std::string(100, '\0'));
  EXPECT_TRUE(Contains(error_of(path("p.ckpt")), "not a boidloop checkpoint (it is a PNG image)"));
  spit(path("s.ckpt"), "kind,x,y,vx,vy\n");
  EXPECT_TRUE(Contains(error_of(path("s.ckpt")), "text starting 'kind,x,y,vx,vy'"));
  {
    GsdWriter w(path("t.gsd"));
    w.write_frame(random_state(2, 5, 1), 0);
  }
  EXPECT_TRUE(Contains(error_of(path("t.gsd")), "it is a GSD file"));
  EXPECT_TRUE(Contains(error_of(path("missing.ckpt")), "cannot read"));
  EXPECT_TRUE(Contains(error_of(dir_.string()), "directory"));
}

// The payload's own structure is checked too (a checksum that matches bad contents).
TEST_F(CheckpointFile, InconsistentPayloadsAreReported) {
  const auto rehash = [](std::string b) {
    const std::uint64_t size = b.size() - 32, sum = fnv1a64(std::string_view(b).substr(32));
    for (int i = 0; i < 8; ++i) {
      b[16 + i] = static_cast<char>(size >> (8 * i));
      b[24 + i] = static_cast<char>(sum >> (8 * i));
    }
    return b;
  };
  const std::string good = checkpoint_bytes(Params{}, random_state(2, 5, 9));
  std::string more_boids = good;
  const std::size_t toml_size = static_cast<unsigned char>(good[32]) |
                                static_cast<std::size_t>(static_cast<unsigned char>(good[33])) << 8;
  more_boids[32 + 8 + toml_size + 8] = 3;  // n_boids 2 -> 3
  try {
    parse_checkpoint(rehash(more_boids), "c.ckpt");
    FAIL();
  } catch (const FormatError& e) {
    EXPECT_TRUE(Contains(e.what(), "3 boids and 5 nodes need"));
  }
  std::string bad_toml = good;
  const std::size_t at = good.find("n_boids = ");
  ASSERT_NE(at, std::string::npos);
  bad_toml[at + 10] = 'x';
  try {
    parse_checkpoint(rehash(bad_toml), "c.ckpt");
    FAIL();
  } catch (const FormatError& e) {
    EXPECT_TRUE(Contains(e.what(), "parameters cannot be used"));
  }
  std::string long_toml = good;
  long_toml[32 + 7] = 1;
  try {
    parse_checkpoint(rehash(long_toml), "c.ckpt");
    FAIL();
  } catch (const FormatError& e) {
    EXPECT_TRUE(Contains(e.what(), "runs past the end"));
  }
}

}  // namespace
}  // namespace boidloop::io
