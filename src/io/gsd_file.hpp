#pragma once
// The GSD file layer, version 2.0: a 256-byte header, an index block of 32-byte entries (one per
// data chunk, sorted by frame and then name id, ended by the first entry whose location is 0), a
// name list of 0-terminated names, and raw data chunks. All numbers are little-endian.
//
// Writing is append-only and safe against the writing process being killed: a frame's data goes
// to the end of the file first, and only then do its index entries (or, when a block must grow, a
// new header pointing at the grown block) become visible. A writer killed at any point leaves a
// file that holds every frame whose end_frame() returned, and nothing of the frame in progress.
//
// Reading checks every header field and index entry against the file before any data is read, and
// reads only a regular file of at most kGsdLimit bytes (io/input_limits.hpp); the index and the
// name list are read piece by piece up to their end markers, and a chunk of more than
// kGsdChunkLimit bytes is never read into memory. Frames must count up from 0 without gaps (every
// frame has a chunk). Frames at the end whose data lies past the end of the file (the file was cut
// short) are not counted and are reported by incomplete_frames(); any other inconsistency throws
// FormatError.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "io/state_csv.hpp"  // FormatError

namespace boidloop::io {

/// Data types of GSD chunks, with their type ids in the file.
enum class GsdType : std::uint8_t {
  uint8 = 1,
  uint16 = 2,
  uint32 = 3,
  uint64 = 4,
  int8 = 5,
  int16 = 6,
  int32 = 7,
  int64 = 8,
  float32 = 9,
  float64 = 10,
  character = 11,
};

/// What a file seems to be, from its first bytes (at least 64 where it has them), for messages:
/// "it is a PNG image", "it is text starting '...'", "it is empty", ...
std::string describe_file_start(std::string_view head);

/// The binary format that `head` (a file's first bytes) starts like, as "a GSD file", "a PNG
/// image", "a boidloop checkpoint", ...; "" for none known (text, or bytes of no known kind).
std::string_view binary_format(std::string_view head);

/// Bytes per element of `type`, or 0 for an id that is not a GSD type.
std::size_t gsd_type_size(std::uint8_t type);

/// A packed version number: major in the high 16 bits, minor in the low 16.
constexpr std::uint32_t gsd_version(std::uint32_t major, std::uint32_t minor) {
  return (major << 16) | (minor & 0xffffu);
}

/// One data chunk of a frame: an N x M array of `type`, stored at `location`.
struct GsdChunkInfo {
  std::uint64_t frame = 0;
  std::uint64_t n = 0;
  std::uint32_t m = 0;
  GsdType type = GsdType::uint8;
  std::uint16_t id = 0;  // index into the name list
  std::uint64_t location = 0;

  std::uint64_t bytes() const { return n * m * gsd_type_size(static_cast<std::uint8_t>(type)); }
};

/// Creates or appends to a GSD file. Chunks written with write_chunk() belong to the current
/// frame, which end_frame() commits. Throws std::runtime_error (naming the file) on I/O failure,
/// FormatError when a file to append to is not a usable GSD file, std::invalid_argument on bad
/// chunk arguments.
class GsdFileWriter {
 public:
  /// Creates `path` (replacing any file there) with the given header strings (each at most 63
  /// bytes), or with `append` opens an existing file, whose schema must be `schema`, and adds
  /// frames after its last one.
  GsdFileWriter(const std::string& path, bool append, std::string_view application,
                std::string_view schema, std::uint32_t schema_version);
  GsdFileWriter(const GsdFileWriter&) = delete;
  GsdFileWriter& operator=(const GsdFileWriter&) = delete;
  ~GsdFileWriter();

  /// Adds a chunk to the current frame: `n` x `m` elements (both at least 1) of `type`, given as n
  /// * m * size little-endian bytes. The name must be non-empty, without 0 bytes, and new in this
  /// frame.
  void write_chunk(std::string_view name, GsdType type, std::uint64_t n, std::uint32_t m,
                   std::string_view data);

  /// Writes the current frame's chunks and commits them; at least one chunk must be pending.
  void end_frame();

  /// Frames committed, those of an appended-to file included.
  std::int64_t n_frames() const { return static_cast<std::int64_t>(frame_); }

  const std::string& path() const { return path_; }

  /// Asks the system to put everything written so far on disk (fdatasync).
  void flush();

  /// Closes the file; chunks not committed by end_frame() are dropped. Idempotent.
  void close();

 private:
  struct Pending {
    std::uint16_t id;
    GsdType type;
    std::uint64_t n;
    std::uint32_t m;
    std::string data;
  };

  void create(std::string_view application, std::string_view schema, std::uint32_t schema_version);
  void open_for_append(std::string_view schema);
  std::uint16_t name_id(std::string_view name);
  void write_at(std::uint64_t offset, std::string_view bytes);
  std::string read_at(std::uint64_t offset, std::size_t size) const;
  std::string header_bytes() const;

  std::string path_;
  int fd_ = -1;
  std::uint64_t file_end_ = 0;
  std::uint64_t frame_ = 0;

  std::uint64_t index_location_ = 0;
  std::uint64_t index_allocated_ = 0;  // entries
  std::uint64_t index_used_ = 0;       // entries
  std::uint64_t namelist_location_ = 0;
  std::uint64_t namelist_allocated_ = 0;  // 64-byte segments
  std::uint64_t namelist_used_ = 0;       // bytes of names in the file, terminators included
  std::uint32_t schema_version_ = 0;
  std::string application_, schema_;

  std::vector<std::string> names_;
  std::size_t names_in_file_ = 0;
  std::unordered_map<std::string, std::uint16_t> ids_;
  std::vector<Pending> pending_;
};

/// Reads a GSD file. The file stays open; reads of chunk data go to the file each time.
class GsdFileReader {
 public:
  /// Opens and checks `path`; throws FormatError naming it when it is not a readable GSD 2.x file.
  explicit GsdFileReader(const std::string& path);
  GsdFileReader(GsdFileReader&& other) noexcept;
  GsdFileReader& operator=(GsdFileReader&& other) noexcept;
  GsdFileReader(const GsdFileReader&) = delete;
  GsdFileReader& operator=(const GsdFileReader&) = delete;
  ~GsdFileReader();

  const std::string& path() const { return path_; }
  const std::string& application() const { return application_; }
  const std::string& schema() const { return schema_; }
  std::uint32_t schema_version() const { return schema_version_; }
  std::uint32_t file_version() const { return file_version_; }

  /// Complete frames: those whose every chunk lies inside the file.
  std::int64_t n_frames() const { return n_frames_; }

  /// Frames at the end of the index left out because the file ends before their data.
  std::int64_t incomplete_frames() const { return incomplete_frames_; }

  /// Every name in the name list, in id order.
  const std::vector<std::string>& chunk_names() const { return names_; }

  /// The chunk `name` of `frame`, or nullptr when that frame has none. `frame` must be in
  /// [0, n_frames()); otherwise FormatError.
  const GsdChunkInfo* find(std::int64_t frame, std::string_view name) const;

  /// The name of a chunk.
  const std::string& name_of(const GsdChunkInfo& chunk) const { return names_.at(chunk.id); }

  /// Every chunk of `frame`, in name id order.
  std::vector<const GsdChunkInfo*> chunks(std::int64_t frame) const;

  /// The chunk's bytes as stored (little-endian).
  std::string read_raw(const GsdChunkInfo& chunk) const;

  /// The chunk's N * M elements as doubles, row by row; any numeric type is converted (exactly for
  /// float32, float64 and integers below 2^53).
  std::vector<double> read_doubles(const GsdChunkInfo& chunk) const;

  /// The N * M elements of an integer chunk; FormatError for other types or a uint64 above 2^63.
  std::vector<std::int64_t> read_integers(const GsdChunkInfo& chunk) const;

  /// The rows of an int8, uint8 or character chunk as strings, each up to its first 0 byte.
  std::vector<std::string> read_strings(const GsdChunkInfo& chunk) const;

  /// Throws FormatError naming the file and the chunk: "<path>: frame F, chunk 'name': what".
  [[noreturn]] void fail_chunk(const GsdChunkInfo& chunk, const std::string& what) const;

 private:
  void check_frame(std::int64_t frame) const;

  std::string path_;
  int fd_ = -1;
  std::string application_, schema_;
  std::uint32_t schema_version_ = 0, file_version_ = 0;
  std::vector<std::string> names_;
  std::unordered_map<std::string, std::uint16_t> ids_;
  std::vector<GsdChunkInfo> entries_;  // sorted by frame, then id; complete frames only
  std::int64_t n_frames_ = 0;
  std::int64_t incomplete_frames_ = 0;
};

}  // namespace boidloop::io
