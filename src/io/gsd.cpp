#include "io/gsd.hpp"

#include <algorithm>
#include <bit>
#include <charconv>
#include <climits>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <unordered_set>

namespace boidloop::io {

namespace {

constexpr std::string_view kLogPrefix = "log/";
constexpr std::string_view kOwnLogPrefix = "log/boidloop/";
constexpr std::string_view kTime = "log/boidloop/time";
constexpr std::string_view kOrigin = "log/boidloop/origin";
constexpr std::string_view kPositionDouble = "log/boidloop/position_double";
constexpr std::string_view kVelocityDouble = "log/boidloop/velocity_double";

template <class T>
void put_uint(std::string& out, T value) {
  for (std::size_t i = 0; i < sizeof(T); ++i)
    out.push_back(static_cast<char>(static_cast<unsigned char>(value >> (8 * i))));
}

void put_f32(std::string& out, float v) {
  put_uint(out, std::bit_cast<std::uint32_t>(v));
}
void put_f64(std::string& out, double v) {
  put_uint(out, std::bit_cast<std::uint64_t>(v));
}

// Names as an NT x M int8 array, each 0-terminated and 0-padded.
std::string type_names(const std::vector<std::string_view>& names, std::uint32_t& m) {
  std::size_t longest = 0;
  for (const auto n : names) longest = std::max(longest, n.size());
  m = static_cast<std::uint32_t>(longest + 1);
  std::string out;
  for (const auto n : names) {
    std::string row(m, '\0');
    std::copy(n.begin(), n.end(), row.begin());
    out += row;
  }
  return out;
}

// The smallest of 1.25, 1.5, 1.75, 2 times a power of two that is >= `needed` (1 when needed is
// not positive and finite).
double stepped_box(double needed) {
  if (!(needed > 0) || !std::isfinite(needed)) return 1.0;
  int e = 0;
  std::frexp(needed, &e);                      // needed in [2^(e-1), 2^e)
  const double step = std::ldexp(1.0, e - 3);  // a quarter of 2^(e-1)
  return std::ceil(needed / step) * step;
}

void check_sizes(const State& s) {
  const std::size_t nb = s.x.size(), nn = s.nx.size();
  if (s.y.size() != nb || s.vx.size() != nb || s.vy.size() != nb || s.ny.size() != nn ||
      s.ux.size() != nn || s.uy.size() != nn)
    throw std::invalid_argument("GSD frame: the state's arrays differ in length");
  if (nb + nn > std::numeric_limits<std::uint32_t>::max() || nb + nn > INT_MAX)
    throw std::invalid_argument("GSD frame: too many particles");
  if (s.step < 0) throw std::invalid_argument("GSD frame: negative step");
}

// The scalar log names of frame 0 of an existing file.
std::vector<std::string> frame0_log_names(const std::string& path) {
  const GsdFileReader r(path);
  std::vector<std::string> names;
  if (r.n_frames() == 0) return names;
  for (const GsdChunkInfo* c : r.chunks(0)) {
    const std::string& name = r.name_of(*c);
    if (name.starts_with(kLogPrefix) && !name.starts_with(kOwnLogPrefix) && c->n * c->m == 1)
      names.push_back(name.substr(kLogPrefix.size()));
  }
  return names;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Writer

GsdWriter::GsdWriter(const std::string& path, bool append, GsdWriterOptions options)
    : options_(options),
      log_names_(append ? frame0_log_names(path) : std::vector<std::string>{}),
      file_(path, append, "boidloop " BOIDLOOP_VERSION, kGsdSchema, kGsdSchemaVersion) {}

void GsdWriter::write_frame(const State& s, double t, const GsdLog& log) {
  check_sizes(s);
  std::unordered_set<std::string_view> seen;
  for (const auto& [name, value] : log) {
    if (name.empty() || name.find('\0') != std::string::npos)
      throw std::invalid_argument("GSD log name '" + name + "': empty or with a 0 byte");
    if (name.starts_with(kOwnLogPrefix.substr(kLogPrefix.size())))
      throw std::invalid_argument("GSD log name '" + name + "': boidloop/ is reserved");
    if (!seen.insert(name).second)
      throw std::invalid_argument("GSD log name '" + name + "' given twice");
    if (file_.n_frames() > 0 &&
        std::find(log_names_.begin(), log_names_.end(), name) == log_names_.end())
      throw std::invalid_argument("GSD log name '" + name +
                                  "' is not among the names of the file's first frame");
  }
  const bool first = file_.n_frames() == 0;

  const std::size_t nb = s.x.size(), nn = s.nx.size(), n = nb + nn;
  const auto n32 = static_cast<std::uint32_t>(n);

  // Centre: the node centroid, else the boid centroid.
  double cx = 0, cy = 0;
  const std::vector<double>& ox = nn > 0 ? s.nx : s.x;
  const std::vector<double>& oy = nn > 0 ? s.ny : s.y;
  for (std::size_t i = 0; i < ox.size(); ++i) {
    cx += ox[i];
    cy += oy[i];
  }
  if (!ox.empty()) {
    cx /= static_cast<double>(ox.size());
    cy /= static_cast<double>(ox.size());
  }
  double reach = 0;
  const auto extend = [&](double v) {
    if (std::isfinite(v)) reach = std::max(reach, std::abs(v));
  };
  for (std::size_t i = 0; i < nb; ++i) {
    extend(s.x[i] - cx);
    extend(s.y[i] - cy);
  }
  for (std::size_t i = 0; i < nn; ++i) {
    extend(s.nx[i] - cx);
    extend(s.ny[i] - cy);
  }
  const double box = std::max(options_.min_box, stepped_box(2.2 * reach));

  const auto px = [&](std::size_t i) { return i < nb ? s.x[i] : s.nx[i - nb]; };
  const auto py = [&](std::size_t i) { return i < nb ? s.y[i] : s.ny[i - nb]; };
  const auto vx = [&](std::size_t i) { return i < nb ? s.vx[i] : s.ux[i - nb]; };
  const auto vy = [&](std::size_t i) { return i < nb ? s.vy[i] : s.uy[i - nb]; };

  std::string b;
  const auto chunk = [&](std::string_view name, GsdType type, std::uint64_t rows,
                         std::uint32_t cols) {
    file_.write_chunk(name, type, rows, cols, b);
    b.clear();
  };

  put_uint<std::uint64_t>(b, static_cast<std::uint64_t>(s.step));
  chunk("configuration/step", GsdType::uint64, 1, 1);
  put_uint<std::uint8_t>(b, 2);
  chunk("configuration/dimensions", GsdType::uint8, 1, 1);
  for (const float v : {static_cast<float>(box), static_cast<float>(box), 1.0f, 0.0f, 0.0f, 0.0f})
    put_f32(b, v);
  chunk("configuration/box", GsdType::float32, 6, 1);

  put_uint<std::uint32_t>(b, n32);
  chunk("particles/N", GsdType::uint32, 1, 1);
  std::uint32_t m = 0;
  b = type_names({"boid", "node"}, m);
  chunk("particles/types", GsdType::int8, 2, m);
  if (n > 0) {
    for (std::size_t i = 0; i < n; ++i) put_uint<std::uint32_t>(b, i < nb ? 0 : 1);
    chunk("particles/typeid", GsdType::uint32, n, 1);
    for (std::size_t i = 0; i < n; ++i)
      put_f32(b, i < nb ? options_.boid_diameter : options_.node_diameter);
    chunk("particles/diameter", GsdType::float32, n, 1);
    for (std::size_t i = 0; i < n; ++i) {
      put_f32(b, static_cast<float>(px(i) - cx));
      put_f32(b, static_cast<float>(py(i) - cy));
      put_f32(b, 0.0f);
    }
    chunk("particles/position", GsdType::float32, n, 3);
    for (std::size_t i = 0; i < n; ++i) {
      const double half = i < nb ? 0.5 * std::atan2(vy(i), vx(i)) : 0.0;
      put_f32(b, static_cast<float>(std::cos(half)));
      put_f32(b, 0.0f);
      put_f32(b, 0.0f);
      put_f32(b, static_cast<float>(std::sin(half)));
    }
    chunk("particles/orientation", GsdType::float32, n, 4);
    for (std::size_t i = 0; i < n; ++i) {
      put_f32(b, static_cast<float>(vx(i)));
      put_f32(b, static_cast<float>(vy(i)));
      put_f32(b, 0.0f);
    }
    chunk("particles/velocity", GsdType::float32, n, 3);
  }

  const std::uint32_t n_bonds = nn >= 2 ? static_cast<std::uint32_t>(nn) : 0;
  put_uint<std::uint32_t>(b, n_bonds);
  chunk("bonds/N", GsdType::uint32, 1, 1);
  b = type_names({"spring"}, m);
  chunk("bonds/types", GsdType::int8, 1, m);
  if (n_bonds > 0) {
    for (std::uint32_t i = 0; i < n_bonds; ++i) put_uint<std::uint32_t>(b, 0);
    chunk("bonds/typeid", GsdType::uint32, n_bonds, 1);
    for (std::size_t i = 0; i < nn; ++i) {
      put_uint<std::uint32_t>(b, static_cast<std::uint32_t>(nb + i));
      put_uint<std::uint32_t>(b, static_cast<std::uint32_t>(nb + (i + 1) % nn));
    }
    chunk("bonds/group", GsdType::uint32, n_bonds, 2);
  }

  put_f64(b, t);
  chunk(kTime, GsdType::float64, 1, 1);
  put_f64(b, cx);
  put_f64(b, cy);
  chunk(kOrigin, GsdType::float64, 1, 2);
  if (n > 0) {
    for (std::size_t i = 0; i < n; ++i) {
      put_f64(b, px(i));
      put_f64(b, py(i));
    }
    chunk(kPositionDouble, GsdType::float64, n, 2);
    for (std::size_t i = 0; i < n; ++i) {
      put_f64(b, vx(i));
      put_f64(b, vy(i));
    }
    chunk(kVelocityDouble, GsdType::float64, n, 2);
  }
  if (first) {
    for (const auto& [name, value] : log) {
      put_f64(b, value);
      chunk(std::string(kLogPrefix) + name, GsdType::float64, 1, 1);
    }
  } else {
    for (const std::string& name : log_names_) {
      double value = std::numeric_limits<double>::quiet_NaN();
      for (const auto& [given, v] : log)
        if (given == name) value = v;
      put_f64(b, value);
      chunk(std::string(kLogPrefix) + name, GsdType::float64, 1, 1);
    }
  }
  file_.end_frame();
  if (first) {
    log_names_.clear();
    for (const auto& entry : log) log_names_.push_back(entry.first);
  }
}

// ---------------------------------------------------------------------------------------------
// Reader

GsdReader::GsdReader(const std::string& path) : file_(path) {
  if (file_.schema() != kGsdSchema)
    throw FormatError(path + ": a GSD file of schema '" + file_.schema() + "', not '" +
                      std::string(kGsdSchema) + "'");
}

std::int64_t GsdReader::resolve_frame(std::int64_t frame) const {
  const std::int64_t n = file_.n_frames();
  const std::int64_t index = frame < 0 ? n + frame : frame;
  if (index < 0 || index >= n) {
    std::string what = path() + ": frame " + std::to_string(frame) + " is out of range: ";
    if (n == 0)
      what += "the file has no complete frames";
    else
      what += "the file has " + std::to_string(n) + (n == 1 ? " frame" : " frames") + " (0 to " +
              std::to_string(n - 1) + ", or -" + std::to_string(n) + " to -1)";
    if (file_.incomplete_frames() > 0)
      what += "; " + std::to_string(file_.incomplete_frames()) +
              " more at the end are incomplete: the file is cut short";
    throw FormatError(what);
  }
  return index;
}

const GsdChunkInfo* GsdReader::find(std::int64_t frame, std::string_view name) const {
  const GsdChunkInfo* c = file_.find(frame, name);
  if (c == nullptr && frame > 0 && !name.starts_with(kLogPrefix)) c = file_.find(0, name);
  return c;
}

GsdFrame GsdReader::read_frame(std::int64_t frame_spec) const {
  const std::int64_t frame = resolve_frame(frame_spec);
  const auto shape = [&](const GsdChunkInfo& c, std::uint64_t n, std::uint32_t m) {
    if (c.n != n || c.m != m)
      file_.fail_chunk(c, "is " + std::to_string(c.n) + "x" + std::to_string(c.m) + ", not " +
                              std::to_string(n) + "x" + std::to_string(m));
  };
  const auto count = [&](const GsdChunkInfo& c, std::uint64_t elements) {
    if (c.n * c.m != elements)
      file_.fail_chunk(
          c, "has " + std::to_string(c.n * c.m) + " values, not " + std::to_string(elements));
  };
  const auto where = [&] { return path() + ": frame " + std::to_string(frame) + ": "; };

  GsdFrame out;
  if (const auto* c = find(frame, "configuration/dimensions")) {
    count(*c, 1);
    const auto dims = file_.read_integers(*c).front();
    if (dims != 2)
      file_.fail_chunk(*c, "the frame is " + std::to_string(dims) + "-dimensional, not 2");
  } else {
    throw FormatError(where() + "no configuration/dimensions: a 3-dimensional frame by default");
  }
  if (const auto* c = find(frame, "configuration/step")) {
    count(*c, 1);
    out.state.step = file_.read_integers(*c).front();
    if (out.state.step < 0) file_.fail_chunk(*c, "negative step");
  }
  if (const auto* c = find(frame, "configuration/box")) {
    count(*c, 6);
    out.box = file_.read_doubles(*c).front();
  }

  std::uint64_t n = 0;
  if (const auto* c = find(frame, "particles/N")) {
    count(*c, 1);
    const auto v = file_.read_integers(*c).front();
    if (v < 0 || v > INT_MAX) file_.fail_chunk(*c, "implausible particle count");
    n = static_cast<std::uint64_t>(v);
  }

  std::size_t nb = 0, nn = 0;
  if (n > 0) {
    const auto* types_chunk = find(frame, "particles/types");
    if (types_chunk == nullptr)
      throw FormatError(where() + "no particles/types: cannot tell boids from nodes");
    const std::vector<std::string> types = file_.read_strings(*types_chunk);
    std::vector<std::int64_t> typeid_values(n, 0);
    if (const auto* c = find(frame, "particles/typeid")) {
      shape(*c, n, 1);
      typeid_values = file_.read_integers(*c);
    }
    for (std::uint64_t i = 0; i < n; ++i) {
      const std::int64_t id = typeid_values[i];
      if (id < 0 || static_cast<std::uint64_t>(id) >= types.size())
        throw FormatError(where() + "particle " + std::to_string(i) + " has type id " +
                          std::to_string(id) + ", but there are " + std::to_string(types.size()) +
                          " types");
      const std::string& type = types[static_cast<std::size_t>(id)];
      if (type == "boid") {
        if (nn > 0)
          throw FormatError(where() + "particle " + std::to_string(i) +
                            " is a boid after a node: boids must come first");
        ++nb;
      } else if (type == "node") {
        ++nn;
      } else {
        throw FormatError(where() + "particle " + std::to_string(i) + " has type '" + type +
                          "', neither 'boid' nor 'node'");
      }
    }
  }
  out.state.resize(static_cast<int>(nb), static_cast<int>(nn));
  State& s = out.state;
  const auto assign = [&](std::size_t i, double x, double y, bool velocity) {
    if (i < nb) {
      (velocity ? s.vx : s.x)[i] = x;
      (velocity ? s.vy : s.y)[i] = y;
    } else {
      (velocity ? s.ux : s.nx)[i - nb] = x;
      (velocity ? s.uy : s.ny)[i - nb] = y;
    }
  };

  double ox = 0, oy = 0;
  if (const auto* c = file_.find(frame, kOrigin)) {
    count(*c, 2);
    const auto v = file_.read_doubles(*c);
    ox = v[0];
    oy = v[1];
  }
  if (const auto* c = file_.find(frame, kTime)) {
    count(*c, 1);
    out.time = file_.read_doubles(*c).front();
  } else {
    out.time = std::numeric_limits<double>::quiet_NaN();
  }

  bool exact_position = false, exact_velocity = false;
  if (n > 0) {
    if (const auto* c = file_.find(frame, kPositionDouble)) {
      shape(*c, n, 2);
      const auto v = file_.read_doubles(*c);
      for (std::size_t i = 0; i < n; ++i) assign(i, v[2 * i], v[2 * i + 1], false);
      exact_position = true;
    } else if (const auto* p = find(frame, "particles/position")) {
      shape(*p, n, 3);
      const auto v = file_.read_doubles(*p);
      for (std::size_t i = 0; i < n; ++i) assign(i, v[3 * i] + ox, v[3 * i + 1] + oy, false);
    }
    if (const auto* c = file_.find(frame, kVelocityDouble)) {
      shape(*c, n, 2);
      const auto v = file_.read_doubles(*c);
      for (std::size_t i = 0; i < n; ++i) assign(i, v[2 * i], v[2 * i + 1], true);
      exact_velocity = true;
    } else if (const auto* p = find(frame, "particles/velocity")) {
      shape(*p, n, 3);
      const auto v = file_.read_doubles(*p);
      for (std::size_t i = 0; i < n; ++i) assign(i, v[3 * i], v[3 * i + 1], true);
    }
  }
  out.exact = n == 0 || (exact_position && exact_velocity);

  for (const GsdChunkInfo* c : file_.chunks(frame)) {
    const std::string& name = file_.name_of(*c);
    if (!name.starts_with(kLogPrefix) || name.starts_with(kOwnLogPrefix)) continue;
    if (c->n * c->m != 1 || c->type == GsdType::character) continue;
    out.log.emplace_back(name.substr(kLogPrefix.size()), file_.read_doubles(*c).front());
  }
  return out;
}

std::pair<std::string, std::int64_t> split_frame_spec(std::string_view spec) {
  const auto colon = spec.rfind(':');
  if (colon == std::string_view::npos) return {std::string(spec), -1};
  const std::string_view suffix = spec.substr(colon + 1);
  if (suffix.empty()) throw FormatError("'" + std::string(spec) + "': no frame number after ':'");
  const std::string_view digits = suffix[0] == '-' ? suffix.substr(1) : suffix;
  if (digits.empty() ||
      !std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; }))
    return {std::string(spec), -1};
  std::int64_t frame = 0;
  const auto r = std::from_chars(suffix.data(), suffix.data() + suffix.size(), frame);
  if (r.ec != std::errc() || r.ptr != suffix.data() + suffix.size())
    throw FormatError("'" + std::string(spec) + "': frame number " + std::string(suffix) +
                      " is out of range");
  if (colon == 0) throw FormatError("'" + std::string(spec) + "': no file name before ':'");
  return {std::string(spec.substr(0, colon)), frame};
}

State read_gsd_state(std::string_view spec) {
  const auto [path, frame] = split_frame_spec(spec);
  return GsdReader(path).read_state(frame);
}

}  // namespace boidloop::io
