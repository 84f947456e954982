#include "io/checkpoint.hpp"

#include <array>
#include <bit>
#include <cerrno>
#include <climits>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <system_error>
#include <vector>

#include "core/params_toml.hpp"
#include "io/atomic_file.hpp"
#include "io/config.hpp"
#include "io/gsd_file.hpp"
#include "io/input_limits.hpp"
#include "io/text_file.hpp"

namespace boidloop::io {

namespace {

constexpr std::size_t kHeaderSize = 32;

void put_u32(std::string& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i)
    out.push_back(static_cast<char>(static_cast<unsigned char>(v >> (8 * i))));
}

void put_u64(std::string& out, std::uint64_t v) {
  for (int i = 0; i < 8; ++i)
    out.push_back(static_cast<char>(static_cast<unsigned char>(v >> (8 * i))));
}

std::uint32_t get_u32(const char* p) {
  std::uint32_t v = 0;
  for (int i = 0; i < 4; ++i) v |= std::uint32_t{static_cast<unsigned char>(p[i])} << (8 * i);
  return v;
}

std::uint64_t get_u64(const char* p) {
  std::uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v |= std::uint64_t{static_cast<unsigned char>(p[i])} << (8 * i);
  return v;
}

std::string hex64(std::uint64_t v) {
  static constexpr char kDigits[] = "0123456789abcdef";
  std::string out = "0x";
  for (int shift = 60; shift >= 0; shift -= 4) out += kDigits[(v >> shift) & 15];
  return out;
}

// Reads the payload field by field; every read checks the bytes are there.
class Cursor {
 public:
  Cursor(std::string_view bytes, const std::string& source) : bytes_(bytes), source_(source) {}

  std::size_t left() const { return bytes_.size() - pos_; }

  std::uint64_t u64(const char* what) {
    need(8, what);
    const std::uint64_t v = get_u64(bytes_.data() + pos_);
    pos_ += 8;
    return v;
  }

  std::string_view take(std::size_t n, const char* what) {
    need(n, what);
    const std::string_view v = bytes_.substr(pos_, n);
    pos_ += n;
    return v;
  }

  double f64(const char* what) { return std::bit_cast<double>(u64(what)); }

  void doubles(std::vector<double>& out, std::size_t n, const char* what = "state arrays") {
    need(8 * n, what);
    out.resize(n);
    for (std::size_t i = 0; i < n; ++i)
      out[i] = std::bit_cast<double>(get_u64(bytes_.data() + pos_ + 8 * i));
    pos_ += 8 * n;
  }

 private:
  void need(std::size_t n, const char* what) const {
    if (left() < n)
      throw FormatError(source_ + ": corrupt checkpoint: the payload ends inside the " + what);
  }

  std::string_view bytes_;
  const std::string& source_;
  std::size_t pos_ = 0;
};

// A checkpoint's step is below this: runs take at most 10^12 steps (core/params.cpp), and a step
// read as an int64 stays far from overflow.
constexpr std::uint64_t kMaxCheckpointStep = std::uint64_t{1} << 62;

// A checkpoint holds the state of a run that had not failed: every value finite.
// The Observables in declaration order: the reals, then the two integers.
constexpr int kObservableReals = 12;

std::array<double*, kObservableReals> reals_of(Observables& o) {
  return {&o.mean_speed,       &o.polarization,    &o.boid_tangential,
          &o.node_tangential,  &o.perimeter,       &o.area,
          &o.angular_momentum, &o.dispersion,      &o.area_ratio,
          &o.perimeter_ratio,  &o.border_fraction, &o.max_spring_strain};
}

// Version 3 adds, at the end of each sample, the loop's motion and whether it crossed itself.
constexpr int kSwimmerReals = 3;

std::array<double*, kSwimmerReals> swimmer_reals_of(Observables& o) {
  return {&o.centroid_vx, &o.centroid_vy, &o.node_spin};
}

void put_samples(std::string& payload, std::span<const ClassifySample> samples) {
  const std::size_t n_modes = samples.empty() ? 0 : samples.front().modes.amplitude.size();
  put_u64(payload, samples.size());
  put_u64(payload, n_modes);
  const auto put_f64 = [&](double d) { put_u64(payload, std::bit_cast<std::uint64_t>(d)); };
  for (const ClassifySample& c : samples) {
    if (c.modes.amplitude.size() != n_modes || c.modes.phase.size() != n_modes)
      throw std::invalid_argument("checkpoint: the samples have different numbers of modes");
    put_u64(payload, static_cast<std::uint64_t>(c.step));
    put_f64(c.t);
    Observables o = c.obs;
    for (const double* v : reals_of(o)) put_f64(*v);
    put_u64(payload, static_cast<std::uint64_t>(static_cast<std::int64_t>(o.escaped)));
    put_u64(payload, static_cast<std::uint64_t>(static_cast<std::int64_t>(o.rotation)));
    put_f64(c.modes.cx);
    put_f64(c.modes.cy);
    for (const double a : c.modes.amplitude) put_f64(a);
    for (const double ph : c.modes.phase) put_f64(ph);
    for (const double* v : swimmer_reals_of(o)) put_f64(*v);
    put_u64(payload, static_cast<std::uint64_t>(static_cast<std::int64_t>(o.loop_crossed)));
  }
}

std::size_t sample_bytes(std::uint64_t n_modes, std::uint32_t version) {
  const std::size_t swimmer = version >= 3 ? kSwimmerReals + 1 : 0;
  return 8 * (2 + kObservableReals + 2 + 2 + 2 * static_cast<std::size_t>(n_modes) + swimmer);
}

// An int that was written from one: anything else is corruption.
int small_int(std::uint64_t bits, const std::string& source) {
  const auto v = static_cast<std::int64_t>(bits);
  if (v < INT_MIN || v > INT_MAX)
    throw FormatError(source + ": corrupt checkpoint: a sample's count " + std::to_string(v) +
                      " is out of range");
  return static_cast<int>(v);
}

std::vector<ClassifySample> read_samples(Cursor& in, const std::string& source,
                                         std::uint32_t version) {
  const std::uint64_t n = in.u64("sample count");
  const std::uint64_t n_modes = in.u64("mode count");
  const std::size_t size = n_modes > 100000 ? 1 : sample_bytes(n_modes, version);
  if (n_modes > 100000 || n > in.left() / size || in.left() != n * size)
    throw FormatError(source + ": corrupt checkpoint: " + std::to_string(n) + " samples of " +
                      std::to_string(n_modes) + " modes do not fill the " +
                      std::to_string(in.left()) + " bytes left");
  std::vector<ClassifySample> out(static_cast<std::size_t>(n));
  for (ClassifySample& c : out) {
    c.step = static_cast<std::int64_t>(in.u64("samples"));
    c.t = in.f64("samples");
    for (double* v : reals_of(c.obs)) *v = in.f64("samples");
    c.obs.escaped = small_int(in.u64("samples"), source);
    c.obs.rotation = small_int(in.u64("samples"), source);
    c.modes.cx = in.f64("samples");
    c.modes.cy = in.f64("samples");
    in.doubles(c.modes.amplitude, static_cast<std::size_t>(n_modes), "samples");
    in.doubles(c.modes.phase, static_cast<std::size_t>(n_modes), "samples");
    if (version < 3) continue;  // a version 2 sample has no motion of the loop: zeros
    for (double* v : swimmer_reals_of(c.obs)) *v = in.f64("samples");
    c.obs.loop_crossed = small_int(in.u64("samples"), source);
  }
  return out;
}

}  // namespace

std::uint64_t fnv1a64(std::string_view bytes) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ULL;
  }
  return h;
}

std::string checkpoint_bytes(const Params& p, const State& s,
                             std::span<const ClassifySample> samples) {
  const std::string toml = params_toml(p);
  std::string payload;
  payload.reserve(toml.size() + 32 + 8 * 4 * (s.x.size() + s.nx.size()));
  put_u64(payload, toml.size());
  payload += toml;
  put_u64(payload, static_cast<std::uint64_t>(s.step));
  put_u64(payload, s.x.size());
  put_u64(payload, s.nx.size());
  const auto put_array = [&](const std::vector<double>& v, std::size_t n, const char* name) {
    if (v.size() != n)
      throw std::invalid_argument(std::string("checkpoint: state array ") + name + " has " +
                                  std::to_string(v.size()) + " values, not " + std::to_string(n));
    for (const double d : v) put_u64(payload, std::bit_cast<std::uint64_t>(d));
  };
  put_array(s.x, s.x.size(), "x");
  put_array(s.y, s.x.size(), "y");
  put_array(s.vx, s.x.size(), "vx");
  put_array(s.vy, s.x.size(), "vy");
  put_array(s.nx, s.nx.size(), "nx");
  put_array(s.ny, s.nx.size(), "ny");
  put_array(s.ux, s.nx.size(), "ux");
  put_array(s.uy, s.nx.size(), "uy");
  put_samples(payload, samples);

  std::string out(kCheckpointMagic);
  put_u32(out, kCheckpointVersion);
  put_u32(out, 0);
  put_u64(out, payload.size());
  put_u64(out, fnv1a64(payload));
  out += payload;
  return out;
}

namespace {

// The checks of a checkpoint's first 32 bytes against `file_size`, the size of the whole file.
void check_header(std::string_view bytes, std::uint64_t file_size, const std::string& source) {
  const auto fail = [&](const std::string& what) { throw FormatError(source + ": " + what); };
  const std::string_view magic_part = bytes.substr(0, kCheckpointMagic.size());
  if (magic_part != kCheckpointMagic.substr(0, magic_part.size()) || bytes.empty())
    fail("not a boidloop checkpoint (" + describe_file_start(bytes.substr(0, 64)) + ")");
  if (bytes.size() < kHeaderSize)
    fail("truncated checkpoint: " + std::to_string(bytes.size()) +
         " bytes, fewer than the 32 of its header");
  const std::uint32_t version = get_u32(bytes.data() + 8);
  if (version < 1 || version > kCheckpointVersion)
    fail("checkpoint format version " + std::to_string(version) +
         " is not supported (this build reads versions 1 to " + std::to_string(kCheckpointVersion) +
         ")");
  const std::uint32_t reserved = get_u32(bytes.data() + 12);
  if (reserved != 0)
    fail("corrupt checkpoint: reserved header field is " + std::to_string(reserved) + ", not 0");
  const std::uint64_t payload_size = get_u64(bytes.data() + 16);
  const std::uint64_t have = file_size - kHeaderSize;
  if (payload_size > kCheckpointLimit - kHeaderSize)
    fail("corrupt checkpoint: the header announces " + describe_size(payload_size) +
         " of payload, more than the " + describe_size(kCheckpointLimit) +
         " a checkpoint may have");
  if (have < payload_size)
    fail("truncated checkpoint: the header announces " + std::to_string(payload_size) +
         " payload bytes, the file holds " + std::to_string(have));
  if (have > payload_size)
    fail("corrupt checkpoint: " + std::to_string(have - payload_size) +
         " unexpected bytes after the payload");
}

}  // namespace

Checkpoint parse_checkpoint(std::string_view bytes, const std::string& source) {
  const auto fail = [&](const std::string& what) { throw FormatError(source + ": " + what); };
  check_header(bytes, bytes.size(), source);
  const std::uint64_t stored_hash = get_u64(bytes.data() + 24);
  const std::uint32_t version = get_u32(bytes.data() + 8);
  const std::string_view payload = bytes.substr(kHeaderSize);
  const std::uint64_t hash = fnv1a64(payload);
  if (hash != stored_hash)
    fail("corrupt checkpoint: checksum mismatch (stored " + hex64(stored_hash) + ", computed " +
         hex64(hash) + ")");

  Cursor in(payload, source);
  const std::uint64_t toml_size = in.u64("parameter text length");
  if (toml_size > in.left()) fail("corrupt checkpoint: the parameter text runs past the end");
  const std::string_view toml = in.take(static_cast<std::size_t>(toml_size), "parameter text");
  Checkpoint c;
  try {
    c.params = parse_config(toml, source + " (parameters)");
  } catch (const ConfigError& e) {
    fail(std::string("the checkpoint's parameters cannot be used: ") + e.what());
  }
  const std::uint64_t step = in.u64("step");
  if (step >= kMaxCheckpointStep)
    fail("corrupt checkpoint: step " + std::to_string(step) + " is beyond 2^62");
  c.state.step = static_cast<std::int64_t>(step);
  const std::uint64_t n_boids = in.u64("boid count");
  const std::uint64_t n_nodes = in.u64("node count");
  const KeySpec& boids_key = *find_key("n_boids");
  const KeySpec& nodes_key = *find_key("n_nodes");
  const auto outside = [](std::uint64_t n, const KeySpec& key) {
    return static_cast<double>(n) < key.min || static_cast<double>(n) > key.max;
  };
  if (outside(n_boids, boids_key) || outside(n_nodes, nodes_key))
    fail("corrupt checkpoint: implausible particle counts " + std::to_string(n_boids) + " and " +
         std::to_string(n_nodes) + " (n_boids is " + describe_range(boids_key) + ", n_nodes " +
         describe_range(nodes_key) + ")");
  // Version 2 goes on with at least the two counts of its samples.
  const std::uint64_t expected = 8 * 4 * (n_boids + n_nodes);
  const std::uint64_t after = version == 1 ? 0 : 16;
  if (version == 1 ? in.left() != expected : in.left() < expected + after)
    fail("corrupt checkpoint: " + std::to_string(n_boids) + " boids and " +
         std::to_string(n_nodes) + " nodes need " + std::to_string(expected) +
         " bytes of state, the payload has " + std::to_string(in.left()));
  const auto nb = static_cast<std::size_t>(n_boids);
  const auto nn = static_cast<std::size_t>(n_nodes);
  for (auto* v : {&c.state.x, &c.state.y, &c.state.vx, &c.state.vy}) in.doubles(*v, nb);
  for (auto* v : {&c.state.nx, &c.state.ny, &c.state.ux, &c.state.uy}) in.doubles(*v, nn);
  if (n_boids != static_cast<std::uint64_t>(c.params.n_boids) ||
      n_nodes != static_cast<std::uint64_t>(c.params.n_nodes))
    fail("corrupt checkpoint: it holds " + std::to_string(n_boids) + " boids and " +
         std::to_string(n_nodes) + " nodes, but its parameters have n_boids = " +
         std::to_string(c.params.n_boids) + " and n_nodes = " + std::to_string(c.params.n_nodes));
  if (const auto bad = first_non_finite(c.state))
    throw FormatError(source + ": corrupt checkpoint: " + *bad);
  if (version >= 2) c.samples = read_samples(in, source, version);
  std::int64_t last = 0;
  for (std::size_t k = 0; k < c.samples.size(); ++k) {
    const std::int64_t at = c.samples[k].step;
    if (at < last || at > c.state.step)
      fail("corrupt checkpoint: sample " + std::to_string(k) + " is at step " + std::to_string(at) +
           ", " +
           (at > c.state.step ? "after the checkpoint's own step " + std::to_string(c.state.step)
            : k == 0          ? std::string("before step 0")
                     : "before the sample ahead of it (step " + std::to_string(last) + ")"));
    last = at;
  }
  return c;
}

void write_checkpoint(const std::string& path, const Params& p, const State& s,
                      std::span<const ClassifySample> samples) {
  write_file_atomic(path, checkpoint_bytes(p, s, samples));
}

Checkpoint read_checkpoint(const std::string& path) {
  const auto fail = [&](const std::string& what) { throw FormatError(path + ": " + what); };
  InputFile in(path, "checkpoint", kCheckpointLimit);  // never waits on a FIFO
  if (!in.error().empty()) fail((in.refused() ? "" : "cannot read: ") + in.error());
  // The header first: what it announces is checked against the file before the payload is read.
  std::string bytes(static_cast<std::size_t>(std::min<std::uint64_t>(in.size(), kHeaderSize)),
                    '\0');
  if (!read_exactly(in.fd(), bytes.data(), bytes.size(), 0))
    fail("cannot read: " + std::string(errno != 0 ? std::strerror(errno) : "the file got shorter"));
  if (bytes.size() == kHeaderSize) {
    check_header(bytes, in.size(), path);
    bytes.resize(static_cast<std::size_t>(in.size()));
    if (!read_exactly(in.fd(), bytes.data() + kHeaderSize, bytes.size() - kHeaderSize, kHeaderSize))
      fail("cannot read: " +
           std::string(errno != 0 ? std::strerror(errno) : "the file got shorter"));
  }
  return parse_checkpoint(bytes, path);
}

}  // namespace boidloop::io
