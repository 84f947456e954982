#pragma once
// The most that boidloop reads from a file, one limit per kind of input, all of them here. Every
// reader opens its file without blocking, refuses anything but a regular file (a FIFO, a device,
// a directory), checks the size against its limit before it reserves any memory, and stops at the
// limit when the file grows while it is read. Binary formats also check what their headers announce
// against the file's size before they believe it.

#include <cstddef>
#include <cstdint>

namespace boidloop::io {

inline constexpr std::uint64_t kKiB = std::uint64_t{1} << 10;
inline constexpr std::uint64_t kMiB = kKiB << 10;
inline constexpr std::uint64_t kGiB = kMiB << 10;
inline constexpr std::uint64_t kTiB = kGiB << 10;

/// The most particles a state holds: n_boids and n_nodes are each at most 10^7 in the key table
/// (core/params.cpp; a test checks that the two agree).
inline constexpr std::uint64_t kMaxParticles = 20'000'000;

/// A config file, a sweep file, a summary.json or analysis.json: text written by hand or by a run.
inline constexpr std::uint64_t kTextLimit = 16 * kMiB;

/// A row of a state CSV: "boid" and four numbers of at most 24 characters, 106 bytes with CRLF;
/// the limit leaves room for spaces.
inline constexpr std::uint64_t kStateCsvRowBytes = 128;

/// A state CSV: kMaxParticles rows and a header (about 2.4 GiB).
inline constexpr std::uint64_t kStateCsvLimit = kMaxParticles * kStateCsvRowBytes + kKiB;

/// A checkpoint: its parameters, kMaxParticles particles of 32 bytes and the time series so far.
inline constexpr std::uint64_t kCheckpointLimit = 4 * kGiB;

/// A sweep's own tables (sweep.json, results.csv, results.jsonl) and a run's timeseries.csv.
inline constexpr std::uint64_t kTableLimit = kGiB;

/// A trajectory: frames of up to kMaxParticles particles.
inline constexpr std::uint64_t kGsdLimit = kTiB;
/// One GSD chunk read into memory: kMaxParticles rows of up to four float64 columns (640 MB).
inline constexpr std::uint64_t kGsdChunkLimit = kGiB;
/// A GSD name list: at most 65535 names of at most kGsdNameLimit bytes, and at most this in all.
inline constexpr std::uint64_t kGsdNameListLimit = 16 * kMiB;
inline constexpr std::uint64_t kGsdNameLimit = 4 * kKiB;
/// A table of type names (particles/types): N names of M bytes.
inline constexpr std::uint64_t kGsdTypeTableLimit = 64 * kKiB;

/// The most characters of a value from a file that an error message quotes (io::quote_value).
inline constexpr std::size_t kQuoteLimit = 80;

}  // namespace boidloop::io
