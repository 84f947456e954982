#include "cli/exit_status.hpp"

#include <filesystem>
#include <ios>
#include <new>

#include "core/checks.hpp"
#include "core/errors.hpp"

namespace boidloop::cli {

ExitStatus exit_status_of(const std::exception& e) {
  if (dynamic_cast<const NonFiniteError*>(&e) != nullptr) return ExitStatus::simulation_failed;
  if (dynamic_cast<const InputError*>(&e) != nullptr) return ExitStatus::bad_input;
  if (dynamic_cast<const EnvironmentError*>(&e) != nullptr ||
      dynamic_cast<const std::bad_alloc*>(&e) != nullptr ||
      dynamic_cast<const std::filesystem::filesystem_error*>(&e) != nullptr ||
      dynamic_cast<const std::ios_base::failure*>(&e) != nullptr)
    return ExitStatus::environment;
  return ExitStatus::bad_input;
}

}  // namespace boidloop::cli
