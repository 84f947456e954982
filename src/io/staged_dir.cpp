#include "io/staged_dir.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "core/errors.hpp"
#include "io/fd.hpp"

namespace boidloop::io {

namespace fs = std::filesystem;

namespace {

// "runs/a/" and "runs/./a" are "runs/a": the name is the last component.
fs::path normal_target(const fs::path& target, const std::string& what) {
  fs::path t = target.lexically_normal();
  if (t.filename().empty()) t = t.parent_path();
  const std::string name = t.filename().string();
  if (name.empty() || name == "." || name == "..")
    throw InputError(what + ": name a directory to create (a new or empty one), not '" +
                     target.string() + "'");
  return t;
}

void check_target(const fs::path& t, Existing existing, const std::string& what,
                  const std::function<bool(const std::string&)>& replaceable) {
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(t, ec);
  if (st.type() == fs::file_type::not_found) return;
  if (st.type() == fs::file_type::symlink)
    throw InputError(what + ": is a symbolic link; name the directory itself");
  if (st.type() != fs::file_type::directory)
    throw InputError(what + ": exists and is not a directory");
  for (const auto& entry : fs::directory_iterator(t, ec)) {
    const std::string name = entry.path().filename().string();
    if (existing == Existing::nothing)
      throw InputError(what + ": holds files already (" + name +
                       "); give a new or empty directory, or --overwrite to replace a run");
    if (!entry.is_regular_file(ec) || entry.is_symlink(ec) || !replaceable || !replaceable(name))
      throw InputError(what + ": holds " + name +
                       ", which is not a file of a run; --overwrite replaces only a run "
                       "directory, so move it away or give another directory");
  }
  if (ec) throw EnvironmentError(what + ": cannot list: " + ec.message());
}

void sync_path(const fs::path& p, int flags) {
  int fd = ::open(p.c_str(), flags | O_CLOEXEC | O_NOFOLLOW);
  if (fd >= 0) ::fsync(fd);
  close_fd(fd);
}

void sync_tree(const fs::path& dir) {
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec))
    if (entry.is_regular_file(ec)) sync_path(entry.path(), O_RDONLY);
  sync_path(dir, O_RDONLY | O_DIRECTORY);
}

bool empty_dir(const fs::path& p) {
  std::error_code ec;
  return fs::is_directory(p, ec) && fs::is_empty(p, ec);
}

[[noreturn]] void fail(const fs::path& target, const std::string& why) {
  throw EnvironmentError("cannot put the new files in place at " + target.string() + ": " + why);
}

// Exchanges `staging` and `target` in one step where the file system can (Linux's
// RENAME_EXCHANGE); else in two renames, after which a crash leaves the old files whole under
// NAME.replaced-PID. Either way `staging` then names the old files.
void exchange(const fs::path& staging, const fs::path& target) {
  if (::renameat2(AT_FDCWD, staging.c_str(), AT_FDCWD, target.c_str(), RENAME_EXCHANGE) == 0)
    return;
  if (errno != EINVAL && errno != ENOSYS) fail(target, std::strerror(errno));
  fs::path old = target;
  old += ".replaced-" + std::to_string(::getpid());
  if (::rename(target.c_str(), old.c_str()) != 0) fail(target, std::strerror(errno));
  if (::rename(staging.c_str(), target.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    (void)::rename(old.c_str(), target.c_str());
    fail(target, why);
  }
  if (::rename(old.c_str(), staging.c_str()) != 0) fail(old, std::strerror(errno));
}

}  // namespace

fs::path staging_name(const fs::path& target, long pid) {
  fs::path s = target;
  s += ".staging-" + std::to_string(pid);
  return s;
}

bool is_staging_of(const std::string& name, const std::string& target_name) {
  const std::string prefix = target_name + ".staging-";
  if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) return false;
  for (std::size_t i = prefix.size(); i < name.size(); ++i)
    if (name[i] < '0' || name[i] > '9') return false;
  return true;
}

StagedDir::StagedDir(fs::path target, Existing existing, const std::string& what,
                     const std::function<bool(const std::string& name)>& replaceable)
    : target_(normal_target(target, what)) {
  check_target(target_, existing, what, replaceable);
  const fs::path parent = target_.has_parent_path() ? target_.parent_path() : fs::path(".");
  std::error_code ec;
  fs::create_directories(parent, ec);
  if (ec) throw EnvironmentError(what + ": cannot create " + parent.string() + ": " + ec.message());
  staging_ = staging_name(target_, static_cast<long>(::getpid()));
  fs::remove_all(staging_, ec);  // a killed process's, whose id this one now has
  if (::mkdir(staging_.c_str(), 0755) != 0)
    throw EnvironmentError(what + ": cannot write in " + parent.string() + ": " +
                           std::strerror(errno));
}

StagedDir::~StagedDir() {
  if (committed_) return;
  std::error_code ec;
  fs::remove_all(staging_, ec);
}

void StagedDir::commit() {
  sync_tree(staging_);
  std::error_code ec;
  const bool replacing = fs::exists(fs::symlink_status(target_, ec)) && !empty_dir(target_);
  if (!replacing) {
    if (::rename(staging_.c_str(), target_.c_str()) != 0) fail(target_, std::strerror(errno));
  } else {
    exchange(staging_, target_);
    fs::remove_all(staging_, ec);  // the replaced files
  }
  committed_ = true;
  const fs::path parent = target_.has_parent_path() ? target_.parent_path() : fs::path(".");
  sync_path(parent, O_RDONLY | O_DIRECTORY);
}

}  // namespace boidloop::io
