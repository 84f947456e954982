#pragma once
// Movies of a trajectory: each frame drawn with cairo (snapshot.hpp) into a 32-bit image and piped
// as raw video to an ffmpeg child process, which encodes H.264 (libx264, yuv420p). The movie is
// written under a temporary name beside the target ("out.tmp.mp4") and renamed when ffmpeg has
// finished, so the target appears whole or not at all.

#include <cairo.h>
#include <sys/types.h>

#include <cstdint>
#include <stdexcept>
#include <string>

#include "core/errors.hpp"
#include "core/state.hpp"
#include "render/snapshot.hpp"

namespace boidloop::render {

/// ffmpeg is missing, cannot be started, or failed; what() says which and quotes its messages.
class MovieError : public EnvironmentError {
 public:
  using EnvironmentError::EnvironmentError;
};

struct MovieOptions {
  double fps = 25.0;              // frames per second (> 0)
  std::string ffmpeg = "ffmpeg";  // the encoder: a name looked up in PATH, or a path
  int crf = 20;                   // libx264 quality, 0 (lossless) to 51 (worst)
};

/// The container extensions a movie may have: ".mp4", ".mov", ".mkv".
bool is_movie_extension(const std::string& path);

/// The temporary name a movie is encoded under: "dir/out.mp4" gives "dir/out.tmp.mp4".
std::string movie_temporary_name(const std::string& path);

/// One movie being encoded. Frames go in with add_frame(); finish() waits for ffmpeg and renames
/// the movie into place. A writer destroyed before finish() (or one whose finish() failed) stops
/// ffmpeg and leaves no file at the target nor at the temporary name.
class MovieWriter {
 public:
  /// Starts ffmpeg for a `width` x `height` movie (both even and > 0, as yuv420p needs).
  /// Throws std::invalid_argument for a bad size, fps or extension, MovieError when ffmpeg cannot
  /// be started (e.g. not installed).
  MovieWriter(std::string path, int width, int height, MovieOptions options = {});
  ~MovieWriter();
  MovieWriter(const MovieWriter&) = delete;
  MovieWriter& operator=(const MovieWriter&) = delete;

  /// Draws `s` with `style` (whose width and height must be the movie's) as the next frame.
  /// Throws MovieError when ffmpeg has stopped taking frames.
  void add_frame(const State& s, const SnapshotStyle& style);

  /// Ends the input, waits for ffmpeg and renames the movie onto the target. Throws MovieError
  /// when ffmpeg fails or no frame was added (no file is left then), std::logic_error when called
  /// twice.
  void finish();

  std::int64_t frames() const { return frames_; }
  int width() const { return width_; }
  int height() const { return height_; }
  const std::string& path() const { return path_; }

 private:
  void write_surface();
  [[noreturn]] void fail_from_ffmpeg(const std::string& what);
  int wait_child();
  void abandon();
  void release();
  std::string ffmpeg_messages() const;

  std::string path_, tmp_;
  int width_, height_;
  MovieOptions options_;
  pid_t pid_ = -1;
  int pipe_fd_ = -1;    // ffmpeg's standard input
  int stderr_fd_ = -1;  // an unlinked file holding ffmpeg's standard error
  bool done_ = false;
  std::int64_t frames_ = 0;
  cairo_surface_t* surface_ = nullptr;
};

}  // namespace boidloop::render
