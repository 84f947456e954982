#include "io/checkpoint.hpp"

#include <gtest/gtest.h>

#include <unistd.h>
#include "io_test_support.hpp"

#include <sys/stat.h>

#include <bit>
#include <chrono>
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
#include "io/input_limits.hpp"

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

// Every finite bit pattern, subnormals and -0 included (a checkpoint holds no NaN nor infinity),
// at a step below 2^62.
State random_state(int n_boids, int n_nodes, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  State s;
  s.resize(n_boids, n_nodes);
  for (auto* v : {&s.x, &s.y, &s.vx, &s.vy, &s.nx, &s.ny, &s.ux, &s.uy})
    for (double& d : *v) {
      do {
        d = std::bit_cast<double>(rng());
      } while (!std::isfinite(d));
    }
  s.step = static_cast<std::int64_t>(rng() >> 2);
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

// `p` with the particle counts of `s`, as a run's checkpoint has them.
Params params_for(const State& s, Params p = unusual_params()) {
  p.n_boids = s.n_boids();
  p.n_nodes = s.n_nodes();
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
  for (const auto& [nb, nn] : std::vector<std::pair<int, int>>{{37, 23}, {1, 5}, {2, 60}}) {
    const State s = random_state(nb, nn, static_cast<std::uint64_t>(nb * 100 + nn));
    const Params p = params_for(s);
    write_checkpoint(path("c.ckpt"), p, s);
    EXPECT_FALSE(fs::exists(temporary_name(path("c.ckpt"))));
    const Checkpoint c = read_checkpoint(path("c.ckpt"));
    EXPECT_EQ(c.params, p);
    EXPECT_EQ(hash(c.state), hash(s));
    EXPECT_EQ(c.state.step, s.step);
    EXPECT_TRUE(bits_equal(c.state.x, s.x) && bits_equal(c.state.vy, s.vy) &&
                bits_equal(c.state.nx, s.nx) && bits_equal(c.state.uy, s.uy));
  }
  State defaults;
  defaults.resize(Params{}.n_boids, Params{}.n_nodes);
  const Checkpoint d = parse_checkpoint(checkpoint_bytes(Params{}, defaults), "x");
  EXPECT_EQ(d.params, Params{});
  EXPECT_EQ(d.state, defaults);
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
  EXPECT_EQ(b.substr(8, 8), std::string("\3\0\0\0\0\0\0\0", 8));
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
  samples[2].obs.loop_crossed = 1;
  const Checkpoint c = parse_checkpoint(checkpoint_bytes(params_for(s), s, samples), "c");
  ASSERT_EQ(c.samples.size(), samples.size());
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const ClassifySample &a = samples[k], &b = c.samples[k];
    EXPECT_EQ(a.step, b.step);
    EXPECT_EQ(std::bit_cast<std::uint64_t>(a.t), std::bit_cast<std::uint64_t>(b.t));
    EXPECT_EQ(a.obs.polarization, b.obs.polarization);
    EXPECT_EQ(a.obs.max_spring_strain, b.obs.max_spring_strain);
    EXPECT_EQ(a.obs.escaped, b.obs.escaped);
    EXPECT_EQ(a.obs.rotation, b.obs.rotation);
    EXPECT_TRUE(bits_equal({a.obs.centroid_vx, a.obs.centroid_vy, a.obs.node_spin},
                           {b.obs.centroid_vx, b.obs.centroid_vy, b.obs.node_spin}));
    EXPECT_EQ(a.obs.loop_crossed, b.obs.loop_crossed);
    EXPECT_EQ(a.modes.cx, b.modes.cx);
    EXPECT_EQ(bits(a.modes.amplitude), bits(b.modes.amplitude));
    EXPECT_EQ(bits(a.modes.phase), bits(b.modes.phase));
  }
  samples[1].modes.amplitude.pop_back();
  EXPECT_THROW(checkpoint_bytes(Params{}, s, samples), std::invalid_argument);
}

// The header's size and checksum made to match `b`'s payload again.
std::string rehashed(std::string b) {
  const std::uint64_t size = b.size() - 32, sum = fnv1a64(std::string_view(b).substr(32));
  for (int i = 0; i < 8; ++i) {
    b[16 + i] = static_cast<char>(size >> (8 * i));
    b[24 + i] = static_cast<char>(sum >> (8 * i));
  }
  return b;
}

// Checkpoints of version 1 (no samples) still restart.
TEST_F(CheckpointFile, VersionOneIsRead) {
  const State s = random_state(3, 5, 4);
  std::string b = checkpoint_bytes(params_for(s), s);
  b.resize(b.size() - 16);  // no sample counts
  b[8] = 1;
  b = rehashed(b);
  const Checkpoint c = parse_checkpoint(b, "v1.ckpt");
  EXPECT_EQ(c.state.x, s.x);
  EXPECT_TRUE(c.samples.empty());
}

// Checkpoints of version 2 (samples without the loop's motion) still restart, with zeros there.
TEST_F(CheckpointFile, VersionTwoIsRead) {
  State s = random_state(3, 5, 4);
  s.step = 100;
  State at;
  at.resize(3, 5);
  for (int k = 0; k < 5; ++k) at.nx[k] = std::cos(1.2566 * k), at.ny[k] = std::sin(1.2566 * k);
  at.ux[0] = 0.5;  // a centroid velocity and a spin
  const std::vector<ClassifySample> samples{make_sample(at, 0.0, 2), make_sample(at, 0.1, 2)};
  ASSERT_NE(samples[0].obs.centroid_vx, 0.0);
  const std::string v3 = checkpoint_bytes(params_for(s), s, samples);
  // Each sample of 3 modes ends with the 4 words of version 3: drop them.
  const std::size_t sample = 8 * (2 + 12 + 2 + 2 + 2 * 3 + 4);
  std::string b = v3.substr(0, v3.size() - 2 * sample);
  for (int k = 0; k < 2; ++k) b += v3.substr(v3.size() - (2 - k) * sample, sample - 32);
  b[8] = 2;
  b = rehashed(b);
  const Checkpoint c = parse_checkpoint(b, "v2.ckpt");
  ASSERT_EQ(c.samples.size(), 2u);
  EXPECT_EQ(c.samples[1].obs.polarization, samples[1].obs.polarization);
  EXPECT_EQ(c.samples[1].modes.phase, samples[1].modes.phase);
  EXPECT_EQ(c.samples[1].obs.centroid_vx, 0.0);
  EXPECT_EQ(c.samples[1].obs.loop_crossed, 0);
}

TEST_F(CheckpointFile, Fnv1a64KnownValues) {
  EXPECT_EQ(fnv1a64(""), 0xcbf29ce484222325ull);
  EXPECT_EQ(fnv1a64("a"), 0xaf63dc4c8601ec8cull);
  EXPECT_EQ(fnv1a64("foobar"), 0x85944171f73967e8ull);
}

TEST_F(CheckpointFile, ReplacesAnOldCheckpoint) {
  const State old = random_state(3, 5, 1);
  write_checkpoint(path("c.ckpt"), params_for(old, Params{}), old);
  const State s = random_state(4, 6, 2);
  write_checkpoint(path("c.ckpt"), params_for(s), s);
  EXPECT_EQ(hash(read_checkpoint(path("c.ckpt")).state), hash(s));
  EXPECT_THROW(write_checkpoint(path("no/such/dir/c.ckpt"), Params{}, s), std::runtime_error);
}

TEST_F(CheckpointFile, EveryCutIsReported) {
  const State s = random_state(5, 7, 3);
  const std::string full = checkpoint_bytes(params_for(s), s);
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
  const State s = random_state(5, 7, 4);
  const std::string full = checkpoint_bytes(params_for(s), s);
  ASSERT_NO_THROW(parse_checkpoint(full, "c.ckpt"));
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
  b[8] = 4;
  try {
    parse_checkpoint(b, "c.ckpt");
    FAIL();
  } catch (const FormatError& e) {
    EXPECT_TRUE(Contains(e.what(), "version 4 is not supported"));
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
  const auto rehash = rehashed;
  const State two = random_state(2, 5, 9);
  const std::string good = checkpoint_bytes(params_for(two, Params{}), two);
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

void put_u64_at(std::string& b, std::size_t at, std::uint64_t v) {
  for (int i = 0; i < 8; ++i) b[at + i] = static_cast<char>(v >> (8 * i));
}

std::string parse_error(const std::string& bytes) {
  try {
    parse_checkpoint(bytes, "c.ckpt");
  } catch (const FormatError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error";
  return "";
}

// A crafted checkpoint (a checksum that matches) is checked as a checkpoint: its step, its
// counts against the key table and its own parameters, its values and its samples. A step of 2^63
// was read as a negative one and only the GSD writer refused it, as "GSD frame: negative step".
TEST_F(CheckpointFile, ItsContentsAreThoseOfACheckpoint) {
  const State s = random_state(2, 5, 9);
  const std::string good = checkpoint_bytes(params_for(s, Params{}), s);
  ASSERT_NO_THROW(parse_checkpoint(good, "c.ckpt"));
  const std::size_t toml_size = static_cast<unsigned char>(good[32]) |
                                static_cast<std::size_t>(static_cast<unsigned char>(good[33])) << 8;
  const std::size_t step_at = 32 + 8 + toml_size, boids_at = step_at + 8, nodes_at = step_at + 16;

  for (const std::uint64_t step :
       {std::uint64_t{1} << 63, ~std::uint64_t{0}, std::uint64_t{1} << 62}) {
    std::string b = good;
    put_u64_at(b, step_at, step);
    const std::string e = parse_error(rehashed(b));
    EXPECT_TRUE(Contains(e, "c.ckpt: corrupt checkpoint: step " + std::to_string(step)));
    EXPECT_FALSE(Contains(e, "GSD"));
  }
  {
    std::string b = good;
    put_u64_at(b, boids_at, 10'000'001);
    EXPECT_TRUE(Contains(parse_error(rehashed(b)), "implausible particle counts 10000001 and 5"));
    put_u64_at(b, boids_at, 0);
    EXPECT_TRUE(Contains(parse_error(rehashed(b)), "implausible particle counts 0 and 5"));
    b = good;
    put_u64_at(b, nodes_at, std::uint64_t{1} << 61);  // 8 * 4 * n overflows
    EXPECT_TRUE(Contains(parse_error(rehashed(b)), "implausible particle counts 2 and"));
  }
  // Counts other than the parameters' (which --restart runs with).
  EXPECT_TRUE(Contains(parse_error(checkpoint_bytes(Params{}, s)),
                       "corrupt checkpoint: it holds 2 boids and 5 nodes, but its parameters "
                       "have n_boids = 400 and n_nodes = 150"));
  // Values a run that had not failed cannot have.
  for (const double bad : {std::nan(""), HUGE_VAL, -HUGE_VAL}) {
    State t = s;
    t.uy[4] = bad;
    EXPECT_TRUE(Contains(parse_error(checkpoint_bytes(params_for(t), t)),
                         "corrupt checkpoint: node 4 has a non-finite vy"));
    t = s;
    t.x[1] = bad;
    EXPECT_TRUE(Contains(parse_error(checkpoint_bytes(params_for(t), t)),
                         "corrupt checkpoint: boid 1 has a non-finite x"));
  }
  // Samples in order, none after the checkpoint's step.
  State at = s;
  at.step = 100;
  std::vector<ClassifySample> samples;
  for (const std::int64_t k : {0, 50, 50, 100}) {
    State here = at;
    here.step = k;
    samples.push_back(make_sample(here, 0.01 * static_cast<double>(k), 3));
  }
  EXPECT_EQ(parse_checkpoint(checkpoint_bytes(params_for(at), at, samples), "c").samples.size(),
            4u);
  samples[2].step = 40;
  EXPECT_TRUE(Contains(parse_error(checkpoint_bytes(params_for(at), at, samples)),
                       "sample 2 is at step 40, before the sample ahead of it (step 50)"));
  samples[2].step = 50;
  samples[3].step = 101;
  EXPECT_TRUE(Contains(parse_error(checkpoint_bytes(params_for(at), at, samples)),
                       "sample 3 is at step 101, after the checkpoint's own step 100"));
  samples[3].step = 100;
  samples[0].step = -1;
  EXPECT_TRUE(Contains(parse_error(checkpoint_bytes(params_for(at), at, samples)),
                       "sample 0 is at step -1, before step 0"));
}

// Only a regular file is read, never waited on, and never more of it than a checkpoint may have:
// the header's payload size is checked against the file and the limit before the payload is read.
TEST_F(CheckpointFile, ReadsOnlyARegularFileWithinItsLimit) {
  const auto t0 = std::chrono::steady_clock::now();
  for (const char* dev : {"/dev/zero", "/dev/null"}) {
    const std::string e = error_of(dev);
    EXPECT_TRUE(Contains(e, std::string(dev) + ": it is a character device, not a checkpoint"));
  }
  ASSERT_EQ(::mkfifo(path("fifo.bin").c_str(), 0600), 0);
  EXPECT_TRUE(Contains(error_of(path("fifo.bin")), "it is a FIFO (named pipe), not a checkpoint"));
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(5));

  const State s = random_state(3, 5, 1);
  write_checkpoint(path("big.ckpt"), params_for(s), s);
  fs::resize_file(path("big.ckpt"), kCheckpointLimit + 1);  // sparse: no disk
  EXPECT_TRUE(Contains(error_of(path("big.ckpt")),
                       "big.ckpt: 4294967297 bytes (4.0 GiB), more than the 4 GiB a checkpoint "
                       "may have"));
  fs::remove(path("big.ckpt"));

  std::string b = checkpoint_bytes(params_for(s), s);
  put_u64_at(b, 16, std::uint64_t{1} << 40);
  spit(path("announces.ckpt"), b);
  EXPECT_TRUE(Contains(error_of(path("announces.ckpt")),
                       "the header announces 1 TiB of payload, more than the 4 GiB a checkpoint "
                       "may have"));
  put_u64_at(b, 16, b.size());
  spit(path("announces.ckpt"), b);
  EXPECT_TRUE(Contains(error_of(path("announces.ckpt")),
                       "truncated checkpoint: the header announces " + std::to_string(b.size()) +
                           " payload bytes, the file holds " + std::to_string(b.size() - 32)));
}

}  // namespace
}  // namespace boidloop::io
