#include "io/gsd.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <charconv>
#include <climits>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <unordered_set>

#include "io/file_name.hpp"
#include "io/input_limits.hpp"
#include "io/state_csv.hpp"
#include "io/text_file.hpp"

namespace boidloop::io {

namespace {

constexpr std::string_view kLogPrefix = "log/";
constexpr std::string_view kOwnLogPrefix = "log/boidloop/";
constexpr std::string_view kParticleLogPrefix = "log/particles/";
constexpr std::string_view kPositionDouble = "log/particles/position_double";
constexpr std::string_view kVelocityDouble = "log/particles/velocity_double";
// Where older files keep the exact copies; the reader still takes them.
constexpr std::string_view kOldPositionDouble = "log/boidloop/position_double";
constexpr std::string_view kOldVelocityDouble = "log/boidloop/velocity_double";

// Whether a log chunk is an observable of the frame: not boidloop's own (time, origin) and not a
// per-particle quantity (one with a single particle is 1x1 too).
bool observable_log(std::string_view name) {
  return name.starts_with(kLogPrefix) && !name.starts_with(kOwnLogPrefix) &&
         !name.starts_with(kParticleLogPrefix);
}

constexpr std::array<std::string_view, 2> kParticleTypes{"boid", "node"};
constexpr std::array<std::string_view, 1> kBondTypes{"spring"};

// The width of a table of names as an int8 chunk: the longest, plus its 0 terminator.
template <std::size_t N>
constexpr std::uint32_t names_width(const std::array<std::string_view, N>& names) {
  std::size_t longest = 0;
  for (const auto n : names) longest = std::max(longest, n.size());
  return static_cast<std::uint32_t>(longest + 1);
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
    if (observable_log(name) && c->n * c->m == 1) names.push_back(name.substr(kLogPrefix.size()));
  }
  return names;
}

// ---------------------------------------------------------------------------------------------
// One frame on its way to the file: the State, with the centre and the box worked out once.

struct FrameOut {
  const State& s;
  const GsdWriterOptions& options;
  double t = 0;
  std::size_t nb = 0, nn = 0;
  double cx = 0, cy = 0;  // the node centroid, else the boid centroid
  double box = 0;

  FrameOut(const State& state, double time, const GsdWriterOptions& opt)
      : s(state), options(opt), t(time), nb(state.x.size()), nn(state.nx.size()) {
    const std::vector<double>& ox = nn > 0 ? s.nx : s.x;
    const std::vector<double>& oy = nn > 0 ? s.ny : s.y;
    if (!ox.empty()) centroid(ox, oy, cx, cy);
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
    box = std::max(options.min_box, stepped_box(2.2 * reach));
  }

  std::size_t particles() const { return nb + nn; }
  // Particle i's mass: m_boid, else node i - nb's (m_node, or its own along a profiled loop).
  double mass(std::size_t i) const {
    if (i < nb) return options.boid_mass;
    return options.node_masses.size() == nn ? options.node_masses[i - nb] : options.node_mass;
  }
  std::size_t bonds() const { return nn >= 2 ? nn : 0; }
  bool boid(std::size_t i) const { return i < nb; }
  // Particle i: boid i, else node i - nb.
  double x(std::size_t i) const { return i < nb ? s.x[i] : s.nx[i - nb]; }
  double y(std::size_t i) const { return i < nb ? s.y[i] : s.ny[i - nb]; }
  double vx(std::size_t i) const { return i < nb ? s.vx[i] : s.ux[i - nb]; }
  double vy(std::size_t i) const { return i < nb ? s.vy[i] : s.uy[i - nb]; }
};

// The little-endian bytes of one chunk, each value stored as the chunk's type.
class ChunkBytes {
 public:
  explicit ChunkBytes(GsdType type) : type_(type) {}

  void number(double v) {
    if (type_ == GsdType::float32)
      put(std::bit_cast<std::uint32_t>(static_cast<float>(v)), 4);
    else if (type_ == GsdType::float64)
      put(std::bit_cast<std::uint64_t>(v), 8);
    else
      throw std::logic_error("GSD chunk: a floating-point value in an integer chunk");
  }
  void integer(std::uint64_t v) {
    if (type_ != GsdType::uint8 && type_ != GsdType::uint32 && type_ != GsdType::uint64)
      throw std::logic_error("GSD chunk: an integer in a chunk of another type");
    put(v, gsd_type_size(static_cast<std::uint8_t>(type_)));
  }
  // A row of an int8 table of names: the name, 0-padded to `width`.
  void name(std::string_view n, std::uint32_t width) {
    if (type_ != GsdType::int8 || n.size() >= width)
      throw std::logic_error("GSD chunk: a name that does not fit its table");
    bytes_ += n;
    bytes_.append(width - n.size(), '\0');
  }

  const std::string& bytes() const { return bytes_; }
  void clear() { bytes_.clear(); }
  void retype(GsdType type) { type_ = type; }

 private:
  void put(std::uint64_t v, std::size_t size) {
    for (std::size_t i = 0; i < size; ++i)
      bytes_.push_back(static_cast<char>(static_cast<unsigned char>(v >> (8 * i))));
  }

  GsdType type_;
  std::string bytes_;
};

// ---------------------------------------------------------------------------------------------
// One frame on its way back from the file: the values of its chunks, put together at the end.

// Per-particle (x, y) pairs: `stride` values a particle, x and y first.
struct ParticleColumns {
  std::vector<double> values;
  std::size_t stride = 0;  // 0: the frame has none
  bool exact = false;      // from a float64 chunk of boidloop's own
};

struct FrameIn {
  FrameIn(const GsdFileReader& f, std::int64_t index) : file(f), frame(index) {
    out.time = std::numeric_limits<double>::quiet_NaN();  // a frame without log/boidloop/time
  }

  const GsdFileReader& file;
  std::int64_t frame;
  GsdFrame out;
  std::uint64_t n = 0;  // particles/N
  std::vector<std::string> types;
  std::vector<std::int64_t> typeids;
  double ox = 0, oy = 0;  // log/boidloop/origin
  ParticleColumns position, velocity;

  std::string where() const { return file.path() + ": frame " + std::to_string(frame) + ": "; }
  double one_double(const GsdChunkInfo& c) const { return file.read_doubles(c).front(); }
  std::int64_t one_integer(const GsdChunkInfo& c) const { return file.read_integers(c).front(); }
  ParticleColumns columns(const GsdChunkInfo& c, bool exact) const {
    return {file.read_doubles(c), c.m, exact};
  }
};

// ---------------------------------------------------------------------------------------------
// The chunks of a frame, in the order they are written (which fixes the file's bytes).

enum class Rows : std::uint8_t {
  fixed,      // `rows` rows
  names,      // a table of `rows` names, `cols` bytes each; a reader takes any size
  particles,  // one row a particle; none at all without particles
  bonds,      // one row a bond; none at all without bonds
};

struct ChunkSpec {
  std::string_view name;
  GsdType type;
  Rows per = Rows::fixed;
  std::uint64_t rows = 1;  // for Rows::fixed and Rows::names
  std::uint32_t cols = 1;
  // Writes row i of the chunk; nullptr: read from older files, not written.
  void (*write_row)(const FrameOut&, std::size_t i, ChunkBytes&) = nullptr;
  // Reads the chunk, already checked against its size; nullptr: not read back.
  void (*read)(FrameIn&, const GsdChunkInfo&) = nullptr;
  // Read only when the frame has particles (as every per-particle chunk is).
  bool needs_particles = false;
  // When non-empty, a frame without the chunk is refused with this reason.
  std::string_view missing = {};
  // When non-empty, read only when the frame lacks this chunk (the exact copy of the same values).
  std::string_view unless = {};

  std::uint64_t rows_in(const FrameOut& f) const {
    switch (per) {
      case Rows::particles:
        return f.particles();
      case Rows::bonds:
        return f.bonds();
      default:
        return rows;
    }
  }
};

constexpr std::uint32_t kParticleTypesWidth = names_width(kParticleTypes);
constexpr std::uint32_t kBondTypesWidth = names_width(kBondTypes);

constexpr std::array<ChunkSpec, 21> kChunks{{
    // configuration/
    {.name = "configuration/step",
     .type = GsdType::uint64,
     .write_row = [](const FrameOut& f, std::size_t,
                     ChunkBytes& b) { b.integer(static_cast<std::uint64_t>(f.s.step)); },
     .read =
         [](FrameIn& f, const GsdChunkInfo& c) {
           f.out.state.step = f.one_integer(c);
           if (f.out.state.step < 0) f.file.fail_chunk(c, "negative step");
         }},
    {.name = "configuration/dimensions",
     .type = GsdType::uint8,
     .write_row = [](const FrameOut&, std::size_t, ChunkBytes& b) { b.integer(2); },
     .read =
         [](FrameIn& f, const GsdChunkInfo& c) {
           const auto dims = f.one_integer(c);
           if (dims != 2)
             f.file.fail_chunk(c, "the frame is " + std::to_string(dims) + "-dimensional, not 2");
         },
     .missing = "no configuration/dimensions: a 3-dimensional frame by default"},
    {.name = "configuration/box",
     .type = GsdType::float32,
     .rows = 6,
     .write_row =
         [](const FrameOut& f, std::size_t i, ChunkBytes& b) {
           const double box[6] = {f.box, f.box, 1, 0, 0, 0};  // square, no tilt
           b.number(box[i]);
         },
     .read = [](FrameIn& f, const GsdChunkInfo& c) { f.out.box = f.one_double(c); }},

    // particles/: the boids, then the nodes
    {.name = "particles/N",
     .type = GsdType::uint32,
     .write_row = [](const FrameOut& f, std::size_t, ChunkBytes& b) { b.integer(f.particles()); },
     .read =
         [](FrameIn& f, const GsdChunkInfo& c) {
           const auto v = f.one_integer(c);
           if (v < 0 || static_cast<std::uint64_t>(v) > kMaxParticles)
             f.file.fail_chunk(c, "implausible particle count " + std::to_string(v) + " (at most " +
                                      std::to_string(kMaxParticles) + ")");
           f.n = static_cast<std::uint64_t>(v);
         }},
    {.name = "particles/types",
     .type = GsdType::int8,
     .per = Rows::names,
     .rows = kParticleTypes.size(),
     .cols = kParticleTypesWidth,
     .write_row = [](const FrameOut&, std::size_t i,
                     ChunkBytes& b) { b.name(kParticleTypes[i], kParticleTypesWidth); },
     .read = [](FrameIn& f, const GsdChunkInfo& c) { f.types = f.file.read_strings(c); },
     .needs_particles = true,
     .missing = "no particles/types: cannot tell boids from nodes"},
    {.name = "particles/typeid",
     .type = GsdType::uint32,
     .per = Rows::particles,
     .write_row = [](const FrameOut& f, std::size_t i,
                     ChunkBytes& b) { b.integer(f.boid(i) ? 0 : 1); },
     .read = [](FrameIn& f, const GsdChunkInfo& c) { f.typeids = f.file.read_integers(c); }},
    {.name = "particles/mass",
     .type = GsdType::float32,
     .per = Rows::particles,
     .write_row = [](const FrameOut& f, std::size_t i, ChunkBytes& b) { b.number(f.mass(i)); }},
    {.name = "particles/diameter",
     .type = GsdType::float32,
     .per = Rows::particles,
     .write_row =
         [](const FrameOut& f, std::size_t i, ChunkBytes& b) {
           b.number(f.boid(i) ? f.options.boid_diameter : f.options.node_diameter);
         }},
    {.name = "particles/position",
     .type = GsdType::float32,
     .per = Rows::particles,
     .cols = 3,
     .write_row =
         [](const FrameOut& f, std::size_t i, ChunkBytes& b) {
           b.number(f.x(i) - f.cx);
           b.number(f.y(i) - f.cy);
           b.number(0.0);
         },
     .read = [](FrameIn& f, const GsdChunkInfo& c) { f.position = f.columns(c, false); },
     .unless = kPositionDouble},
    {.name = "particles/orientation",
     .type = GsdType::float32,
     .per = Rows::particles,
     .cols = 4,
     .write_row =
         [](const FrameOut& f, std::size_t i, ChunkBytes& b) {
           // A boid turned to its heading a = atan2(vy, vx): (cos a/2, 0, 0, sin a/2).
           const double half = f.boid(i) ? 0.5 * std::atan2(f.vy(i), f.vx(i)) : 0.0;
           b.number(std::cos(half));
           b.number(0.0);
           b.number(0.0);
           b.number(std::sin(half));
         }},
    {.name = "particles/velocity",
     .type = GsdType::float32,
     .per = Rows::particles,
     .cols = 3,
     .write_row =
         [](const FrameOut& f, std::size_t i, ChunkBytes& b) {
           b.number(f.vx(i));
           b.number(f.vy(i));
           b.number(0.0);
         },
     .read = [](FrameIn& f, const GsdChunkInfo& c) { f.velocity = f.columns(c, false); },
     .unless = kVelocityDouble},

    // bonds/: node i with node i + 1, cyclically (written, not read back)
    {.name = "bonds/N",
     .type = GsdType::uint32,
     .write_row = [](const FrameOut& f, std::size_t, ChunkBytes& b) { b.integer(f.bonds()); }},
    {.name = "bonds/types",
     .type = GsdType::int8,
     .per = Rows::names,
     .rows = kBondTypes.size(),
     .cols = kBondTypesWidth,
     .write_row = [](const FrameOut&, std::size_t i,
                     ChunkBytes& b) { b.name(kBondTypes[i], kBondTypesWidth); }},
    {.name = "bonds/typeid",
     .type = GsdType::uint32,
     .per = Rows::bonds,
     .write_row = [](const FrameOut&, std::size_t, ChunkBytes& b) { b.integer(0); }},
    {.name = "bonds/group",
     .type = GsdType::uint32,
     .per = Rows::bonds,
     .cols = 2,
     .write_row =
         [](const FrameOut& f, std::size_t i, ChunkBytes& b) {
           b.integer(f.nb + i);
           b.integer(f.nb + (i + 1) % f.nn);
         }},

    // log/boidloop/: the time and the origin of the float positions
    {.name = "log/boidloop/time",
     .type = GsdType::float64,
     .write_row = [](const FrameOut& f, std::size_t, ChunkBytes& b) { b.number(f.t); },
     .read = [](FrameIn& f, const GsdChunkInfo& c) { f.out.time = f.one_double(c); }},
    {.name = "log/boidloop/origin",
     .type = GsdType::float64,
     .cols = 2,
     .write_row =
         [](const FrameOut& f, std::size_t, ChunkBytes& b) {
           b.number(f.cx);
           b.number(f.cy);
         },
     .read =
         [](FrameIn& f, const GsdChunkInfo& c) {
           const auto v = f.file.read_doubles(c);
           f.ox = v[0];
           f.oy = v[1];
         }},
    // log/particles/: the exact State, as per-particle quantities (OVITO loads them as properties)
    {.name = kPositionDouble,
     .type = GsdType::float64,
     .per = Rows::particles,
     .cols = 2,
     .write_row =
         [](const FrameOut& f, std::size_t i, ChunkBytes& b) {
           b.number(f.x(i));
           b.number(f.y(i));
         },
     .read = [](FrameIn& f, const GsdChunkInfo& c) { f.position = f.columns(c, true); }},
    {.name = kVelocityDouble,
     .type = GsdType::float64,
     .per = Rows::particles,
     .cols = 2,
     .write_row =
         [](const FrameOut& f, std::size_t i, ChunkBytes& b) {
           b.number(f.vx(i));
           b.number(f.vy(i));
         },
     .read = [](FrameIn& f, const GsdChunkInfo& c) { f.velocity = f.columns(c, true); }},
    // Read only: the exact State of older files.
    {.name = kOldPositionDouble,
     .type = GsdType::float64,
     .per = Rows::particles,
     .cols = 2,
     .read = [](FrameIn& f, const GsdChunkInfo& c) { f.position = f.columns(c, true); },
     .unless = kPositionDouble},
    {.name = kOldVelocityDouble,
     .type = GsdType::float64,
     .per = Rows::particles,
     .cols = 2,
     .read = [](FrameIn& f, const GsdChunkInfo& c) { f.velocity = f.columns(c, true); },
     .unless = kVelocityDouble},
}};

}  // namespace

// ---------------------------------------------------------------------------------------------
// Writer

GsdWriterOptions gsd_writer_options(const Model& model) {
  GsdWriterOptions o;
  o.boid_mass = model.m_boid;
  o.node_mass = model.m_node;
  o.node_masses = model.m_nodes;
  return o;
}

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
    if (!observable_log(std::string(kLogPrefix) + name))
      throw std::invalid_argument("GSD log name '" + name +
                                  "': boidloop/ and particles/ are reserved");
    if (!seen.insert(name).second)
      throw std::invalid_argument("GSD log name '" + name + "' given twice");
    if (file_.n_frames() > 0 &&
        std::find(log_names_.begin(), log_names_.end(), name) == log_names_.end())
      throw std::invalid_argument("GSD log name '" + name +
                                  "' is not among the names of the file's first frame");
  }
  const bool first = file_.n_frames() == 0;

  const FrameOut frame(s, t, options_);
  ChunkBytes b(GsdType::uint8);
  for (const ChunkSpec& c : kChunks) {
    if (c.write_row == nullptr) continue;  // read from older files only
    const std::uint64_t rows = c.rows_in(frame);
    if (rows == 0) continue;
    b.retype(c.type);
    for (std::uint64_t i = 0; i < rows; ++i) c.write_row(frame, i, b);
    file_.write_chunk(c.name, c.type, rows, c.cols, b.bytes());
    b.clear();
  }

  // log/<name>: the caller's observables; after frame 0, that frame's names, NaN where not given.
  b.retype(GsdType::float64);
  const auto write_log = [&](const std::string& name, double value) {
    b.number(value);
    file_.write_chunk(std::string(kLogPrefix) + name, GsdType::float64, 1, 1, b.bytes());
    b.clear();
  };
  if (first) {
    for (const auto& [name, value] : log) write_log(name, value);
  } else {
    for (const std::string& name : log_names_) {
      double value = std::numeric_limits<double>::quiet_NaN();
      for (const auto& [given, v] : log)
        if (given == name) value = v;
      write_log(name, value);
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
    throw FormatError(path + ": a GSD file of schema " + quote_value(file_.schema()) + ", not '" +
                      std::string(kGsdSchema) + "'");
}

namespace {

std::string cut_short(const GsdFileReader& f) {
  const std::int64_t lost = f.incomplete_frames();
  return f.path() + ": the file is cut short: " + std::to_string(lost) +
         (lost == 1 ? " frame" : " frames") + " at the end " + (lost == 1 ? "is" : "are") +
         " incomplete, after " + std::to_string(f.n_frames()) + " whole";
}

}  // namespace

void GsdReader::check_complete() const {
  if (file_.incomplete_frames() > 0) throw FormatError(cut_short(file_));
}

std::int64_t GsdReader::resolve_frame(std::int64_t frame) const {
  const std::int64_t n = file_.n_frames();
  // Counted from the end, the last frame of a cut file is not the one written last.
  if (frame < 0 && file_.incomplete_frames() > 0 && n + frame >= 0)
    throw FormatError(cut_short(file_) + "; frame " + std::to_string(frame) +
                      " counts from the lost end (give a frame from 0 to " + std::to_string(n - 1) +
                      ")");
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
  FrameIn in(file_, resolve_frame(frame_spec));
  for (const ChunkSpec& spec : kChunks) {
    if (spec.read == nullptr) continue;
    if ((spec.per == Rows::particles || spec.needs_particles) && in.n == 0) continue;
    if (!spec.unless.empty() && find(in.frame, spec.unless) != nullptr) continue;
    const GsdChunkInfo* c = find(in.frame, spec.name);
    if (c == nullptr) {
      if (!spec.missing.empty()) throw FormatError(in.where() + std::string(spec.missing));
      continue;
    }
    if (spec.per == Rows::fixed && c->n * c->m != spec.rows * spec.cols)
      file_.fail_chunk(*c, "has " + std::to_string(c->n * c->m) + " values, not " +
                               std::to_string(spec.rows * spec.cols));
    if (spec.per == Rows::names && c->bytes() > kGsdTypeTableLimit)
      file_.fail_chunk(
          *c, "a table of " + std::to_string(c->n) + " names of " + std::to_string(c->m) +
                  " bytes: " + too_large(c->bytes(), kGsdTypeTableLimit, "table of names"));
    if (spec.per == Rows::particles && (c->n != in.n || c->m != spec.cols))
      file_.fail_chunk(*c, "is " + std::to_string(c->n) + "x" + std::to_string(c->m) + ", not " +
                               std::to_string(in.n) + "x" + std::to_string(spec.cols));
    spec.read(in, *c);
  }

  // Boids first, then nodes: particle i is boid i or node i - nb.
  std::size_t nb = 0, nn = 0;
  if (in.n > 0 && in.typeids.empty()) in.typeids.assign(in.n, 0);
  for (std::uint64_t i = 0; i < in.n; ++i) {
    const std::int64_t id = in.typeids[i];
    if (id < 0 || static_cast<std::uint64_t>(id) >= in.types.size())
      throw FormatError(in.where() + "particle " + std::to_string(i) + " has type id " +
                        std::to_string(id) + ", but there are " + std::to_string(in.types.size()) +
                        " types");
    const std::string& type = in.types[static_cast<std::size_t>(id)];
    if (type == kParticleTypes[0]) {
      if (nn > 0)
        throw FormatError(in.where() + "particle " + std::to_string(i) +
                          " is a boid after a node: boids must come first");
      ++nb;
    } else if (type == kParticleTypes[1]) {
      ++nn;
    } else {
      throw FormatError(in.where() + "particle " + std::to_string(i) + " has type " +
                        quote_value(type) + ", neither 'boid' nor 'node'");
    }
  }
  State& s = in.out.state;
  s.resize(static_cast<int>(nb), static_cast<int>(nn));
  // The float positions are relative to the origin; the float64 copies are not.
  const auto place = [&](const ParticleColumns& c, bool relative, std::vector<double>& bx,
                         std::vector<double>& by, std::vector<double>& nx,
                         std::vector<double>& ny) {
    if (c.stride == 0) return;
    const bool shift = relative && !c.exact;
    for (std::size_t i = 0; i < in.n; ++i) {
      const double* v = c.values.data() + c.stride * i;
      const double x = shift ? v[0] + in.ox : v[0], y = shift ? v[1] + in.oy : v[1];
      (i < nb ? bx[i] : nx[i - nb]) = x;
      (i < nb ? by[i] : ny[i - nb]) = y;
    }
  };
  place(in.position, true, s.x, s.y, s.nx, s.ny);
  place(in.velocity, false, s.vx, s.vy, s.ux, s.uy);
  // A trajectory holds finite states only (a run that turns non-finite writes no such frame).
  if (const auto bad = first_non_finite(s)) throw FormatError(in.where() + *bad);
  in.out.exact = in.n == 0 || (in.position.exact && in.velocity.exact);

  for (const GsdChunkInfo* c : file_.chunks(in.frame)) {
    const std::string& name = file_.name_of(*c);
    if (!observable_log(name)) continue;
    if (c->n * c->m != 1 || c->type == GsdType::character) continue;
    in.out.log.emplace_back(name.substr(kLogPrefix.size()), file_.read_doubles(*c).front());
  }
  return std::move(in.out);
}

std::pair<std::string, std::int64_t> split_frame_spec(std::string_view spec) {
  const auto colon = spec.rfind(':');
  if (colon == std::string_view::npos) return {std::string(spec), -1};
  const std::string_view suffix = spec.substr(colon + 1);
  if (suffix.empty()) throw FormatError("'" + std::string(spec) + "': no frame number after ':'");
  const std::string_view digits = suffix[0] == '-' ? suffix.substr(1) : suffix;
  if (digits.empty() ||
      !std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; })) {
    // "traj.gsd:abc" names a trajectory and a frame that is not a number, not a file of that name.
    const std::string path(spec.substr(0, colon));
    if (colon > 0 && lower_extension(path) == ".gsd")
      throw FormatError(path + ": frame " + quote_value(suffix) +
                        " is not a frame number (FILE.gsd:FRAME takes an integer; negative "
                        "counts from the end)");
    return {std::string(spec), -1};
  }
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
