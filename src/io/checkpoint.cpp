#include "io/checkpoint.hpp"

#include <bit>
#include <cerrno>
#include <climits>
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

  void doubles(std::vector<double>& out, std::size_t n) {
    need(8 * n, "state arrays");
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

}  // namespace

std::uint64_t fnv1a64(std::string_view bytes) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ULL;
  }
  return h;
}

std::string checkpoint_bytes(const Params& p, const State& s) {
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

  std::string out(kCheckpointMagic);
  put_u32(out, kCheckpointVersion);
  put_u32(out, 0);
  put_u64(out, payload.size());
  put_u64(out, fnv1a64(payload));
  out += payload;
  return out;
}

Checkpoint parse_checkpoint(std::string_view bytes, const std::string& source) {
  const auto fail = [&](const std::string& what) { throw FormatError(source + ": " + what); };
  const std::string_view magic_part = bytes.substr(0, kCheckpointMagic.size());
  if (magic_part != kCheckpointMagic.substr(0, magic_part.size()) || bytes.empty())
    fail("not a boidloop checkpoint (" + describe_file_start(bytes.substr(0, 64)) + ")");
  if (bytes.size() < kHeaderSize)
    fail("truncated checkpoint: " + std::to_string(bytes.size()) +
         " bytes, fewer than the 32 of its header");
  const std::uint32_t version = get_u32(bytes.data() + 8);
  if (version != kCheckpointVersion)
    fail("checkpoint format version " + std::to_string(version) +
         " is not supported (this build reads version " + std::to_string(kCheckpointVersion) + ")");
  const std::uint32_t reserved = get_u32(bytes.data() + 12);
  if (reserved != 0)
    fail("corrupt checkpoint: reserved header field is " + std::to_string(reserved) + ", not 0");
  const std::uint64_t payload_size = get_u64(bytes.data() + 16);
  const std::uint64_t stored_hash = get_u64(bytes.data() + 24);
  const std::uint64_t have = bytes.size() - kHeaderSize;
  if (have < payload_size)
    fail("truncated checkpoint: the header announces " + std::to_string(payload_size) +
         " payload bytes, the file holds " + std::to_string(have));
  if (have > payload_size)
    fail("corrupt checkpoint: " + std::to_string(have - payload_size) +
         " unexpected bytes after the payload");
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
  c.state.step = static_cast<std::int64_t>(in.u64("step"));
  const std::uint64_t n_boids = in.u64("boid count");
  const std::uint64_t n_nodes = in.u64("node count");
  if (n_boids > INT_MAX || n_nodes > INT_MAX)
    fail("corrupt checkpoint: implausible particle counts " + std::to_string(n_boids) + " and " +
         std::to_string(n_nodes));
  const std::uint64_t expected = 8 * 4 * (n_boids + n_nodes);
  if (in.left() != expected)
    fail("corrupt checkpoint: " + std::to_string(n_boids) + " boids and " +
         std::to_string(n_nodes) + " nodes need " + std::to_string(expected) +
         " bytes of state, the payload has " + std::to_string(in.left()));
  const auto nb = static_cast<std::size_t>(n_boids);
  const auto nn = static_cast<std::size_t>(n_nodes);
  for (auto* v : {&c.state.x, &c.state.y, &c.state.vx, &c.state.vy}) in.doubles(*v, nb);
  for (auto* v : {&c.state.nx, &c.state.ny, &c.state.ux, &c.state.uy}) in.doubles(*v, nn);
  return c;
}

void write_checkpoint(const std::string& path, const Params& p, const State& s) {
  write_file_atomic(path, checkpoint_bytes(p, s));
}

Checkpoint read_checkpoint(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw FormatError(path + ": it is a directory, not a checkpoint");
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    const int err = errno;
    throw FormatError(path +
                      ": cannot read: " + (err != 0 ? std::strerror(err) : "cannot open the file"));
  }
  const std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  if (in.bad()) throw FormatError(path + ": cannot read: read failed");
  return parse_checkpoint(bytes, path);
}

}  // namespace boidloop::io
