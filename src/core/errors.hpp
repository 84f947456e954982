#pragma once
// The kinds of failure, each with its exit status (cli/exit_status.hpp maps them in one place):
// bad input is the user's to fix, a failed environment (a file system, a missing tool, memory) is
// the machine's, and a simulation that turns non-finite (checks.hpp) is the model's.

#include <stdexcept>

namespace boidloop {

/// A config, an argument or a file's content that cannot be used; what() names the input, the
/// value and the limit. Exit status 2.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The environment failed: a file that cannot be written, a tool that is missing or failed, no
/// memory. Exit status 3.
class EnvironmentError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace boidloop
