#include "io/gsd.hpp"

#include <gtest/gtest.h>

#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>
#include "io_test_support.hpp"

#include <chrono>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <numbers>
#include <random>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "io/checkpoint.hpp"
#include "io/input_limits.hpp"

namespace boidloop::io {
namespace {

namespace fs = std::filesystem;

using testing::Contains;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A new file each time (rewriting a file in place can make the file system flush it to disk).
void spit(const fs::path& p, std::string_view bytes) {
  fs::remove(p);
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

// Frame f: nodes on a wobbly circle around a centre that drifts with f, boids inside, all with
// full-precision doubles; step 10 f.
State make_state(std::int64_t f, int n_boids = 37, int n_nodes = 23) {
  std::mt19937_64 rng(static_cast<std::uint64_t>(f) * 7919 + 1);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  State s;
  s.resize(n_boids, n_nodes);
  const double cx = 0.3 + 0.01 * static_cast<double>(f), cy = -0.2;
  for (int i = 0; i < n_nodes; ++i) {
    const double a = 2 * std::numbers::pi * i / n_nodes;
    const double r = 1 + 0.05 * u(rng);
    s.nx[i] = cx + r * std::cos(a);
    s.ny[i] = cy + r * std::sin(a);
    s.ux[i] = 0.1 * u(rng);
    s.uy[i] = 0.1 * u(rng);
  }
  for (int i = 0; i < n_boids; ++i) {
    s.x[i] = cx + 0.6 * u(rng);
    s.y[i] = cy + 0.6 * u(rng);
    s.vx[i] = u(rng);
    s.vy[i] = u(rng);
  }
  s.step = 10 * f;
  return s;
}

GsdLog make_log(std::int64_t f) {
  return {{"energy", 1.5 * static_cast<double>(f) + 0.1},
          {"order/polar", std::sin(static_cast<double>(f))}};
}

double time_of(std::int64_t f) {
  return 0.005 * static_cast<double>(10 * f);
}

class Gsd : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("boidloop_gsd_test_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  std::string make(const std::string& name, std::int64_t frames) const {
    GsdWriter w(path(name));
    for (std::int64_t f = 0; f < frames; ++f) w.write_frame(make_state(f), time_of(f), make_log(f));
    return path(name);
  }

  std::string error_of(const std::string& p, std::int64_t frame = -1) const {
    try {
      GsdReader(p).read_frame(frame);
    } catch (const FormatError& e) {
      return e.what();
    }
    ADD_FAILURE() << "no error reading " << p << " frame " << frame;
    return "";
  }

  fs::path dir_;
};

void expect_frame(const GsdReader& r, std::int64_t f) {
  const GsdFrame got = r.read_frame(f);
  const State want = make_state(f);
  EXPECT_TRUE(got.exact);
  EXPECT_EQ(got.state, want) << "frame " << f;
  EXPECT_EQ(hash(got.state), hash(want)) << "frame " << f;
  EXPECT_EQ(got.time, time_of(f));
  EXPECT_EQ(got.log, make_log(f));
}

TEST_F(Gsd, RoundTripsManyFramesExactly) {
  const GsdReader r(make("t.gsd", 60));  // 60 x 21 chunks: the index grows several times
  ASSERT_EQ(r.n_frames(), 60);
  EXPECT_EQ(r.incomplete_frames(), 0);
  EXPECT_EQ(r.file().schema(), "hoomd");
  EXPECT_EQ(r.file().schema_version(), gsd_version(1, 4));
  for (std::int64_t f = 0; f < 60; ++f) expect_frame(r, f);
}

TEST_F(Gsd, WritesTheHoomdChunks) {
  const GsdReader r(make("t.gsd", 3));
  const GsdFileReader& file = r.file();
  const std::int64_t f = 2;
  const State s = make_state(f);
  const std::size_t nb = 37, nn = 23, n = nb + nn;
  const auto get = [&](std::string_view name) {
    const GsdChunkInfo* c = file.find(f, name);
    EXPECT_NE(c, nullptr) << name;
    return c;
  };
  EXPECT_EQ(file.read_integers(*get("configuration/step")), std::vector<std::int64_t>{20});
  EXPECT_EQ(get("configuration/step")->type, GsdType::uint64);
  EXPECT_EQ(file.read_integers(*get("configuration/dimensions")), std::vector<std::int64_t>{2});
  EXPECT_EQ(get("configuration/dimensions")->type, GsdType::uint8);
  EXPECT_EQ(file.read_integers(*get("particles/N")), std::vector<std::int64_t>{60});
  EXPECT_EQ(get("particles/N")->type, GsdType::uint32);
  EXPECT_EQ(file.read_strings(*get("particles/types")), (std::vector<std::string>{"boid", "node"}));
  EXPECT_EQ(get("particles/types")->type, GsdType::int8);
  const auto typeid_values = file.read_integers(*get("particles/typeid"));
  for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(typeid_values[i], i < nb ? 0 : 1);

  double cx = 0, cy = 0;
  for (std::size_t i = 0; i < nn; ++i) cx += s.nx[i], cy += s.ny[i];
  cx /= nn;
  cy /= nn;
  const auto origin = file.read_doubles(*get("log/boidloop/origin"));
  EXPECT_EQ(origin, (std::vector<double>{cx, cy}));

  const auto box = file.read_doubles(*get("configuration/box"));
  ASSERT_EQ(box.size(), 6u);
  EXPECT_EQ(get("configuration/box")->type, GsdType::float32);
  EXPECT_EQ(box[0], box[1]);
  EXPECT_EQ((std::vector<double>(box.begin() + 2, box.end())), (std::vector<double>{1, 0, 0, 0}));

  const auto pos = file.read_doubles(*get("particles/position"));
  const auto vel = file.read_doubles(*get("particles/velocity"));
  const auto ori = file.read_doubles(*get("particles/orientation"));
  ASSERT_EQ(pos.size(), 3 * n);
  ASSERT_EQ(ori.size(), 4 * n);
  for (std::size_t i = 0; i < n; ++i) {
    const double x = i < nb ? s.x[i] : s.nx[i - nb], y = i < nb ? s.y[i] : s.ny[i - nb];
    const double vx = i < nb ? s.vx[i] : s.ux[i - nb], vy = i < nb ? s.vy[i] : s.uy[i - nb];
    EXPECT_NEAR(pos[3 * i] + cx, x, 1e-6);
    EXPECT_NEAR(pos[3 * i + 1] + cy, y, 1e-6);
    EXPECT_EQ(pos[3 * i + 2], 0.0);
    EXPECT_LT(std::abs(pos[3 * i]), box[0] / 2);
    EXPECT_LT(std::abs(pos[3 * i + 1]), box[1] / 2);
    EXPECT_EQ(static_cast<float>(vel[3 * i]), static_cast<float>(vx));
    EXPECT_EQ(static_cast<float>(vel[3 * i + 1]), static_cast<float>(vy));
    EXPECT_EQ(vel[3 * i + 2], 0.0);
    if (i < nb) {
      // The quaternion turns the x axis onto the heading: angle 2 atan2(qz, qw).
      const double heading = 2 * std::atan2(ori[4 * i + 3], ori[4 * i]);
      EXPECT_NEAR(std::remainder(heading - std::atan2(vy, vx), 2 * std::numbers::pi), 0, 1e-6);
      EXPECT_NEAR(ori[4 * i] * ori[4 * i] + ori[4 * i + 3] * ori[4 * i + 3], 1, 1e-6);
    } else {
      EXPECT_EQ((std::vector<double>(ori.begin() + 4 * i, ori.begin() + 4 * i + 4)),
                (std::vector<double>{1, 0, 0, 0}));
    }
  }
  EXPECT_EQ(file.read_integers(*get("bonds/N")), std::vector<std::int64_t>{23});
  EXPECT_EQ(file.read_strings(*get("bonds/types")), std::vector<std::string>{"spring"});
  const auto group = file.read_integers(*get("bonds/group"));
  ASSERT_EQ(group.size(), 2 * nn);
  for (std::size_t i = 0; i < nn; ++i) {
    EXPECT_EQ(group[2 * i], static_cast<std::int64_t>(nb + i));
    EXPECT_EQ(group[2 * i + 1], static_cast<std::int64_t>(nb + (i + 1) % nn));
  }
  EXPECT_EQ(file.read_integers(*get("bonds/typeid")), std::vector<std::int64_t>(nn, 0));
  // The exact doubles, as per-particle quantities: (x, y) and (vx, vy) of each particle.
  const auto exact_pos = file.read_doubles(*get("log/particles/position_double"));
  const auto exact_vel = file.read_doubles(*get("log/particles/velocity_double"));
  EXPECT_EQ(get("log/particles/position_double")->type, GsdType::float64);
  EXPECT_EQ(get("log/particles/position_double")->n, n);
  EXPECT_EQ(get("log/particles/position_double")->m, 2u);
  ASSERT_EQ(exact_pos.size(), 2 * n);
  ASSERT_EQ(exact_vel.size(), 2 * n);
  for (std::size_t i = 0; i < n; ++i) {
    EXPECT_EQ(exact_pos[2 * i], i < nb ? s.x[i] : s.nx[i - nb]);
    EXPECT_EQ(exact_pos[2 * i + 1], i < nb ? s.y[i] : s.ny[i - nb]);
    EXPECT_EQ(exact_vel[2 * i], i < nb ? s.vx[i] : s.ux[i - nb]);
    EXPECT_EQ(exact_vel[2 * i + 1], i < nb ? s.vy[i] : s.uy[i - nb]);
  }
  EXPECT_EQ(file.find(f, "log/boidloop/position_double"), nullptr);  // one copy only
  // Without masses given, the schema's default.
  EXPECT_EQ(file.read_doubles(*get("particles/mass")), std::vector<double>(n, 1.0));
  EXPECT_EQ(get("particles/mass")->type, GsdType::float32);
  EXPECT_EQ(file.read_doubles(*get("log/energy")), std::vector<double>{1.5 * 2 + 0.1});
}

// particles/mass: every particle had mass 1 in OVITO, the schema's default; the model's boids
// weigh 1/N_boids and its nodes mass_ratio/N_nodes each (Table I: 0.0025 and 0.0667).
TEST_F(Gsd, WritesTheModelsMasses) {
  Params p;  // Table I: 400 boids, 150 nodes, mass ratio 10
  const GsdWriterOptions table1 = gsd_writer_options(derive(p));
  EXPECT_EQ(table1.boid_mass, 1.0 / 400);
  EXPECT_EQ(table1.node_mass, 10.0 / 150);
  EXPECT_TRUE(table1.node_masses.empty());
  {
    GsdWriterOptions o;
    o.boid_mass = 0.0025;
    o.node_mass = 10.0 / 23;
    GsdWriter w(path("uniform.gsd"), false, o);
    w.write_frame(make_state(0), 0);
    o.node_masses.assign(23, 0.0);
    for (int i = 0; i < 23; ++i) o.node_masses[i] = 0.01 * (i + 1);
    GsdWriter v(path("profiled.gsd"), false, o);
    v.write_frame(make_state(0), 0);
  }
  const auto masses = [&](const std::string& name) {
    const GsdFileReader f(path(name));
    return f.read_doubles(*f.find(0, "particles/mass"));
  };
  const auto uniform = masses("uniform.gsd");
  ASSERT_EQ(uniform.size(), 60u);
  for (std::size_t i = 0; i < 60; ++i)
    EXPECT_EQ(uniform[i], static_cast<float>(i < 37 ? 0.0025 : 10.0 / 23)) << i;
  const auto profiled = masses("profiled.gsd");
  ASSERT_EQ(profiled.size(), 60u);
  for (std::size_t i = 37; i < 60; ++i)
    EXPECT_EQ(profiled[i], static_cast<float>(0.01 * static_cast<double>(i - 36))) << i;
}

// Files written when the exact doubles were log/boidloop/position_double and velocity_double
// still read back to the bit.
TEST_F(Gsd, ReadsTheExactDoublesOfOlderFiles) {
  const State s = make_state(4, 3, 2);
  const auto f64 = [](const std::vector<double>& a, const std::vector<double>& b,
                      const std::vector<double>& c, const std::vector<double>& d) {
    std::string bytes;
    const auto put = [&](double v) {
      const auto u = std::bit_cast<std::uint64_t>(v);
      for (int i = 0; i < 8; ++i) bytes.push_back(static_cast<char>(u >> (8 * i)));
    };
    for (std::size_t i = 0; i < a.size(); ++i) put(a[i]), put(b[i]);
    for (std::size_t i = 0; i < c.size(); ++i) put(c[i]), put(d[i]);
    return bytes;
  };
  const auto p = path("old.gsd");
  {
    GsdFileWriter w(p, false, "boidloop", "hoomd", gsd_version(1, 4));
    w.write_chunk("configuration/step", GsdType::uint64, 1, 1,
                  std::string("\x28\0\0\0\0\0\0\0", 8));
    w.write_chunk("configuration/dimensions", GsdType::uint8, 1, 1, "\2");
    w.write_chunk("particles/N", GsdType::uint32, 1, 1, std::string("\5\0\0\0", 4));
    w.write_chunk("particles/types", GsdType::int8, 2, 5, std::string("boid\0node\0", 10));
    w.write_chunk("particles/typeid", GsdType::uint32, 5, 1,
                  std::string("\0\0\0\0\0\0\0\0\0\0\0\0\1\0\0\0\1\0\0\0", 20));
    w.write_chunk("log/boidloop/position_double", GsdType::float64, 5, 2,
                  f64(s.x, s.y, s.nx, s.ny));
    w.write_chunk("log/boidloop/velocity_double", GsdType::float64, 5, 2,
                  f64(s.vx, s.vy, s.ux, s.uy));
    w.end_frame();
  }
  const GsdFrame got = GsdReader(p).read_frame(0);
  EXPECT_TRUE(got.exact);
  EXPECT_EQ(got.state, s);
  EXPECT_TRUE(got.log.empty());
}

TEST_F(Gsd, BoxHoldsEveryParticleAndMinBox) {
  {
    GsdWriter w(path("far.gsd"), false, GsdWriterOptions{.min_box = 10.0});
    State s = make_state(0);
    s.x[0] = 1e3;  // an escaped boid
    w.write_frame(s, 0);
    w.write_frame(make_state(1), 0);
  }
  const GsdReader r(path("far.gsd"));
  const GsdFrame a = r.read_frame(0), b = r.read_frame(1);
  const double cx = r.file().read_doubles(*r.file().find(0, "log/boidloop/origin"))[0];
  EXPECT_GT(a.box, 2 * (1e3 - cx));
  EXPECT_LT(a.box, 2 * 1.1 * 1.25 * (1e3 - cx) + 1);
  EXPECT_EQ(b.box, 10.0);
}

TEST_F(Gsd, FramesCountFromTheEndAndOutOfRangeFails) {
  const GsdReader r(make("t.gsd", 5));
  EXPECT_EQ(r.resolve_frame(-1), 4);
  EXPECT_EQ(r.resolve_frame(-5), 0);
  EXPECT_EQ(r.read_state(-2), make_state(3));
  const std::string e5 = error_of(path("t.gsd"), 5);
  EXPECT_TRUE(Contains(e5, path("t.gsd")));
  EXPECT_TRUE(Contains(e5, "frame 5 is out of range: the file has 5 frames (0 to 4, or -5 to -1)"));
  EXPECT_TRUE(Contains(error_of(path("t.gsd"), -6), "frame -6 is out of range"));
}

TEST_F(Gsd, CutFilesKeepTheirCompleteFrames) {
  const std::string full = slurp(make("t.gsd", 10));
  const auto p = path("cut.gsd");
  int readable = 0;
  for (int k = 1; k < 40; ++k) {
    const std::size_t size = full.size() * k / 40 + (k % 3);
    spit(p, std::string_view(full).substr(0, size));
    try {
      const GsdReader r(p);
      ++readable;
      EXPECT_LT(r.n_frames(), 10);
      EXPECT_EQ(r.n_frames() + r.incomplete_frames(), 10);
      for (std::int64_t f = 0; f < r.n_frames(); ++f) expect_frame(r, f);
      if (r.n_frames() == 0) {
        EXPECT_TRUE(Contains(error_of(p), "cut short"));
      }
    } catch (const FormatError& e) {
      EXPECT_TRUE(Contains(e.what(), p));
      EXPECT_TRUE(Contains(e.what(), "truncated")) << e.what();
    }
  }
  EXPECT_GT(readable, 5);
}

TEST_F(Gsd, CorruptBytesNeverCrash) {
  const std::string full = slurp(make("t.gsd", 2));
  const auto p = path("bad.gsd");
  std::mt19937 rng(11);
  for (int k = 0; k < 3000; ++k) {
    std::string bytes = full;
    for (int j = 0; j < 1 + k % 3; ++j)
      bytes[rng() % bytes.size()] ^= static_cast<char>(1 + rng() % 255);
    spit(p, bytes);
    try {
      const GsdReader r(p);
      for (std::int64_t f = 0; f < r.n_frames(); ++f) r.read_frame(f);
    } catch (const FormatError&) {
    }
  }
}

TEST_F(Gsd, WrongKindsOfFile) {
  const auto p = path("x.gsd");
  spit(p, std::string("\x89PNG\r\n\x1a\n", 8) + std::string(500, '\1'));
  EXPECT_TRUE(Contains(error_of(p), "not a GSD file"));
  EXPECT_TRUE(Contains(error_of(p), "PNG image"));
  spit(p, "kind,x,y,vx,vy\nboid,0,0,1,0\n");
  EXPECT_TRUE(Contains(error_of(p), "text starting 'kind,x,y,vx,vy'"));
  Params params;
  write_checkpoint(p, params, make_state(0));
  EXPECT_TRUE(Contains(error_of(p), "boidloop checkpoint"));
  {
    GsdFileWriter w(p, false, "app", "other", 0);
    w.write_chunk("x", GsdType::uint8, 1, 1, "x");
    w.end_frame();
  }
  EXPECT_TRUE(Contains(error_of(p), "schema 'other', not 'hoomd'"));
}

TEST_F(Gsd, AppendsFrames) {
  make("t.gsd", 3);
  {
    GsdWriter w(path("t.gsd"), true);
    EXPECT_EQ(w.n_frames(), 3);
    for (std::int64_t f = 3; f < 8; ++f) w.write_frame(make_state(f), time_of(f), make_log(f));
    w.flush();
    EXPECT_EQ(w.n_frames(), 8);
  }
  const GsdReader r(path("t.gsd"));
  ASSERT_EQ(r.n_frames(), 8);
  for (std::int64_t f = 0; f < 8; ++f) expect_frame(r, f);
}

TEST_F(Gsd, FrameZeroFixesTheLogNames) {
  {
    GsdWriter w(path("t.gsd"));
    w.write_frame(make_state(0), 0, {{"a", 1}, {"b", 2}});
    w.write_frame(make_state(1), 0, {});
    w.write_frame(make_state(2), 0, {{"b", 4}, {"a", 3}});
    EXPECT_THROW(w.write_frame(make_state(3), 0, {{"c", 5}}), std::invalid_argument);
    EXPECT_EQ(w.n_frames(), 3);
  }
  {
    GsdWriter w(path("t.gsd"), true);
    w.write_frame(make_state(3), 0, {{"b", 6}});
    EXPECT_THROW(w.write_frame(make_state(4), 0, {{"c", 5}}), std::invalid_argument);
  }
  const GsdReader r(path("t.gsd"));
  ASSERT_EQ(r.n_frames(), 4);
  EXPECT_EQ(r.read_frame(0).log, (GsdLog{{"a", 1}, {"b", 2}}));
  const GsdLog one = r.read_frame(1).log;
  ASSERT_EQ(one.size(), 2u);
  EXPECT_TRUE(std::isnan(one[0].second) && std::isnan(one[1].second));
  EXPECT_EQ(r.read_frame(2).log, (GsdLog{{"a", 3}, {"b", 4}}));  // name-list order
  EXPECT_TRUE(std::isnan(r.read_frame(3).log[0].second));
  EXPECT_EQ(r.read_frame(3).log[1], (std::pair<std::string, double>{"b", 6}));
}

TEST_F(Gsd, StatesWithoutBoidsOrNodes) {
  const std::vector<std::pair<int, int>> sizes{{0, 7}, {5, 0}, {0, 0}, {3, 1}, {2, 2}};
  {
    GsdWriter w(path("t.gsd"));
    for (const auto& [nb, nn] : sizes) w.write_frame(make_state(nb + nn, nb, nn), 1.0);
  }
  const GsdReader r(path("t.gsd"));
  ASSERT_EQ(r.n_frames(), static_cast<std::int64_t>(sizes.size()));
  for (std::size_t k = 0; k < sizes.size(); ++k) {
    const auto [nb, nn] = sizes[k];
    const GsdFrame got = r.read_frame(static_cast<std::int64_t>(k));
    EXPECT_EQ(got.state, make_state(nb + nn, nb, nn)) << nb << " " << nn;
    EXPECT_TRUE(got.exact);
  }
  EXPECT_EQ(r.file().read_integers(*r.file().find(3, "bonds/N")), std::vector<std::int64_t>{0});
  EXPECT_EQ(r.file().read_integers(*r.file().find(4, "bonds/group")),
            (std::vector<std::int64_t>{2, 3, 3, 2}));
}

TEST_F(Gsd, RejectsBadLogNamesAndStates) {
  GsdWriter w(path("t.gsd"));
  const State s = make_state(0);
  EXPECT_THROW(w.write_frame(s, 0, {{"", 1}}), std::invalid_argument);
  EXPECT_THROW(w.write_frame(s, 0, {{"boidloop/time", 1}}), std::invalid_argument);
  EXPECT_THROW(w.write_frame(s, 0, {{"particles/mass", 1}}), std::invalid_argument);
  EXPECT_THROW(w.write_frame(s, 0, {{"a", 1}, {"a", 2}}), std::invalid_argument);
  State bad = s;
  bad.vx.pop_back();
  EXPECT_THROW(w.write_frame(bad, 0), std::invalid_argument);
  bad = s;
  bad.step = -1;
  EXPECT_THROW(w.write_frame(bad, 0), std::invalid_argument);
  EXPECT_EQ(w.n_frames(), 0);
  w.write_frame(s, 0);
  EXPECT_EQ(w.n_frames(), 1);
}

// A HOOMD file from elsewhere: float chunks only, the types in frame 0 only.
TEST_F(Gsd, ReadsFloatOnlyFilesAndFrameZeroDefaults) {
  const auto p = path("h.gsd");
  const auto f32 = [](std::initializer_list<float> v) {
    std::string b;
    for (const float x : v) {
      const auto u = std::bit_cast<std::uint32_t>(x);
      for (int i = 0; i < 4; ++i) b.push_back(static_cast<char>(u >> (8 * i)));
    }
    return b;
  };
  const auto u32 = [](std::initializer_list<std::uint32_t> v) {
    std::string b;
    for (const auto x : v)
      for (int i = 0; i < 4; ++i) b.push_back(static_cast<char>(x >> (8 * i)));
    return b;
  };
  {
    GsdFileWriter w(p, false, "other", "hoomd", gsd_version(1, 4));
    w.write_chunk("configuration/dimensions", GsdType::uint8, 1, 1, "\2");
    w.write_chunk("particles/N", GsdType::uint32, 1, 1, u32({2}));
    w.write_chunk("particles/types", GsdType::int8, 2, 5, std::string("boid\0node\0", 10));
    w.write_chunk("particles/typeid", GsdType::uint32, 2, 1, u32({0, 1}));
    w.write_chunk("particles/position", GsdType::float32, 2, 3, f32({0.5f, 0.25f, 0, -1, 2, 0}));
    w.end_frame();
    w.write_chunk("particles/position", GsdType::float32, 2, 3, f32({1, 1, 0, 2, 2, 0}));
    w.write_chunk("particles/velocity", GsdType::float32, 2, 3, f32({3, 4, 0, 5, 6, 0}));
    w.write_chunk("log/boidloop/origin", GsdType::float64, 1, 2,
                  std::string(8, '\0') + std::string("\0\0\0\0\0\0\xf0\x3f", 8));  // (0, 1)
    w.write_chunk("log/kinetic", GsdType::float32, 1, 1, f32({0.5f}));
    w.end_frame();
  }
  const GsdReader r(p);
  const GsdFrame a = r.read_frame(0);
  EXPECT_FALSE(a.exact);
  EXPECT_TRUE(std::isnan(a.time));
  EXPECT_EQ(a.state.x, std::vector<double>{0.5});
  EXPECT_EQ(a.state.ny, std::vector<double>{2});
  EXPECT_EQ(a.state.vx, std::vector<double>{0});
  const GsdFrame b = r.read_frame(1);
  EXPECT_EQ(b.state.x, std::vector<double>{1});
  EXPECT_EQ(b.state.y, std::vector<double>{2});
  EXPECT_EQ(b.state.nx, std::vector<double>{2});
  EXPECT_EQ(b.state.uy, std::vector<double>{6});
  EXPECT_EQ(b.log, (GsdLog{{"kinetic", 0.5}}));
}

TEST_F(Gsd, RejectsFramesItCannotMakeAStateOf) {
  const auto p = path("h.gsd");
  const auto write = [&](std::string_view dims, std::string_view types, std::string_view ids) {
    GsdFileWriter w(p, false, "other", "hoomd", 0);
    if (!dims.empty()) w.write_chunk("configuration/dimensions", GsdType::uint8, 1, 1, dims);
    w.write_chunk("particles/N", GsdType::uint32, 1, 1, std::string("\2\0\0\0", 4));
    if (!types.empty()) w.write_chunk("particles/types", GsdType::int8, 2, 5, types);
    w.write_chunk("particles/typeid", GsdType::uint32, 2, 1, ids);
    w.end_frame();
  };
  const std::string bn("boid\0node\0", 10), ids01("\0\0\0\0\1\0\0\0", 8);
  write("\3", bn, ids01);
  EXPECT_TRUE(Contains(error_of(p), "3-dimensional"));
  write("", bn, ids01);
  EXPECT_TRUE(Contains(error_of(p), "no configuration/dimensions"));
  write("\2", "", ids01);
  EXPECT_TRUE(Contains(error_of(p), "no particles/types"));
  write("\2", bn, std::string("\1\0\0\0\0\0\0\0", 8));
  EXPECT_TRUE(Contains(error_of(p), "boid after a node"));
  write("\2", std::string("A\0\0\0\0B\0\0\0\0", 10), ids01);
  EXPECT_TRUE(Contains(error_of(p), "type 'A', neither 'boid' nor 'node'"));
  write("\2", bn, std::string("\0\0\0\0\7\0\0\0", 8));
  EXPECT_TRUE(Contains(error_of(p), "type id 7"));
}

TEST(GsdFrameSpec, Splits) {
  using R = std::pair<std::string, std::int64_t>;
  EXPECT_EQ(split_frame_spec("traj.gsd:12"), (R{"traj.gsd", 12}));
  EXPECT_EQ(split_frame_spec("traj.gsd:-2"), (R{"traj.gsd", -2}));
  EXPECT_EQ(split_frame_spec("traj.gsd:0"), (R{"traj.gsd", 0}));
  EXPECT_EQ(split_frame_spec("traj.gsd"), (R{"traj.gsd", -1}));
  EXPECT_EQ(split_frame_spec("a:b/traj.gsd"), (R{"a:b/traj.gsd", -1}));
  EXPECT_EQ(split_frame_spec("a:b/traj.gsd:3"), (R{"a:b/traj.gsd", 3}));
  EXPECT_EQ(split_frame_spec("notes.csv:x1"), (R{"notes.csv:x1", -1}));
  EXPECT_EQ(split_frame_spec("traj.gsd.csv:x1"), (R{"traj.gsd.csv:x1", -1}));
  EXPECT_THROW(split_frame_spec("traj.gsd:"), FormatError);
  EXPECT_THROW(split_frame_spec(":3"), FormatError);
  EXPECT_THROW(split_frame_spec("traj.gsd:99999999999999999999"), FormatError);
}

TEST_F(Gsd, ReadsAStateFromASpec) {
  make("t.gsd", 4);
  EXPECT_EQ(read_gsd_state(path("t.gsd") + ":1"), make_state(1));
  EXPECT_EQ(read_gsd_state(path("t.gsd")), make_state(3));
  EXPECT_THROW(read_gsd_state(path("t.gsd") + ":4"), FormatError);
  EXPECT_THROW(read_gsd_state(path("none.gsd")), FormatError);
}

// A writer killed (SIGKILL) at arbitrary moments leaves every frame whose write_frame returned.
// The child waits for a go-ahead before each frame; the parent kills it right after the last one,
// somewhere inside the next frame's writes.
TEST_F(Gsd, KilledWriterLeavesEveryReturnedFrame) {
  for (const int after : {1, 6, 13, 40}) {
    const auto p = path("k" + std::to_string(after) + ".gsd");
    int done[2], go[2];
    ASSERT_EQ(::pipe(done), 0);
    ASSERT_EQ(::pipe(go), 0);
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      ::close(done[0]);
      ::close(go[1]);
      GsdWriter w(p);
      char c = 0;
      for (std::int64_t f = 0; ::read(go[0], &c, 1) == 1; ++f) {
        w.write_frame(make_state(f), time_of(f), make_log(f));
        if (::write(done[1], &c, 1) != 1) break;
      }
      ::_exit(0);
    }
    ::close(done[1]);
    ::close(go[0]);
    int returned = 0;
    char c = 1;
    while (returned < after) {
      if (::write(go[1], &c, 1) != 1 || ::read(done[0], &c, 1) != 1) break;
      ++returned;
    }
    ASSERT_EQ(::write(go[1], &c, 1), 1);
    std::this_thread::sleep_for(std::chrono::microseconds(20 * after));
    ::kill(child, SIGKILL);
    int status = 0;
    ::waitpid(child, &status, 0);
    ::close(done[0]);
    ::close(go[1]);
    ASSERT_EQ(returned, after);
    const GsdReader r(p);
    EXPECT_GE(r.n_frames(), after);
    EXPECT_LE(r.n_frames(), after + 1);
    EXPECT_EQ(r.incomplete_frames(), 0);
    for (std::int64_t f = 0; f < r.n_frames(); ++f) expect_frame(r, f);
    GsdWriter more(p, true);  // and the file takes more frames
    const std::int64_t next = r.n_frames();
    more.write_frame(make_state(next), time_of(next), make_log(next));
    more.close();
    const GsdReader again(p);
    ASSERT_EQ(again.n_frames(), next + 1);
    for (std::int64_t f = 0; f < again.n_frames(); ++f) expect_frame(again, f);
  }
}

// "traj.gsd:abc" was taken for a file of that name (a CSV, for run --init): a path ending in .gsd
// before the ':' names a trajectory, and what follows must be a frame number.
TEST(GsdFrameSpec, AFrameThatIsNotANumberIsAnErrorNamingTheFileAndTheFrame) {
  for (const std::string spec : {"traj.gsd:abc", "traj.gsd:x1", "run/T.GSD:1.5", "traj.gsd:+3",
                                 "traj.gsd:-", "traj.gsd:3 "}) {
    try {
      split_frame_spec(spec);
      ADD_FAILURE() << spec << ": no error";
    } catch (const FormatError& e) {
      const std::string path = spec.substr(0, spec.rfind(':'));
      EXPECT_TRUE(Contains(e.what(), path + ": frame '" + spec.substr(spec.rfind(':') + 1) +
                                         "' is not a frame number"));
    }
  }
  try {
    split_frame_spec("traj.gsd:" + std::string(100000, 'x'));
    ADD_FAILURE() << "no error";
  } catch (const FormatError& e) {
    EXPECT_LT(std::string(e.what()).size(), 300u);
    EXPECT_TRUE(Contains(e.what(), "...' (100000 bytes)"));
  }
}

// Frames counted from the end of a cut file: "the last" is not the last one written.
TEST_F(Gsd, TheLastFrameOfACutFileIsRefused) {
  const std::string full = slurp(make("t.gsd", 4));
  int refused = 0;
  for (std::size_t size = full.size() / 2; size < full.size(); size += 97) {
    spit(path("cut.gsd"), std::string_view(full).substr(0, size));
    try {
      const GsdReader r(path("cut.gsd"));
      if (r.incomplete_frames() == 0) continue;
      ++refused;
      for (std::int64_t f = 0; f < r.n_frames(); ++f) expect_frame(r, f);
      const std::string e = error_of(path("cut.gsd"), -1);
      EXPECT_TRUE(Contains(e, path("cut.gsd") + ": the file is cut short: "));
      EXPECT_TRUE(Contains(e, "frame -1 counts from the lost end"));
      EXPECT_THROW(r.check_complete(), FormatError);
    } catch (const FormatError& e) {
      EXPECT_TRUE(Contains(e.what(), "truncated")) << e.what();
    }
  }
  EXPECT_GT(refused, 3);
  EXPECT_NO_THROW(GsdReader(path("t.gsd")).check_complete());
}

// A FIFO, a device or a directory is refused at once, without waiting on it or reading it.
TEST_F(Gsd, ReadsOnlyARegularFileWithinItsLimit) {
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_TRUE(
      Contains(error_of("/dev/zero"), "/dev/zero: it is a character device, not a GSD file"));
  EXPECT_TRUE(Contains(error_of("/dev/null"), "/dev/null: it is a character device"));
  ASSERT_EQ(::mkfifo(path("fifo.gsd").c_str(), 0600), 0);
  EXPECT_TRUE(Contains(error_of(path("fifo.gsd")), "it is a FIFO (named pipe), not a GSD file"));
  EXPECT_TRUE(Contains(error_of(dir_.string()), "it is a directory, not a GSD file"));
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(5));

  make("big.gsd", 1);
  fs::resize_file(path("big.gsd"), kGsdLimit + 1);  // sparse: no disk
  EXPECT_TRUE(Contains(error_of(path("big.gsd")),
                       "big.gsd: 1099511627777 bytes (1.0 TiB), more than the 1 TiB a GSD file "
                       "may have"));
}

// A header may announce an index and a name list as large as the file: they are read piece by
// piece up to their end markers (a 256 GiB index was one allocation of 256 GiB).
TEST_F(Gsd, AnIndexAsLargeAsTheFileIsReadUpToItsEnd) {
  std::string bytes = slurp(make("t.gsd", 1));
  const auto field = [&](std::size_t at) {
    std::uint64_t v = 0;
    for (int i = 7; i >= 0; --i) v = v << 8 | static_cast<unsigned char>(bytes[at + i]);
    return v;
  };
  const auto set = [&](std::size_t at, std::uint64_t v) {
    for (int i = 0; i < 8; ++i) bytes[at + i] = static_cast<char>(v >> (8 * i));
  };
  const std::uint64_t size = std::uint64_t{256} << 30;
  set(16, (size - field(8)) / 32);   // index entries up to the end of the file
  set(32, (size - field(24)) / 64);  // name segments likewise
  spit(path("wide.gsd"), bytes);
  std::error_code ec;
  fs::resize_file(path("wide.gsd"), size, ec);
  if (ec) GTEST_SKIP() << "no sparse file of 256 GiB here: " << ec.message();
  const auto t0 = std::chrono::steady_clock::now();
  const GsdReader r(path("wide.gsd"));
  EXPECT_EQ(r.n_frames(), 1);
  expect_frame(r, 0);
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(5));
}

// A frame's particle count and its tables are bounded before their chunks are read, and a
// position or velocity that is not finite is refused (a run writes no such frame).
TEST_F(Gsd, ImplausibleFramesAreRefused) {
  const auto one_frame = [&](const std::string& name, auto&& chunks) {
    GsdFileWriter w(path(name), false, "app", "hoomd", kGsdSchemaVersion);
    chunks(w);
    w.end_frame();
    return path(name);
  };
  const auto u32 = [](std::uint32_t v) {
    std::string b(4, '\0');
    for (int i = 0; i < 4; ++i) b[i] = static_cast<char>(v >> (8 * i));
    return b;
  };
  const std::string many = one_frame("many.gsd", [&](GsdFileWriter& w) {
    w.write_chunk("configuration/dimensions", GsdType::uint8, 1, 1, std::string(1, '\2'));
    w.write_chunk("particles/N", GsdType::uint32, 1, 1, u32(20'000'001));
  });
  EXPECT_TRUE(Contains(error_of(many), "implausible particle count 20000001 (at most 20000000)"));

  const std::string types = one_frame("types.gsd", [&](GsdFileWriter& w) {
    w.write_chunk("configuration/dimensions", GsdType::uint8, 1, 1, std::string(1, '\2'));
    w.write_chunk("particles/N", GsdType::uint32, 1, 1, u32(1));
    w.write_chunk("particles/types", GsdType::int8, 1000, 100, std::string(100000, 'b'));
  });
  EXPECT_TRUE(Contains(error_of(types), "a table of 1000 names of 100 bytes"));

  const std::string long_type = one_frame("long_type.gsd", [&](GsdFileWriter& w) {
    w.write_chunk("configuration/dimensions", GsdType::uint8, 1, 1, std::string(1, '\2'));
    w.write_chunk("particles/N", GsdType::uint32, 1, 1, u32(1));
    w.write_chunk("particles/types", GsdType::int8, 1, 20000, std::string(20000, 'q'));
  });
  const std::string e = error_of(long_type);
  EXPECT_TRUE(Contains(e, "has type 'qqqq"));
  EXPECT_TRUE(Contains(e, "...' (20000 bytes)"));
  EXPECT_LT(e.size(), 400u);

  for (const double bad : {std::nan(""), HUGE_VAL}) {
    State s = make_state(0);
    s.ny[3] = bad;
    {
      GsdWriter w(path("nan.gsd"));
      w.write_frame(s, 0.0);
    }
    EXPECT_TRUE(Contains(error_of(path("nan.gsd"), 0), "frame 0: node 3 has a non-finite y"));
  }
}

}  // namespace
}  // namespace boidloop::io
