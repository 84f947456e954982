#include "io/gsd_file.hpp"

#include <gtest/gtest.h>

#include "io_test_support.hpp"

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <string_view>
#include <vector>

namespace boidloop::io {
namespace {

namespace fs = std::filesystem;

using testing::Contains;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A new file each time (rewriting a file in place can make the file system flush it to disk).
void spit(const fs::path& p, std::string_view bytes) {
  fs::remove(p);
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

std::string le64(std::uint64_t v) {
  std::string s;
  for (int i = 0; i < 8; ++i) s.push_back(static_cast<char>(v >> (8 * i)));
  return s;
}

// Frame f holds chunk "a" (uint32 f, f+1, f+2 as 3x1), "b/<f % 3>" (float64 2x2), and "c" (int8
// row).
struct Expected {
  std::string name;
  GsdType type;
  std::uint64_t n;
  std::uint32_t m;
  std::string data;
};

std::vector<Expected> frame_chunks(std::uint64_t f) {
  std::string a;
  for (std::uint32_t k = 0; k < 3; ++k) {
    const auto v = static_cast<std::uint32_t>(f + k);
    for (int i = 0; i < 4; ++i) a.push_back(static_cast<char>(v >> (8 * i)));
  }
  std::string b;
  for (int k = 0; k < 4; ++k)
    b += le64(std::bit_cast<std::uint64_t>(0.1 * static_cast<double>(f) + k));
  return {
      {"a", GsdType::uint32, 3, 1, a},
      {"b/" + std::to_string(f % 3), GsdType::float64, 2, 2, b},
      {"c", GsdType::int8, 1, 5, std::string("f") + std::to_string(f % 10) + std::string(3, '\0')}};
}

void write_frames(GsdFileWriter& w, std::uint64_t first, std::uint64_t count) {
  for (std::uint64_t f = first; f < first + count; ++f) {
    for (const Expected& e : frame_chunks(f)) w.write_chunk(e.name, e.type, e.n, e.m, e.data);
    w.end_frame();
  }
}

void expect_frames(const GsdFileReader& r, std::int64_t count) {
  ASSERT_EQ(r.n_frames(), count);
  for (std::int64_t f = 0; f < count; ++f) {
    for (const Expected& e : frame_chunks(static_cast<std::uint64_t>(f))) {
      const GsdChunkInfo* c = r.find(f, e.name);
      ASSERT_NE(c, nullptr) << "frame " << f << " " << e.name;
      EXPECT_EQ(c->type, e.type);
      EXPECT_EQ(c->n, e.n);
      EXPECT_EQ(c->m, e.m);
      EXPECT_EQ(r.read_raw(*c), e.data) << "frame " << f << " " << e.name;
    }
    EXPECT_EQ(r.chunks(f).size(), 3u);
  }
}

class GsdFile : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("boidloop_gsd_file_test_" + std::string(info->name()) +
                                        "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  std::string make(const std::string& name, std::uint64_t frames) const {
    GsdFileWriter w(path(name), false, "test app", "test", gsd_version(1, 2));
    write_frames(w, 0, frames);
    w.close();
    return path(name);
  }

  std::string error_of(const std::string& p) const {
    try {
      GsdFileReader r(p);
    } catch (const FormatError& e) {
      return e.what();
    }
    ADD_FAILURE() << "no error reading " << p;
    return "";
  }

  fs::path dir_;
};

TEST_F(GsdFile, RoundTripsHeaderAndChunks) {
  const auto p = make("a.gsd", 4);
  const GsdFileReader r(p);
  EXPECT_EQ(r.application(), "test app");
  EXPECT_EQ(r.schema(), "test");
  EXPECT_EQ(r.schema_version(), gsd_version(1, 2));
  EXPECT_EQ(r.file_version(), gsd_version(2, 0));
  EXPECT_EQ(r.incomplete_frames(), 0);
  expect_frames(r, 4);
  EXPECT_EQ(r.chunk_names(), (std::vector<std::string>{"a", "b/0", "c", "b/1", "b/2"}));
  EXPECT_EQ(r.find(0, "b/1"), nullptr);
  EXPECT_EQ(r.find(0, "nope"), nullptr);
  EXPECT_EQ(r.read_strings(*r.find(3, "c")), std::vector<std::string>{"f3"});
  EXPECT_EQ(r.read_integers(*r.find(2, "a")), (std::vector<std::int64_t>{2, 3, 4}));
  EXPECT_EQ(r.read_doubles(*r.find(1, "b/1")), (std::vector<double>{0.1, 1.1, 2.1, 3.1}));
}

TEST_F(GsdFile, HeaderLayoutIsGsd20) {
  const std::string bytes = slurp(make("a.gsd", 1));
  ASSERT_GE(bytes.size(), 256u);
  EXPECT_EQ(bytes.substr(0, 8), le64(0x65DF65DF65DF65DFull));
  EXPECT_EQ(bytes.substr(8, 8), le64(256));                    // index right after the header
  EXPECT_EQ(bytes.substr(44, 4), std::string("\0\0\2\0", 4));  // file layer version 2.0
  EXPECT_EQ(bytes.substr(48, 9), std::string("test app\0", 9));
  EXPECT_EQ(bytes.substr(112, 5), std::string("test\0", 5));
}

TEST_F(GsdFile, IndexAndNameListGrow) {
  {
    GsdFileWriter w(path("g.gsd"), false, "app", "test", 0);
    write_frames(w, 0, 100);  // 300 entries: the index of 128 grows twice
    // 200 long names: more than the 1024 bytes first set aside for names.
    for (int k = 0; k < 200; ++k)
      w.write_chunk("extra/a_rather_long_chunk_name_" + std::to_string(k), GsdType::uint8, 1, 1,
                    std::string(1, static_cast<char>(k)));
    w.end_frame();
  }
  const GsdFileReader r(path("g.gsd"));
  ASSERT_EQ(r.n_frames(), 101);
  for (std::int64_t f = 0; f < 100; ++f)
    ASSERT_EQ(r.read_raw(*r.find(f, "a")), frame_chunks(static_cast<std::uint64_t>(f))[0].data);
  for (int k = 0; k < 200; ++k) {
    const auto* c = r.find(100, "extra/a_rather_long_chunk_name_" + std::to_string(k));
    ASSERT_NE(c, nullptr);
    EXPECT_EQ(r.read_raw(*c), std::string(1, static_cast<char>(k)));
  }
}

TEST_F(GsdFile, AppendsFrames) {
  make("a.gsd", 3);
  {
    GsdFileWriter w(path("a.gsd"), true, "ignored", "test", 0);
    EXPECT_EQ(w.n_frames(), 3);
    write_frames(w, 3, 200);
  }
  const GsdFileReader r(path("a.gsd"));
  EXPECT_EQ(r.application(), "test app");
  expect_frames(r, 203);
}

TEST_F(GsdFile, AppendRefusesAnotherSchemaOrACutFile) {
  const auto p = make("a.gsd", 3);
  try {
    GsdFileWriter w(p, true, "app", "hoomd", 0);
    FAIL() << "appended to another schema";
  } catch (const FormatError& e) {
    EXPECT_TRUE(Contains(e.what(), "schema is 'test', not 'hoomd'"));
  }
  std::string bytes = slurp(p);
  bytes.resize(bytes.size() - 1);
  spit(p, bytes);
  try {
    GsdFileWriter w(p, true, "app", "test", 0);
    FAIL() << "appended to a cut file";
  } catch (const FormatError& e) {
    EXPECT_TRUE(Contains(e.what(), "cut short"));
  }
}

TEST_F(GsdFile, UncommittedChunksAndTrailingBytesAreIgnored) {
  const auto p = path("a.gsd");
  {
    GsdFileWriter w(p, false, "app", "test", 0);
    write_frames(w, 0, 2);
    w.write_chunk("a", GsdType::uint8, 1, 1, "x");  // never committed
  }
  {
    std::ofstream out(p, std::ios::binary | std::ios::app);
    out << "half a frame of data from a killed writer";
  }
  expect_frames(GsdFileReader(p), 2);
  {
    GsdFileWriter w(p, true, "app", "test", 0);
    write_frames(w, 2, 2);
  }
  expect_frames(GsdFileReader(p), 4);
}

TEST_F(GsdFile, RejectsBadChunks) {
  GsdFileWriter w(path("a.gsd"), false, "app", "test", 0);
  EXPECT_THROW(w.write_chunk("", GsdType::uint8, 1, 1, "x"), std::invalid_argument);
  EXPECT_THROW(w.write_chunk(std::string("a\0b", 3), GsdType::uint8, 1, 1, "x"),
               std::invalid_argument);
  EXPECT_THROW(w.write_chunk("a", GsdType::uint32, 1, 1, "xyz"), std::invalid_argument);
  EXPECT_THROW(w.write_chunk("a", GsdType::uint8, 0, 1, ""), std::invalid_argument);
  EXPECT_THROW(w.write_chunk("a", GsdType::uint8, 1, 0, ""), std::invalid_argument);
  EXPECT_THROW(w.write_chunk("a", static_cast<GsdType>(42), 1, 1, "x"), std::invalid_argument);
  EXPECT_THROW(w.end_frame(), std::logic_error);
  w.write_chunk("a", GsdType::uint8, 1, 1, "x");
  EXPECT_THROW(w.write_chunk("a", GsdType::uint8, 1, 1, "y"), std::invalid_argument);
}

TEST_F(GsdFile, EveryCutKeepsTheCompleteFramesOrFailsCleanly) {
  const std::string full = slurp(make("a.gsd", 6));
  const auto p = path("cut.gsd");
  int readable = 0;
  for (std::size_t size = 0; size < full.size(); ++size) {
    spit(p, std::string_view(full).substr(0, size));
    try {
      const GsdFileReader r(p);
      ++readable;
      ASSERT_LT(r.n_frames(), 6) << size;
      ASSERT_EQ(r.n_frames() + r.incomplete_frames(), 6) << size;
      expect_frames(r, r.n_frames());
    } catch (const FormatError& e) {
      ASSERT_TRUE(Contains(e.what(), p)) << size;
      ASSERT_TRUE(Contains(e.what(), "truncated") || Contains(e.what(), "not a GSD file"))
          << size << ": " << e.what();
    }
  }
  EXPECT_GT(readable, 0);
}

TEST_F(GsdFile, EveryCorruptByteIsSurvived) {
  const std::string full = slurp(make("a.gsd", 3));
  const auto p = path("bad.gsd");
  std::mt19937 rng(7);
  for (std::size_t at = 0; at < full.size(); ++at) {
    std::string bytes = full;
    bytes[at] = static_cast<char>(bytes[at] ^ static_cast<char>(1 + rng() % 255));
    spit(p, bytes);
    try {
      const GsdFileReader r(p);
      for (std::int64_t f = 0; f < r.n_frames(); ++f)
        for (const GsdChunkInfo* c : r.chunks(f)) {
          r.read_raw(*c);
          r.read_doubles(*c);
        }
    } catch (const FormatError&) {
    }
  }
}

TEST_F(GsdFile, ReportsWrongKindsOfFile) {
  const auto p = path("x.gsd");
  spit(p, "");
  EXPECT_TRUE(Contains(error_of(p), "not a GSD file"));
  EXPECT_TRUE(Contains(error_of(p), "empty"));
  spit(p, std::string("\x89PNG\r\n\x1a\n\0\0\0\rIHDR", 16) + std::string(300, '\0'));
  EXPECT_TRUE(Contains(error_of(p), "PNG image"));
  spit(p, "kind,x,y,vx,vy\nboid,0,0,1,0\n");
  EXPECT_TRUE(Contains(error_of(p), "text starting 'kind,x,y,vx,vy'"));
  EXPECT_TRUE(Contains(error_of(p), p));
  EXPECT_TRUE(Contains(error_of(path("missing.gsd")), "cannot read"));
  EXPECT_TRUE(Contains(error_of(dir_.string()), "directory"));
}

TEST_F(GsdFile, ReportsCorruptHeadersAndIndexes) {
  const auto p = make("a.gsd", 3);
  const std::string good = slurp(p);
  const auto with = [&](std::size_t at, std::string_view bytes) {
    std::string b = good;
    b.replace(at, bytes.size(), bytes);
    spit(p, b);
    return error_of(p);
  };
  EXPECT_TRUE(Contains(with(0, "\x65\xdf\x65\xdf\x65\xdf\x65\xd0"), "not a GSD file"));
  EXPECT_TRUE(Contains(with(44, std::string("\0\0\1\0", 4)), "version 1.0 is not supported"));
  EXPECT_TRUE(Contains(with(8, le64(16)), "overlaps the header"));
  EXPECT_TRUE(Contains(with(16, le64(1ull << 40)), "extends past the end of the file"));
  EXPECT_TRUE(Contains(with(16, le64(1ull << 62)), "overflows"));
  // Index entry 0 is at byte 256: frame, N, location, M, id, type, flags.
  EXPECT_TRUE(Contains(with(256 + 16, le64(1ull << 40)), "lies outside the file"));
  EXPECT_TRUE(Contains(with(256 + 16, le64(8)), "points into the header"));
  EXPECT_TRUE(Contains(with(256 + 28, std::string("\x10\x00", 2)), "only 5 names"));
  EXPECT_TRUE(Contains(with(256 + 30, "\x63"), "unknown data type 99"));
  EXPECT_TRUE(Contains(with(256 + 24, std::string(4, '\0')), "at least one column"));
  EXPECT_TRUE(Contains(with(256, le64(2)), "the first frame is 2, not 0"));
  EXPECT_TRUE(Contains(with(256 + 32, le64(1)), "frames out of order"));
  EXPECT_TRUE(Contains(with(256 + 3 * 32, le64(7)), "jumps from 0"));
  EXPECT_TRUE(Contains(with(256 + 3 * 32, le64(0)), "has chunk 'a' twice"));
  EXPECT_TRUE(Contains(with(256 + 8, le64(1ull << 62)), "overflows"));
  spit(p, good.substr(0, 100));
  EXPECT_TRUE(Contains(error_of(p), "truncated"));
}

TEST_F(GsdFile, FrameOutOfRange) {
  const GsdFileReader r(make("a.gsd", 2));
  try {
    r.find(2, "a");
    FAIL();
  } catch (const FormatError& e) {
    EXPECT_TRUE(Contains(e.what(), "frame 2 is out of range: the file has 2 frames"));
  }
  EXPECT_THROW(r.chunks(-1), FormatError);
}

TEST_F(GsdFile, ReaderMoves) {
  GsdFileReader a(make("a.gsd", 2));
  GsdFileReader b(std::move(a));
  expect_frames(b, 2);
  GsdFileReader c(make("b.gsd", 1));
  c = std::move(b);
  expect_frames(c, 2);
}

TEST(GsdFileTypes, SizesAndDescriptions) {
  EXPECT_EQ(gsd_type_size(1), 1u);
  EXPECT_EQ(gsd_type_size(4), 8u);
  EXPECT_EQ(gsd_type_size(9), 4u);
  EXPECT_EQ(gsd_type_size(10), 8u);
  EXPECT_EQ(gsd_type_size(0), 0u);
  EXPECT_EQ(gsd_type_size(12), 0u);
  EXPECT_EQ(describe_file_start(std::string_view("\x1f\x8b\x08\x00", 4)),
            "it is gzip-compressed data");
  EXPECT_EQ(describe_file_start(std::string_view("\x01\x02\x03", 3)),
            "it starts with bytes 01 02 03");
}

}  // namespace
}  // namespace boidloop::io
