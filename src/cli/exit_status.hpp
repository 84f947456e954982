#pragma once
// The exit status of every command, in one place: what kind of failure an exception is.

#include <exception>

namespace boidloop::cli {

enum class ExitStatus : int {
  success = 0,
  simulation_failed = 1,  // a value turned non-finite (core::NonFiniteError, a failed run)
  bad_input = 2,          // a config, an argument or a file's content (InputError)
  environment = 3,        // I/O, a missing or failing tool, memory (EnvironmentError)
};

constexpr int code(ExitStatus s) {
  return static_cast<int>(s);
}

/// The status for an exception that ended a command: NonFiniteError 1; InputError and the
/// argument errors of the standard library 2; EnvironmentError, std::bad_alloc,
/// std::filesystem::filesystem_error and std::ios_base::failure 3; anything else 2.
ExitStatus exit_status_of(const std::exception& e);

}  // namespace boidloop::cli
