// Writes DIR/fixture.gsd, a trajectory, and DIR/fixture.json, the values it should hold, for
// test_gsd_read.py. Usage: gsd_fixture DIR
//
// Frames 0-19 (one writer) have 30 boids and 12 nodes, frames 20-24 (a second writer, appending)
// 9 boids and 5 nodes: nodes on a wobbly circle whose centre drifts, boids inside, step 10 f,
// time 0.005 * step. Every frame logs "energy" and "polar_order"; frames before 10 also log
// "extra", which later frames hold as NaN (null in the JSON). The JSON holds each frame's State
// as exact doubles and its log values.
//
// gsd_fixture --read FILE prints, as JSON, every frame of FILE as io::GsdReader reads it.

#include <cmath>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <random>
#include <string>

#include "io/gsd.hpp"

namespace {

using boidloop::State;
using boidloop::io::GsdLog;
using boidloop::io::GsdWriter;

State make_state(int f, int n_boids, int n_nodes) {
  std::mt19937_64 rng(static_cast<std::uint64_t>(f) + 100);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  State s;
  s.resize(n_boids, n_nodes);
  const double cx = -0.7 + 0.05 * f, cy = 0.4 - 0.02 * f;
  for (int i = 0; i < n_nodes; ++i) {
    const double a = 2 * std::numbers::pi * i / n_nodes;
    const double r = 1 + 0.1 * u(rng);
    s.nx[i] = cx + r * std::cos(a);
    s.ny[i] = cy + r * std::sin(a);
    s.ux[i] = 0.2 * u(rng);
    s.uy[i] = 0.2 * u(rng);
  }
  for (int i = 0; i < n_boids; ++i) {
    s.x[i] = cx + 0.7 * u(rng);
    s.y[i] = cy + 0.7 * u(rng);
    s.vx[i] = u(rng);
    s.vy[i] = u(rng);
  }
  s.step = 10 * f;
  return s;
}

GsdLog make_log(int f) {
  GsdLog log{{"energy", 0.25 * f - 1.0 / 3.0}, {"polar_order", std::cos(0.1 * f)}};
  if (f < 10) log.emplace_back("extra", 1e-300 * (f + 1));
  return log;
}

nlohmann::json state_json(const State& s) {
  return {{"step", s.step},
          {"n_boids", s.n_boids()},
          {"n_nodes", s.n_nodes()},
          {"x", s.x},
          {"y", s.y},
          {"vx", s.vx},
          {"vy", s.vy},
          {"nx", s.nx},
          {"ny", s.ny},
          {"ux", s.ux},
          {"uy", s.uy}};
}

int read(const std::string& path) {
  const boidloop::io::GsdReader r(path);
  nlohmann::json frames = nlohmann::json::array();
  for (std::int64_t f = 0; f < r.n_frames(); ++f) {
    const boidloop::io::GsdFrame frame = r.read_frame(f);
    nlohmann::json j = state_json(frame.state);
    j["time"] = frame.time;  // NaN prints as null
    j["exact"] = frame.exact;
    j["log"] = nlohmann::json::object();
    for (const auto& [name, value] : frame.log) j["log"][name] = value;
    frames.push_back(j);
  }
  std::cout << nlohmann::json{{"frames", frames}}.dump() << '\n';
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 3 && std::string(argv[1]) == "--read") {
    try {
      return read(argv[2]);
    } catch (const std::exception& e) {
      std::cerr << "gsd_fixture: " << e.what() << '\n';
      return 1;
    }
  }
  if (argc != 2) {
    std::cerr << "usage: gsd_fixture DIR | gsd_fixture --read FILE\n";
    return 2;
  }
  try {
    const std::filesystem::path dir = argv[1];
    std::filesystem::create_directories(dir);
    const std::string gsd = (dir / "fixture.gsd").string();
    nlohmann::json frames = nlohmann::json::array();
    const auto write = [&](GsdWriter& w, int f, int nb, int nn) {
      const State s = make_state(f, nb, nn);
      const double t = 0.005 * static_cast<double>(s.step);
      const GsdLog log = make_log(f);
      w.write_frame(s, t, log);
      nlohmann::json j = state_json(s);
      j["time"] = t;
      j["log"] = {{"energy", nullptr}, {"polar_order", nullptr}, {"extra", nullptr}};
      for (const auto& [name, value] : log) j["log"][name] = value;
      frames.push_back(j);
    };
    {
      GsdWriter w(gsd);
      for (int f = 0; f < 20; ++f) write(w, f, 30, 12);
    }
    {
      GsdWriter w(gsd, true);
      for (int f = 20; f < 25; ++f) write(w, f, 9, 5);
    }
    std::ofstream(dir / "fixture.json") << nlohmann::json{{"frames", frames}}.dump(1) << '\n';
    std::cout << "wrote " << gsd << " (" << frames.size() << " frames)\n";
  } catch (const std::exception& e) {
    std::cerr << "gsd_fixture: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
