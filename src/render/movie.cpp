#include "render/movie.hpp"
#include "render/cairo_handles.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <bit>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <memory>
#include <system_error>
#include <vector>

#include "io/atomic_file.hpp"
#include "io/fd.hpp"
#include "io/file_name.hpp"

extern char** environ;

namespace boidloop::render {

namespace fs = std::filesystem;
using io::close_fd;
using io::lower_extension;

namespace {

// cairo's 32-bit pixels are native-endian words 0xAARRGGBB: bytes B, G, R, A in memory on a
// little-endian machine.
const char* raw_pixel_format() {
  return std::endian::native == std::endian::little ? "bgra" : "argb";
}

// Writes everything, with SIGPIPE held off so that an encoder that has quit gives EPIPE instead
// of ending this process. Returns 0 or the errno of the failure.
int write_all(int fd, const unsigned char* data, std::size_t n) {
  sigset_t pipe_set, old_mask, pending;
  sigemptyset(&pipe_set);
  sigaddset(&pipe_set, SIGPIPE);
  sigemptyset(&pending);
  sigpending(&pending);
  const bool was_pending = sigismember(&pending, SIGPIPE) == 1;
  pthread_sigmask(SIG_BLOCK, &pipe_set, &old_mask);
  int err = 0;
  while (n > 0) {
    const ssize_t k = ::write(fd, data, n);
    if (k < 0) {
      if (errno == EINTR) continue;
      err = errno;
      break;
    }
    data += k;
    n -= static_cast<std::size_t>(k);
  }
  if (err == EPIPE && !was_pending) {
    const timespec zero{0, 0};
    sigtimedwait(&pipe_set, nullptr, &zero);
  }
  pthread_sigmask(SIG_SETMASK, &old_mask, nullptr);
  return err;
}

}  // namespace

bool is_movie_extension(const std::string& path) {
  const std::string ext = lower_extension(path);
  return ext == ".mp4" || ext == ".mov" || ext == ".mkv";
}

std::string movie_temporary_name(const std::string& path) {
  const fs::path p(path);
  fs::path tmp = p;
  tmp.replace_filename(p.stem().string() + ".tmp" + p.extension().string());
  return tmp.string();
}

MovieWriter::MovieWriter(std::string path, int width, int height, MovieOptions options)
    : path_(std::move(path)), width_(width), height_(height), options_(std::move(options)) {
  if (!is_movie_extension(path_))
    throw std::invalid_argument(path_ + ": a movie must end in .mp4, .mov or .mkv");
  if (width_ <= 0 || height_ <= 0 || width_ % 2 != 0 || height_ % 2 != 0 || width_ > 16384 ||
      height_ > 16384)
    throw std::invalid_argument(path_ + ": the movie size " + std::to_string(width_) + "x" +
                                std::to_string(height_) +
                                " must be even in both directions and at most 16384");
  if (!(options_.fps > 0) || !std::isfinite(options_.fps) || options_.fps > 1000)
    throw std::invalid_argument(path_ + ": fps must be in (0, 1000]");
  if (options_.crf < 0 || options_.crf > 51)
    throw std::invalid_argument(path_ + ": crf must be in [0, 51]");
  tmp_ = movie_temporary_name(path_);
  remove_quietly(tmp_);

  surface_ = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width_, height_);
  if (cairo_surface_status(surface_) != CAIRO_STATUS_SUCCESS) {
    const std::string why = cairo_status_to_string(cairo_surface_status(surface_));
    cairo_surface_destroy(surface_);
    surface_ = nullptr;
    throw MovieError("cannot write " + path_ + ": " + why);
  }

  std::error_code ec;
  std::string stderr_name = (fs::temp_directory_path(ec) / "boidloop-ffmpeg-XXXXXX").string();
  if (ec) stderr_name = "/tmp/boidloop-ffmpeg-XXXXXX";
  stderr_fd_ = mkostemp(stderr_name.data(), O_CLOEXEC);
  if (stderr_fd_ >= 0) ::unlink(stderr_name.c_str());

  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0) {
    const int err = errno;
    abandon();
    release();
    throw MovieError("cannot write " + path_ + ": pipe: " + std::strerror(err));
  }
  pipe_fd_ = fds[1];

  char size[64], fps[64], crf[16];
  std::snprintf(size, sizeof size, "%dx%d", width_, height_);
  std::snprintf(fps, sizeof fps, "%.17g", options_.fps);
  std::snprintf(crf, sizeof crf, "%d", options_.crf);
  std::vector<std::string> args{options_.ffmpeg,
                                "-nostdin",
                                "-y",
                                "-hide_banner",
                                "-loglevel",
                                "error",
                                "-f",
                                "rawvideo",
                                "-pix_fmt",
                                raw_pixel_format(),
                                "-s",
                                size,
                                "-r",
                                fps,
                                "-i",
                                "pipe:0",
                                "-an",
                                "-c:v",
                                "libx264",
                                "-crf",
                                crf,
                                "-pix_fmt",
                                "yuv420p"};
  if (lower_extension(path_) != ".mkv") args.insert(args.end(), {"-movflags", "+faststart"});
  args.push_back(tmp_);
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[0], STDIN_FILENO);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  if (stderr_fd_ >= 0) posix_spawn_file_actions_adddup2(&actions, stderr_fd_, STDERR_FILENO);
  pid_t pid = -1;
  const int rc = posix_spawnp(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(fds[0]);
  if (rc != 0) {
    abandon();
    release();
    throw MovieError("cannot write " + path_ + ": cannot run the encoder '" + options_.ffmpeg +
                     "': " + std::strerror(rc) +
                     (rc == ENOENT ? " (install ffmpeg: apt-get install ffmpeg)" : ""));
  }
  pid_ = pid;
}

MovieWriter::~MovieWriter() {
  if (!done_) abandon();
  release();
}

void MovieWriter::release() {
  if (surface_) cairo_surface_destroy(surface_);
  surface_ = nullptr;
  close_fd(stderr_fd_);
}

void MovieWriter::abandon() {
  close_fd(pipe_fd_);
  if (pid_ > 0) {
    ::kill(pid_, SIGKILL);
    wait_child();
  }
  remove_quietly(tmp_);
  done_ = true;
}

int MovieWriter::wait_child() {
  int status = 0;
  while (::waitpid(pid_, &status, 0) < 0) {
    if (errno != EINTR) {
      status = -1;
      break;
    }
  }
  pid_ = -1;
  return status;
}

std::string MovieWriter::ffmpeg_messages() const {
  if (stderr_fd_ < 0) return "";
  std::string text;
  char buf[4096];
  off_t offset = 0;
  for (;;) {
    const ssize_t k = ::pread(stderr_fd_, buf, sizeof buf, offset);
    if (k <= 0) break;
    text.append(buf, static_cast<std::size_t>(k));
    offset += k;
    if (text.size() > 1 << 20) break;
  }
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r' || text.back() == ' '))
    text.pop_back();
  constexpr std::size_t kKeep = 2000;
  if (text.size() > kKeep) text = "..." + text.substr(text.size() - kKeep);
  return text;
}

void MovieWriter::fail_from_ffmpeg(const std::string& what) {
  close_fd(pipe_fd_);
  std::string how;
  if (pid_ > 0) {
    const int status = wait_child();
    if (status >= 0 && WIFEXITED(status))
      how = " (exit status " + std::to_string(WEXITSTATUS(status)) + ")";
    else if (status >= 0 && WIFSIGNALED(status))
      how = " (killed by signal " + std::to_string(WTERMSIG(status)) + ")";
  }
  const std::string messages = ffmpeg_messages();
  abandon();
  throw MovieError("cannot write " + path_ + ": " + what + how +
                   (messages.empty() ? "" : ":\n" + messages));
}

void MovieWriter::write_surface() {
  cairo_surface_flush(surface_);
  const unsigned char* data = cairo_image_surface_get_data(surface_);
  const int stride = cairo_image_surface_get_stride(surface_);
  const std::size_t row = 4 * static_cast<std::size_t>(width_);
  int err = 0;
  if (static_cast<std::size_t>(stride) == row) {
    err = write_all(pipe_fd_, data, row * static_cast<std::size_t>(height_));
  } else {
    for (int j = 0; j < height_ && err == 0; ++j)
      err = write_all(pipe_fd_, data + static_cast<std::size_t>(j) * stride, row);
  }
  if (err == EPIPE) fail_from_ffmpeg("ffmpeg stopped taking frames");
  if (err != 0) fail_from_ffmpeg(std::string("writing to ffmpeg: ") + std::strerror(err));
}

void MovieWriter::add_frame(const State& s, const SnapshotStyle& style) {
  if (done_) throw std::logic_error("MovieWriter::add_frame after finish");
  if (style.width != width_ || style.height != height_)
    throw std::invalid_argument(path_ + ": a frame of " + std::to_string(style.width) + "x" +
                                std::to_string(style.height) + " in a movie of " +
                                std::to_string(width_) + "x" + std::to_string(height_));
  cairo_t* cr = cairo_create(surface_);
  draw(cr, s, style);
  const cairo_status_t status = cairo_status(cr);
  cairo_destroy(cr);
  if (status != CAIRO_STATUS_SUCCESS) {
    abandon();
    throw MovieError("cannot write " + path_ + ": " + cairo_status_to_string(status));
  }
  write_surface();
  ++frames_;
}

void MovieWriter::finish() {
  if (done_) throw std::logic_error("MovieWriter::finish called twice");
  if (frames_ == 0) {
    abandon();
    throw MovieError("cannot write " + path_ + ": a movie needs at least one frame");
  }
  close_fd(pipe_fd_);
  const int status = wait_child();
  if (status < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::string how = "ffmpeg failed";
    if (status >= 0 && WIFEXITED(status))
      how += " (exit status " + std::to_string(WEXITSTATUS(status)) + ")";
    else if (status >= 0 && WIFSIGNALED(status))
      how += " (killed by signal " + std::to_string(WTERMSIG(status)) + ")";
    const std::string messages = ffmpeg_messages();
    abandon();
    throw MovieError("cannot write " + path_ + ": " + how +
                     (messages.empty() ? "" : ":\n" + messages));
  }
  std::error_code ec;
  if (!fs::is_regular_file(tmp_, ec)) {
    abandon();
    throw MovieError("cannot write " + path_ + ": ffmpeg wrote no file at " + tmp_);
  }
  done_ = true;
  try {
    io::commit_file(tmp_, path_);
  } catch (const std::exception& e) {
    remove_quietly(tmp_);
    throw MovieError(e.what());
  }
}

}  // namespace boidloop::render
