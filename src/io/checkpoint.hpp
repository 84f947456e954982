#pragma once
// Checkpoints: the Params and the State, bit for bit, in one small binary file.
//
// Layout (every number little-endian):
//   offset  size  field
//        0     8  magic: 89 'B' 'L' 'C' 'K' 0d 0a 1a
//        8     4  format version (uint32, 3; versions 1, without the samples, and 2, without
//                   their last four fields, are read too)
//       12     4  reserved (uint32, 0)
//       16     8  payload size in bytes (uint64)
//       24     8  FNV-1a 64 hash of the payload (uint64)
//       32     -  payload:
//                   uint64 length of the TOML text, then the text (io::to_toml of the Params)
//                   int64 step
//                   uint64 n_boids, uint64 n_nodes
//                   float64 arrays x, y, vx, vy (n_boids each), nx, ny, ux, uy (n_nodes each)
//                   uint64 n_samples, uint64 n_modes (m_max + 1, the same for every sample)
//                   per sample: int64 step, float64 t, the Observables (float64 each, in
//                   declaration order, the two integers as int64), float64 cx, cy, then
//                   n_modes amplitudes and n_modes phases, then (version 3) float64
//                   centroid_vx, centroid_vy, node_spin and int64 loop_crossed
// The file ends with the payload. The samples are the run's time series so far, so that a
// restarted run's timeseries.csv and summary are those of the run that did not stop.

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "analysis/classify.hpp"
#include "core/params.hpp"
#include "core/state.hpp"
#include "io/state_csv.hpp"  // FormatError

namespace boidloop::io {

/// The first 8 bytes of every checkpoint.
inline constexpr std::string_view kCheckpointMagic{
    "\x89"
    "BLCK\r\n\x1a",
    8};
inline constexpr std::uint32_t kCheckpointVersion = 3;

struct Checkpoint {
  Params params;
  State state;
  std::vector<ClassifySample> samples;  // the time series up to the state (none in version 1)
};

/// The checkpoint file's bytes. Every sample must have as many modes as the first.
std::string checkpoint_bytes(const Params& p, const State& s,
                             std::span<const ClassifySample> samples = {});

/// Parses checkpoint bytes; `source` names the file in messages. Throws FormatError when the bytes
/// are cut short, corrupt (checksum), of another kind or of an unknown version, and when their
/// contents are not a checkpoint's: a step outside [0, 2^62), particle counts outside the key
/// table's ranges or other than the parameters' n_boids and n_nodes, a non-finite position or
/// velocity, samples whose steps go back or pass the checkpoint's.
Checkpoint parse_checkpoint(std::string_view bytes, const std::string& source);

/// Writes a checkpoint through a temporary name and a rename (write_file_atomic): the file at
/// `path` is either the old one or the new one. Throws EnvironmentError on I/O failure.
void write_checkpoint(const std::string& path, const Params& p, const State& s,
                      std::span<const ClassifySample> samples = {});

/// Reads a checkpoint: a regular file of at most kCheckpointLimit bytes (io/input_limits.hpp),
/// whose header is checked against the file's size before the payload is read. A file that cannot
/// be read throws FormatError too.
Checkpoint read_checkpoint(const std::string& path);

/// The 64-bit FNV-1a hash of `bytes`.
std::uint64_t fnv1a64(std::string_view bytes);

}  // namespace boidloop::io
