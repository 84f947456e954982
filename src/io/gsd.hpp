#pragma once
// Trajectories as GSD files in the HOOMD schema (schema "hoomd" 1.4), readable by gsd.hoomd,
// OVITO and HOOMD-blue, with exact copies of the State so that any frame restarts a run bit for
// bit. Every frame holds every chunk; the boids come first, then the nodes in loop order:
//
//   configuration/step              uint64  1x1  State::step
//   configuration/dimensions        uint8   1x1  2
//   configuration/box               float   6x1  (L, L, 1, 0, 0, 0)
//   particles/N                     uint32  1x1  N = n_boids + n_nodes
//   particles/types                 int8    2x5  "boid", "node"
//   particles/typeid                uint32  Nx1  0 for boids, 1 for nodes
//   particles/mass                  float   Nx1  GsdWriterOptions::boid_mass, node_mass (or
//                                                node_masses, one per node)
//   particles/diameter              float   Nx1  GsdWriterOptions::boid_diameter, node_diameter
//   particles/position              float   Nx3  (x - cx, y - cy, 0)
//   particles/orientation           float   Nx4  boids (cos a/2, 0, 0, sin a/2) with heading
//                                                a = atan2(vy, vx); nodes (1, 0, 0, 0)
//   particles/velocity              float   Nx3  (vx, vy, 0)
//   bonds/N                         uint32  1x1  n_nodes (0 when fewer than 2 nodes)
//   bonds/types                     int8    1x7  "spring"
//   bonds/typeid                    uint32  Nbx1 0
//   bonds/group                     uint32  Nbx2 node i with node i + 1 (cyclic), as particle
//                                                indices n_boids + i
//   log/boidloop/time               float64 1x1  the time t given to write_frame
//   log/boidloop/origin             float64 1x2  (cx, cy)
//   log/particles/position_double   float64 Nx2  (x, y) exactly, not shifted
//   log/particles/velocity_double   float64 Nx2  (vx, vy) exactly
//   log/<name>                      float64 1x1  the caller's observables
// Per-particle and per-bond chunks are left out when there are no particles or no bonds. The
// exact copies are per-particle quantities (log/particles/*) because that is where OVITO and
// gsd.hoomd look for per-particle properties beyond the schema's; older files hold them as
// log/boidloop/position_double and velocity_double, which the reader still takes.
//
// Log names: the first frame of a file fixes them. A later frame may leave some out (they are
// written as NaN) but may not add new ones, because gsd.hoomd (2.7) cannot read a frame that
// lacks a log chunk which frame 0 lacks too.
//
// Centring: HOOMD boxes are centred on the origin, so the float positions are relative to the
// centroid (cx, cy) of the nodes (of the boids when there are no nodes), stored in
// log/boidloop/origin; position + origin is the position in the simulation's frame. The square
// box edge L is the smallest of 1.25, 1.5, 1.75 or 2 times a power of two that is at least
// 2.2 max|coordinate - centroid| (every particle inside with a 10% margin on each side), and at
// least GsdWriterOptions::min_box; it changes in steps, not every frame.

#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/model.hpp"
#include "core/state.hpp"
#include "io/gsd_file.hpp"

namespace boidloop::io {

inline constexpr std::string_view kGsdSchema = "hoomd";
inline constexpr std::uint32_t kGsdSchemaVersion = gsd_version(1, 4);

struct GsdWriterOptions {
  double min_box = 0.0;  // the box edge is at least this
  // particles/mass: the schema's default is 1 for every particle, which is not the model's.
  double boid_mass = 1.0;                // Model::m_boid = 1 / N_boids
  double node_mass = 1.0;                // Model::m_node = mass_ratio / N_nodes
  std::vector<double> node_masses = {};  // one per node where the loop varies (Model::m_nodes)
  float boid_diameter = 0.05f;           // particles/diameter, for viewers
  float node_diameter = 0.03f;
};

/// The options of a run's trajectory: the particles' masses of `model`.
GsdWriterOptions gsd_writer_options(const Model& model);

/// Observables of one frame: name (written as "log/<name>") and value.
using GsdLog = std::vector<std::pair<std::string, double>>;

/// Writes a trajectory, one frame per write_frame(). Each frame is committed when write_frame()
/// returns: a process killed after that leaves a file whose frames so far all read back. Throws
/// std::runtime_error on I/O failure, std::invalid_argument on a bad state or log name.
class GsdWriter {
 public:
  /// Creates `path` (replacing any file there), or with `append` adds frames to an existing
  /// boidloop or HOOMD trajectory (FormatError when it is not one, or is cut short).
  explicit GsdWriter(const std::string& path, bool append = false, GsdWriterOptions options = {});

  /// Writes `s` at time `t` with the observables `log` (names non-empty, unique, without 0 bytes,
  /// not starting with "boidloop/" or "particles/", and after the file's first frame among that
  /// frame's names).
  void write_frame(const State& s, double t, const GsdLog& log = {});

  /// The log names of the file's first frame, once it has one (empty before): those a later frame
  /// may give.
  const std::vector<std::string>& log_names() const { return log_names_; }

  std::int64_t n_frames() const { return file_.n_frames(); }
  const std::string& path() const { return file_.path(); }

  /// fdatasync: the frames so far survive a crash of the whole machine too.
  void flush() { file_.flush(); }
  void close() { file_.close(); }

 private:
  GsdWriterOptions options_;
  std::vector<std::string> log_names_;  // those of frame 0, once written
  GsdFileWriter file_;
};

/// One frame read back.
struct GsdFrame {
  State state;         // step from configuration/step
  double time = 0.0;   // log/boidloop/time; NaN when the frame has none
  bool exact = false;  // positions and velocities came from the float64 chunks
  double box = 0.0;    // configuration/box L_x
  GsdLog log;  // scalar log/<name> chunks but log/boidloop/* and log/particles/*, name-list order
};

/// Reads trajectories written by GsdWriter, and HOOMD files whose particle types are "boid" and
/// "node" with the boids first. Chunks missing from a frame after the first take frame 0's value
/// (the HOOMD convention), except log/ chunks. A frame must say it is 2-dimensional
/// (configuration/dimensions; the HOOMD default is 3), hold at most kMaxParticles particles
/// (io/input_limits.hpp) and only finite positions and velocities. Every problem throws
/// FormatError naming the file.
class GsdReader {
 public:
  explicit GsdReader(const std::string& path);

  const std::string& path() const { return file_.path(); }

  /// Complete frames; incomplete_frames() more at the end are lost when the file was cut short.
  std::int64_t n_frames() const { return file_.n_frames(); }
  std::int64_t incomplete_frames() const { return file_.incomplete_frames(); }

  const std::vector<std::string>& chunk_names() const { return file_.chunk_names(); }

  /// `frame` as an index in [0, n_frames()): negative counts from the end (-1 is the last).
  /// FormatError naming the file and the range when out of range, and for a negative frame of a
  /// file that is cut short (incomplete_frames() > 0): its end is lost, so "the last" is not.
  std::int64_t resolve_frame(std::int64_t frame) const;

  /// FormatError naming the file when it is cut short (incomplete_frames() > 0): for readers of
  /// every frame, such as analyze and movies.
  void check_complete() const;

  /// Frame `frame` (negative counts from the end). Positions and velocities are exact where the
  /// frame holds the float64 chunks, else the float ones (plus the origin).
  GsdFrame read_frame(std::int64_t frame) const;
  State read_state(std::int64_t frame) const { return read_frame(frame).state; }

  const GsdFileReader& file() const { return file_; }

 private:
  const GsdChunkInfo* find(std::int64_t frame, std::string_view name) const;

  GsdFileReader file_;
};

/// Splits "traj.gsd:12" into {"traj.gsd", 12}; "traj.gsd:-2" gives -2 (second to last); a spec
/// without a ":<integer>" suffix is all path, with frame -1 (the last). FormatError for a spec
/// ending in ':', one with no path before the ':', a frame number that does not fit, or a path
/// ending in .gsd before a ':' suffix that is not an integer ("traj.gsd:abc").
std::pair<std::string, std::int64_t> split_frame_spec(std::string_view spec);

/// The State of the frame named by "path[:FRAME]".
State read_gsd_state(std::string_view spec);

}  // namespace boidloop::io
