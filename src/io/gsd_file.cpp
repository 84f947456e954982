#include "io/gsd_file.hpp"

#include "core/errors.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cerrno>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <type_traits>
#include <utility>

#include "io/checkpoint.hpp"
#include "io/fd.hpp"
#include "io/input_limits.hpp"
#include "io/text_file.hpp"

namespace boidloop::io {

namespace {

constexpr std::uint64_t kMagic = 0x65DF65DF65DF65DFull;
constexpr std::uint64_t kHeaderSize = 256;
constexpr std::uint64_t kEntrySize = 32;
constexpr std::uint64_t kNameSegment = 64;
constexpr std::uint64_t kInitialIndexEntries = 128;
constexpr std::uint64_t kInitialNameSegments = 16;
constexpr std::size_t kHeaderStringSize = 64;
constexpr std::uint32_t kFileVersion = gsd_version(2, 0);

// Little-endian encoding, independent of the host's byte order.
template <class T>
void put_le(std::string& out, T value) {
  for (std::size_t i = 0; i < sizeof(T); ++i)
    out.push_back(static_cast<char>(static_cast<unsigned char>(value >> (8 * i))));
}

template <class T>
T get_le(const char* p) {
  T value = 0;
  for (std::size_t i = 0; i < sizeof(T); ++i)
    value |= static_cast<T>(static_cast<T>(static_cast<unsigned char>(p[i])) << (8 * i));
  return value;
}

void put_string(std::string& out, std::string_view s, std::size_t field) {
  std::string padded(field, '\0');
  std::copy_n(s.data(), std::min(s.size(), field - 1), padded.data());
  out += padded;
}

std::string get_string(const char* p, std::size_t field) {
  std::size_t n = 0;
  while (n < field && p[n] != '\0') ++n;
  return std::string(p, n);
}

bool checked_mul(std::uint64_t a, std::uint64_t b, std::uint64_t& out) {
  return !__builtin_mul_overflow(a, b, &out);
}

bool checked_add(std::uint64_t a, std::uint64_t b, std::uint64_t& out) {
  return !__builtin_add_overflow(a, b, &out);
}

std::string system_reason() {
  return std::strerror(errno);
}

std::string hex_bytes(std::string_view bytes) {
  static constexpr char kDigits[] = "0123456789abcdef";
  std::string out;
  for (const char c : bytes) {
    const auto b = static_cast<unsigned char>(c);
    if (!out.empty()) out += ' ';
    out += kDigits[b >> 4];
    out += kDigits[b & 15];
  }
  return out;
}

}  // namespace

std::string_view binary_format(std::string_view head) {
  const auto starts = [&](std::string_view sig) { return head.substr(0, sig.size()) == sig; };
  if (starts("\x89PNG\r\n\x1a\n")) return "a PNG image";
  if (starts(kCheckpointMagic)) return "a boidloop checkpoint";
  if (head.size() >= 8 && get_le<std::uint64_t>(head.data()) == kMagic) return "a GSD file";
  if (starts("%PDF")) return "a PDF document";
  if (starts("\x1f\x8b")) return "gzip-compressed data";
  if (starts("PK\x03\x04")) return "a zip archive";
  if (starts("GIF8")) return "a GIF image";
  if (starts("\xff\xd8\xff")) return "a JPEG image";
  if (starts("\x89HDF")) return "an HDF5 file";
  if (starts("\x7f"
             "ELF"))
    return "an executable (ELF)";
  return {};
}

std::string describe_file_start(std::string_view head) {
  if (head.empty()) return "it is empty";
  if (head.substr(0, kCheckpointMagic.size()) == kCheckpointMagic)
    return "it is a boidloop checkpoint, not a trajectory";
  if (const std::string_view format = binary_format(head); !format.empty()) {
    std::string out = "it is ";
    out += format;
    return out;
  }
  const std::string_view probe = head.substr(0, 64);
  const bool text = std::all_of(probe.begin(), probe.end(), [](char c) {
    const auto b = static_cast<unsigned char>(c);
    return b == '\t' || b == '\n' || b == '\r' || (b >= 0x20 && b < 0x7f) || b >= 0x80;
  });
  if (text) {
    std::string line(probe.substr(0, probe.find_first_of("\r\n")));
    if (line.size() > 40) line = line.substr(0, 40) + "...";
    return "it is text starting '" + line + "'";
  }
  return "it starts with bytes " + hex_bytes(head.substr(0, 8));
}

namespace {

std::string range_text(std::uint64_t begin, std::uint64_t end) {
  return "bytes " + std::to_string(begin) + " to " + std::to_string(end);
}

// Everything a reader or an appending writer needs to know about a file.
struct Layout {
  std::uint64_t file_size = 0;
  std::uint64_t index_location = 0, index_allocated = 0;
  std::uint64_t namelist_location = 0, namelist_allocated = 0;
  std::uint32_t schema_version = 0, file_version = 0;
  std::string application, schema;
  std::vector<std::string> names;
  std::uint64_t namelist_used = 0;
  std::uint64_t index_used = 0;         // entries before the first empty one
  std::vector<GsdChunkInfo> entries;    // of complete frames, in file order
  std::uint64_t n_frames = 0;           // complete frames
  std::uint64_t incomplete_frames = 0;  // frames at the end whose data is past the end of the file
};

Layout load(int fd, const std::string& path) {
  const auto fail = [&](const std::string& what) -> void { throw FormatError(path + ": " + what); };
  Layout L;
  struct stat st {};
  if (::fstat(fd, &st) != 0) fail("cannot read: " + system_reason());
  if (S_ISDIR(st.st_mode)) fail("it is a directory, not a GSD file");
  if (!S_ISREG(st.st_mode)) fail("it is not a regular file (only regular files are read)");
  L.file_size = static_cast<std::uint64_t>(st.st_size);
  if (L.file_size > kGsdLimit) fail(too_large(L.file_size, kGsdLimit, "GSD file"));

  std::string header(static_cast<std::size_t>(std::min(L.file_size, kHeaderSize)), '\0');
  if (!read_exactly(fd, header.data(), header.size(), 0))
    fail("cannot read the header: " + (errno ? system_reason() : std::string("file changed")));
  if (header.size() < 8 || get_le<std::uint64_t>(header.data()) != kMagic)
    fail("not a GSD file (no GSD magic number at the start; " + describe_file_start(header) + ")");
  if (header.size() < kHeaderSize)
    fail("truncated: the file has " + std::to_string(L.file_size) +
         " bytes, fewer than the 256 of a GSD header");

  const char* h = header.data();
  L.index_location = get_le<std::uint64_t>(h + 8);
  L.index_allocated = get_le<std::uint64_t>(h + 16);
  L.namelist_location = get_le<std::uint64_t>(h + 24);
  L.namelist_allocated = get_le<std::uint64_t>(h + 32);
  L.schema_version = get_le<std::uint32_t>(h + 40);
  L.file_version = get_le<std::uint32_t>(h + 44);
  L.application = get_string(h + 48, kHeaderStringSize);
  L.schema = get_string(h + 112, kHeaderStringSize);

  if ((L.file_version >> 16) != 2)
    fail("GSD file layer version " + std::to_string(L.file_version >> 16) + "." +
         std::to_string(L.file_version & 0xffffu) + " is not supported (only 2.x is)");

  // A block [location, location + count * unit) must lie after the header and inside the file.
  const auto check_block = [&](const char* what, std::uint64_t location, std::uint64_t count,
                               std::uint64_t unit) -> std::uint64_t {
    std::uint64_t bytes = 0, end = 0;
    if (!checked_mul(count, unit, bytes) || !checked_add(location, bytes, end))
      fail(std::string("corrupt header: the ") + what + " block size overflows");
    if (location < kHeaderSize)
      fail(std::string("corrupt header: the ") + what + " block at byte " +
           std::to_string(location) + " overlaps the header");
    if (end > L.file_size)
      fail(std::string("truncated or corrupt: the ") + what + " block (" +
           range_text(location, end) + ") extends past the end of the file (" +
           std::to_string(L.file_size) + " bytes)");
    return bytes;
  };
  const std::uint64_t namelist_bytes =
      check_block("name list", L.namelist_location, L.namelist_allocated, kNameSegment);
  check_block("index", L.index_location, L.index_allocated, kEntrySize);

  // The name list, piece by piece up to the empty name that ends it: a header may announce a
  // block as large as the file, most of it unused.
  constexpr std::uint64_t kPiece = 64 * kKiB;
  {
    std::string bytes;      // read so far
    std::size_t start = 0;  // of the next name
    bool ended = false;
    for (std::uint64_t offset = 0; offset < namelist_bytes;) {
      const std::uint64_t n = std::min(kPiece, namelist_bytes - offset);
      const std::size_t old_size = bytes.size();
      bytes.resize(old_size + static_cast<std::size_t>(n));
      if (!read_exactly(fd, bytes.data() + old_size, static_cast<std::size_t>(n),
                        L.namelist_location + offset))
        fail("cannot read the name list: " +
             (errno ? system_reason() : std::string("file changed")));
      offset += n;
      while (start < bytes.size()) {
        if (bytes[start] == '\0') {
          ended = true;
          break;
        }
        const std::size_t end = bytes.find('\0', start);
        if (end == std::string::npos && offset < namelist_bytes) break;  // the rest comes next
        const std::size_t stop = end == std::string::npos ? bytes.size() : end;
        if (stop - start > kGsdNameLimit)
          fail("corrupt name list: name " + std::to_string(L.names.size()) + " has " +
               std::to_string(stop - start) + " bytes, more than the " +
               describe_size(kGsdNameLimit) + " of a name");
        L.names.push_back(bytes.substr(start, stop - start));
        if (L.names.size() > 0xffff) fail("corrupt name list: more than 65535 names");
        start = std::min(stop + 1, bytes.size());
      }
      if (ended) break;
      if (bytes.size() - start > kGsdNameLimit)
        fail("corrupt name list: name " + std::to_string(L.names.size()) +
             " runs on for more than the " + describe_size(kGsdNameLimit) + " of a name");
      if (bytes.size() > kGsdNameListLimit)
        fail("corrupt name list: its names run on past " + describe_size(kGsdNameListLimit));
    }
    L.namelist_used = start;
  }

  // The index, piece by piece up to its first empty entry, for the same reason.
  constexpr std::uint64_t kPieceEntries = kPiece / kEntrySize;
  std::string index;
  std::vector<GsdChunkInfo> all;
  std::vector<bool> inside;
  for (std::uint64_t i = 0; i < L.index_allocated; ++i) {
    if (i % kPieceEntries == 0) {
      const std::uint64_t n = std::min(kPieceEntries, L.index_allocated - i);
      index.resize(static_cast<std::size_t>(n * kEntrySize));
      if (!read_exactly(fd, index.data(), index.size(), L.index_location + i * kEntrySize))
        fail("cannot read the index: " + (errno ? system_reason() : std::string("file changed")));
    }
    const char* e = index.data() + (i % kPieceEntries) * kEntrySize;
    GsdChunkInfo c;
    c.frame = get_le<std::uint64_t>(e);
    c.n = get_le<std::uint64_t>(e + 8);
    c.location = get_le<std::uint64_t>(e + 16);
    c.m = get_le<std::uint32_t>(e + 24);
    c.id = get_le<std::uint16_t>(e + 28);
    const auto type = static_cast<std::uint8_t>(e[30]);
    if (c.location == 0) break;
    const std::string which = "corrupt index entry " + std::to_string(i) + " (frame " +
                              std::to_string(c.frame) + ", name id " + std::to_string(c.id) + ")";
    if (gsd_type_size(type) == 0)
      fail(which + ": unknown data type " + std::to_string(static_cast<int>(type)));
    c.type = static_cast<GsdType>(type);
    if (c.id >= L.names.size())
      fail(which + ": the name list has only " + std::to_string(L.names.size()) + " names");
    if (c.m == 0) fail(which + ": a chunk has at least one column");
    // Frames count up from 0 without gaps: every frame has at least one chunk.
    if (all.empty() && c.frame != 0)
      fail(which + ": the first frame is " + std::to_string(c.frame) + ", not 0");
    if (!all.empty() && c.frame < all.back().frame)
      fail(which + ": frames out of order (after frame " + std::to_string(all.back().frame) + ")");
    if (!all.empty() && c.frame > all.back().frame + 1)
      fail(which + ": the frame number jumps from " + std::to_string(all.back().frame));
    std::uint64_t bytes = 0, end = 0;
    if (!checked_mul(c.n, c.m, bytes) || !checked_mul(bytes, gsd_type_size(type), bytes) ||
        !checked_add(c.location, bytes, end))
      fail(which + ": chunk size overflows");
    if (c.location < kHeaderSize) fail(which + ": data location points into the header");
    all.push_back(c);
    inside.push_back(end <= L.file_size);
  }
  L.index_used = all.size();

  // Frames whose data is past the end of the file: a file cut short loses a run of frames at the
  // end. An entry outside the file followed by a later frame inside it is corruption.
  std::uint64_t first_outside = std::numeric_limits<std::uint64_t>::max();
  std::size_t first_outside_entry = 0;
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (!inside[i] && all[i].frame < first_outside) {
      first_outside = all[i].frame;
      first_outside_entry = i;
    }
  }
  const std::uint64_t frames_in_index = all.empty() ? 0 : all.back().frame + 1;
  if (first_outside != std::numeric_limits<std::uint64_t>::max()) {
    for (std::size_t i = 0; i < all.size(); ++i) {
      if (inside[i] && all[i].frame > first_outside) {
        const GsdChunkInfo& bad = all[first_outside_entry];
        fail("corrupt index entry " + std::to_string(first_outside_entry) + " (frame " +
             std::to_string(bad.frame) + ", chunk " + quote_value(L.names[bad.id]) +
             "): its data (" + range_text(bad.location, bad.location + bad.bytes()) +
             ") lies outside the file (" + std::to_string(L.file_size) + " bytes)");
      }
    }
    L.n_frames = first_outside;
    L.incomplete_frames = frames_in_index - first_outside;
  } else {
    L.n_frames = frames_in_index;
  }
  for (const GsdChunkInfo& c : all)
    if (c.frame < L.n_frames) L.entries.push_back(c);
  return L;
}

// Files opened for writing never follow a link planted at their name (O_NOFOLLOW); inputs may.
int open_file(const std::string& path, int flags) {
  if ((flags & O_ACCMODE) != O_RDONLY) flags |= O_NOFOLLOW;
  int fd = -1;
  do {
    fd = ::open(path.c_str(), flags | O_CLOEXEC, 0644);
  } while (fd < 0 && errno == EINTR);
  return fd;
}

}  // namespace

std::size_t gsd_type_size(std::uint8_t type) {
  switch (static_cast<GsdType>(type)) {
    case GsdType::uint8:
    case GsdType::int8:
    case GsdType::character:
      return 1;
    case GsdType::uint16:
    case GsdType::int16:
      return 2;
    case GsdType::uint32:
    case GsdType::int32:
    case GsdType::float32:
      return 4;
    case GsdType::uint64:
    case GsdType::int64:
    case GsdType::float64:
      return 8;
  }
  return 0;
}

// ---------------------------------------------------------------------------------------------
// Writer

GsdFileWriter::GsdFileWriter(const std::string& path, bool append, std::string_view application,
                             std::string_view schema, std::uint32_t schema_version)
    : path_(path) {
  if (append)
    open_for_append(schema);
  else
    create(application, schema, schema_version);
}

GsdFileWriter::~GsdFileWriter() {
  close_fd(fd_);
}

void GsdFileWriter::create(std::string_view application, std::string_view schema,
                           std::uint32_t schema_version) {
  fd_ = open_file(path_, O_RDWR | O_CREAT | O_TRUNC);
  if (fd_ < 0) throw EnvironmentError("cannot write " + path_ + ": " + system_reason());
  application_ = std::string(application.substr(0, kHeaderStringSize - 1));
  schema_ = std::string(schema.substr(0, kHeaderStringSize - 1));
  schema_version_ = schema_version;
  index_location_ = kHeaderSize;
  index_allocated_ = kInitialIndexEntries;
  namelist_location_ = index_location_ + index_allocated_ * kEntrySize;
  namelist_allocated_ = kInitialNameSegments;
  std::string layout = header_bytes();
  layout.resize(namelist_location_ + namelist_allocated_ * kNameSegment, '\0');
  try {
    write_at(0, layout);
  } catch (...) {
    close_fd(fd_);
    throw;
  }
  file_end_ = layout.size();
}

void GsdFileWriter::open_for_append(std::string_view schema) {
  fd_ = open_file(path_, O_RDWR);
  if (fd_ < 0) throw EnvironmentError("cannot append to " + path_ + ": " + system_reason());
  try {
    Layout L = load(fd_, path_);
    if (L.schema != schema)
      throw FormatError(path_ + ": cannot append: its schema is " + quote_value(L.schema) +
                        ", not '" + std::string(schema) + "'");
    if (L.incomplete_frames > 0)
      throw FormatError(path_ + ": cannot append: the file is cut short (its last " +
                        std::to_string(L.incomplete_frames) + " frame(s) are incomplete)");
    file_end_ = L.file_size;
    frame_ = L.n_frames;
    index_location_ = L.index_location;
    index_allocated_ = L.index_allocated;
    index_used_ = L.index_used;
    namelist_location_ = L.namelist_location;
    namelist_allocated_ = L.namelist_allocated;
    namelist_used_ = L.namelist_used;
    schema_version_ = L.schema_version;
    application_ = L.application;
    schema_ = L.schema;
    names_ = std::move(L.names);
    names_in_file_ = names_.size();
    for (std::size_t i = 0; i < names_.size(); ++i)
      ids_.emplace(names_[i], static_cast<std::uint16_t>(i));
  } catch (...) {
    close_fd(fd_);
    throw;
  }
}

std::string GsdFileWriter::header_bytes() const {
  std::string h;
  put_le<std::uint64_t>(h, kMagic);
  put_le<std::uint64_t>(h, index_location_);
  put_le<std::uint64_t>(h, index_allocated_);
  put_le<std::uint64_t>(h, namelist_location_);
  put_le<std::uint64_t>(h, namelist_allocated_);
  put_le<std::uint32_t>(h, schema_version_);
  put_le<std::uint32_t>(h, kFileVersion);
  put_string(h, application_, kHeaderStringSize);
  put_string(h, schema_, kHeaderStringSize);
  h.resize(kHeaderSize, '\0');
  return h;
}

void GsdFileWriter::write_at(std::uint64_t offset, std::string_view bytes) {
  const char* p = bytes.data();
  std::size_t left = bytes.size();
  while (left > 0) {
    const ssize_t w = ::pwrite(fd_, p, left, static_cast<off_t>(offset));
    if (w < 0) {
      if (errno == EINTR) continue;
      throw EnvironmentError("cannot write " + path_ + ": " + system_reason());
    }
    p += w;
    left -= static_cast<std::size_t>(w);
    offset += static_cast<std::uint64_t>(w);
  }
}

std::string GsdFileWriter::read_at(std::uint64_t offset, std::size_t size) const {
  std::string out(size, '\0');
  if (!read_exactly(fd_, out.data(), size, offset))
    throw EnvironmentError("cannot read back " + path_ + ": " +
                           (errno ? system_reason() : std::string("file changed")));
  return out;
}

std::uint16_t GsdFileWriter::name_id(std::string_view name) {
  const auto it = ids_.find(std::string(name));
  if (it != ids_.end()) return it->second;
  if (names_.size() >= 0xffff) throw std::invalid_argument(path_ + ": more than 65535 chunk names");
  const auto id = static_cast<std::uint16_t>(names_.size());
  names_.emplace_back(name);
  ids_.emplace(names_.back(), id);
  return id;
}

void GsdFileWriter::write_chunk(std::string_view name, GsdType type, std::uint64_t n,
                                std::uint32_t m, std::string_view data) {
  if (fd_ < 0) throw std::logic_error(path_ + ": write_chunk on a closed GSD file");
  const std::string label = path_ + ": chunk '" + std::string(name) + "': ";
  if (name.empty() || name.find('\0') != std::string_view::npos)
    throw std::invalid_argument(path_ + ": a chunk name must be non-empty without 0 bytes");
  const std::size_t size = gsd_type_size(static_cast<std::uint8_t>(type));
  if (size == 0) throw std::invalid_argument(label + "unknown type");
  if (n == 0 || m == 0) throw std::invalid_argument(label + "a chunk has at least one element");
  std::uint64_t bytes = 0;
  if (!checked_mul(n, m, bytes) || !checked_mul(bytes, size, bytes) || bytes != data.size())
    throw std::invalid_argument(label + "data has " + std::to_string(data.size()) +
                                " bytes, not N * M * size");
  const auto it = ids_.find(std::string(name));
  if (it != ids_.end())
    for (const Pending& p : pending_)
      if (p.id == it->second) throw std::invalid_argument(label + "written twice in one frame");
  pending_.push_back(Pending{name_id(name), type, n, m, std::string(data)});
}

void GsdFileWriter::end_frame() {
  if (fd_ < 0) throw std::logic_error(path_ + ": end_frame on a closed GSD file");
  if (pending_.empty()) throw std::logic_error(path_ + ": end_frame with no chunks");
  try {
    std::stable_sort(pending_.begin(), pending_.end(),
                     [](const Pending& a, const Pending& b) { return a.id < b.id; });
    bool header_changed = false;

    // 1. New names, in place when they fit, else in a grown name list at the end.
    if (names_in_file_ < names_.size()) {
      std::string fresh;
      for (std::size_t i = names_in_file_; i < names_.size(); ++i) {
        fresh += names_[i];
        fresh += '\0';
      }
      const std::uint64_t need = namelist_used_ + fresh.size() + 1;  // + the end marker
      if (need <= namelist_allocated_ * kNameSegment) {
        write_at(namelist_location_ + namelist_used_, fresh);
      } else {
        const std::uint64_t segments =
            std::max(2 * namelist_allocated_, (need + kNameSegment - 1) / kNameSegment);
        std::string block;
        for (std::size_t i = 0; i < names_in_file_; ++i) {
          block += names_[i];
          block += '\0';
        }
        block += fresh;
        block.resize(segments * kNameSegment, '\0');
        write_at(file_end_, block);
        namelist_location_ = file_end_;
        namelist_allocated_ = segments;
        file_end_ += block.size();
        header_changed = true;
      }
      namelist_used_ += fresh.size();
      names_in_file_ = names_.size();
    }

    // 2. The data, in one piece at the end of the file.
    std::string data, entries;
    std::uint64_t location = file_end_;
    for (const Pending& p : pending_) {
      put_le<std::uint64_t>(entries, frame_);
      put_le<std::uint64_t>(entries, p.n);
      put_le<std::uint64_t>(entries, location);
      put_le<std::uint32_t>(entries, p.m);
      put_le<std::uint16_t>(entries, p.id);
      put_le<std::uint8_t>(entries, static_cast<std::uint8_t>(p.type));
      put_le<std::uint8_t>(entries, 0);
      data += p.data;
      location += p.data.size();
    }
    if (!data.empty()) write_at(file_end_, data);
    file_end_ += data.size();

    // 3. The index entries: they commit the frame (or the header does, when the index grows).
    const std::uint64_t k = pending_.size();
    if (index_used_ + k <= index_allocated_) {
      if (header_changed) write_at(0, header_bytes());
      write_at(index_location_ + index_used_ * kEntrySize, entries);
    } else {
      const std::uint64_t capacity =
          std::max({2 * index_allocated_, index_used_ + k, kInitialIndexEntries});
      std::string block =
          read_at(index_location_, static_cast<std::size_t>(index_used_ * kEntrySize));
      block += entries;
      block.resize(static_cast<std::size_t>(capacity * kEntrySize), '\0');
      write_at(file_end_, block);
      index_location_ = file_end_;
      index_allocated_ = capacity;
      file_end_ += block.size();
      write_at(0, header_bytes());
    }
    index_used_ += k;
    ++frame_;
    pending_.clear();
  } catch (...) {
    pending_.clear();
    close_fd(fd_);
    throw;
  }
}

void GsdFileWriter::flush() {
  if (fd_ < 0) return;
  if (::fdatasync(fd_) != 0 && errno != EINVAL && errno != EROFS)
    throw EnvironmentError("cannot write " + path_ + ": " + system_reason());
}

void GsdFileWriter::close() {
  pending_.clear();
  if (fd_ < 0) return;
  const int fd = std::exchange(fd_, -1);
  if (::close(fd) != 0 && errno != EINTR)
    throw EnvironmentError("cannot write " + path_ + ": " + system_reason());
}

// ---------------------------------------------------------------------------------------------
// Reader

GsdFileReader::GsdFileReader(const std::string& path) : path_(path) {
  {
    InputFile in(path, "GSD file", kGsdLimit);  // never waits on a FIFO
    if (!in.error().empty())
      throw FormatError(path + ": " + (in.refused() ? "" : "cannot read: ") + in.error());
    fd_ = in.release();
  }
  try {
    Layout L = load(fd_, path);
    application_ = std::move(L.application);
    schema_ = std::move(L.schema);
    schema_version_ = L.schema_version;
    file_version_ = L.file_version;
    names_ = std::move(L.names);
    for (std::size_t i = 0; i < names_.size(); ++i)
      ids_.emplace(names_[i], static_cast<std::uint16_t>(i));
    entries_ = std::move(L.entries);
    std::stable_sort(entries_.begin(), entries_.end(),
                     [](const GsdChunkInfo& a, const GsdChunkInfo& b) {
                       return a.frame != b.frame ? a.frame < b.frame : a.id < b.id;
                     });
    for (std::size_t i = 1; i < entries_.size(); ++i)
      if (entries_[i].frame == entries_[i - 1].frame && entries_[i].id == entries_[i - 1].id)
        throw FormatError(path + ": corrupt index: frame " + std::to_string(entries_[i].frame) +
                          " has chunk " + quote_value(names_[entries_[i].id]) + " twice");
    n_frames_ = static_cast<std::int64_t>(L.n_frames);
    incomplete_frames_ = static_cast<std::int64_t>(L.incomplete_frames);
  } catch (...) {
    close_fd(fd_);
    throw;
  }
}

GsdFileReader::GsdFileReader(GsdFileReader&& other) noexcept
    : path_(std::move(other.path_)),
      fd_(std::exchange(other.fd_, -1)),
      application_(std::move(other.application_)),
      schema_(std::move(other.schema_)),
      schema_version_(other.schema_version_),
      file_version_(other.file_version_),
      names_(std::move(other.names_)),
      ids_(std::move(other.ids_)),
      entries_(std::move(other.entries_)),
      n_frames_(other.n_frames_),
      incomplete_frames_(other.incomplete_frames_) {}

GsdFileReader& GsdFileReader::operator=(GsdFileReader&& other) noexcept {
  if (this != &other) {
    close_fd(fd_);
    path_ = std::move(other.path_);
    fd_ = std::exchange(other.fd_, -1);
    application_ = std::move(other.application_);
    schema_ = std::move(other.schema_);
    schema_version_ = other.schema_version_;
    file_version_ = other.file_version_;
    names_ = std::move(other.names_);
    ids_ = std::move(other.ids_);
    entries_ = std::move(other.entries_);
    n_frames_ = other.n_frames_;
    incomplete_frames_ = other.incomplete_frames_;
  }
  return *this;
}

GsdFileReader::~GsdFileReader() {
  close_fd(fd_);
}

void GsdFileReader::check_frame(std::int64_t frame) const {
  if (frame >= 0 && frame < n_frames_) return;
  std::string what = path_ + ": frame " + std::to_string(frame) +
                     " is out of range: the file has " + std::to_string(n_frames_) +
                     (n_frames_ == 1 ? " frame" : " frames");
  if (incomplete_frames_ > 0)
    what += " (and " + std::to_string(incomplete_frames_) +
            " incomplete at the end: the file is cut short)";
  throw FormatError(what);
}

const GsdChunkInfo* GsdFileReader::find(std::int64_t frame, std::string_view name) const {
  check_frame(frame);
  const auto id = ids_.find(std::string(name));
  if (id == ids_.end()) return nullptr;
  const auto f = static_cast<std::uint64_t>(frame);
  const auto it = std::lower_bound(
      entries_.begin(), entries_.end(), std::pair{f, id->second},
      [](const GsdChunkInfo& e, const std::pair<std::uint64_t, std::uint16_t>& key) {
        return e.frame != key.first ? e.frame < key.first : e.id < key.second;
      });
  if (it == entries_.end() || it->frame != f || it->id != id->second) return nullptr;
  return &*it;
}

std::vector<const GsdChunkInfo*> GsdFileReader::chunks(std::int64_t frame) const {
  check_frame(frame);
  const auto f = static_cast<std::uint64_t>(frame);
  const auto lo =
      std::lower_bound(entries_.begin(), entries_.end(), f,
                       [](const GsdChunkInfo& e, std::uint64_t key) { return e.frame < key; });
  std::vector<const GsdChunkInfo*> out;
  for (auto it = lo; it != entries_.end() && it->frame == f; ++it) out.push_back(&*it);
  return out;
}

void GsdFileReader::fail_chunk(const GsdChunkInfo& chunk, const std::string& what) const {
  throw FormatError(path_ + ": frame " + std::to_string(chunk.frame) + ", chunk " +
                    quote_value(name_of(chunk)) + ": " + what);
}

std::string GsdFileReader::read_raw(const GsdChunkInfo& chunk) const {
  if (chunk.bytes() > kGsdChunkLimit)
    fail_chunk(chunk, std::to_string(chunk.n) + " x " + std::to_string(chunk.m) + " values: " +
                          too_large(chunk.bytes(), kGsdChunkLimit, "chunk read into memory"));
  std::string out(static_cast<std::size_t>(chunk.bytes()), '\0');
  if (!read_exactly(fd_, out.data(), out.size(), chunk.location))
    fail_chunk(chunk, "cannot read its data: " +
                          (errno ? system_reason() : std::string("the file got shorter")));
  return out;
}

namespace {

// Calls f(i, v) for each element of a chunk's data, v of the type the chunk stores.
template <class F>
void decode_each(GsdType type, const char* p, std::size_t count, F&& f) {
  for (std::size_t i = 0; i < count; ++i) {
    switch (type) {
      case GsdType::uint8:
      case GsdType::character:
        f(i, get_le<std::uint8_t>(p + i));
        break;
      case GsdType::int8:
        f(i, static_cast<std::int8_t>(get_le<std::uint8_t>(p + i)));
        break;
      case GsdType::uint16:
        f(i, get_le<std::uint16_t>(p + 2 * i));
        break;
      case GsdType::int16:
        f(i, static_cast<std::int16_t>(get_le<std::uint16_t>(p + 2 * i)));
        break;
      case GsdType::uint32:
        f(i, get_le<std::uint32_t>(p + 4 * i));
        break;
      case GsdType::int32:
        f(i, static_cast<std::int32_t>(get_le<std::uint32_t>(p + 4 * i)));
        break;
      case GsdType::uint64:
        f(i, get_le<std::uint64_t>(p + 8 * i));
        break;
      case GsdType::int64:
        f(i, static_cast<std::int64_t>(get_le<std::uint64_t>(p + 8 * i)));
        break;
      case GsdType::float32:
        f(i, std::bit_cast<float>(get_le<std::uint32_t>(p + 4 * i)));
        break;
      case GsdType::float64:
        f(i, std::bit_cast<double>(get_le<std::uint64_t>(p + 8 * i)));
        break;
    }
  }
}

}  // namespace

std::vector<double> GsdFileReader::read_doubles(const GsdChunkInfo& chunk) const {
  const std::string raw = read_raw(chunk);
  std::vector<double> out(static_cast<std::size_t>(chunk.n * chunk.m));
  decode_each(chunk.type, raw.data(), out.size(),
              [&](std::size_t i, auto v) { out[i] = static_cast<double>(v); });
  return out;
}

std::vector<std::int64_t> GsdFileReader::read_integers(const GsdChunkInfo& chunk) const {
  if (chunk.type == GsdType::float32 || chunk.type == GsdType::float64 ||
      chunk.type == GsdType::character)
    fail_chunk(chunk, "holds no integers");
  const std::string raw = read_raw(chunk);
  std::vector<std::int64_t> out(static_cast<std::size_t>(chunk.n * chunk.m));
  decode_each(chunk.type, raw.data(), out.size(), [&](std::size_t i, auto v) {
    using T = decltype(v);
    if constexpr (std::is_integral_v<T>) {
      if constexpr (std::is_same_v<T, std::uint64_t>) {
        if (v > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max()))
          fail_chunk(chunk, "value " + std::to_string(v) + " is too large");
      }
      out[i] = static_cast<std::int64_t>(v);
    }
  });
  return out;
}

std::vector<std::string> GsdFileReader::read_strings(const GsdChunkInfo& chunk) const {
  if (chunk.type != GsdType::int8 && chunk.type != GsdType::uint8 &&
      chunk.type != GsdType::character)
    fail_chunk(chunk, "holds no text");
  const std::string raw = read_raw(chunk);
  std::vector<std::string> out;
  for (std::uint64_t r = 0; r < chunk.n; ++r)
    out.push_back(get_string(raw.data() + r * chunk.m, chunk.m));
  return out;
}

}  // namespace boidloop::io
