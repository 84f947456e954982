#pragma once
// Reading a whole text input (a config, a sweep file, a state CSV) with one set of messages.

#include <string>
#include <string_view>
#include <utility>

#include "core/errors.hpp"

namespace boidloop::io {

/// The contents of a file, or why it could not be read.
struct TextOrError {
  std::string text;
  std::string error;  // "" when read
};

/// Reads the file at `path`; `kind` names what it should be ("config file") in the message when
/// it is a directory or cannot be read.
TextOrError try_read_text(const std::string& path, std::string_view kind);

/// The same, throwing Error (an InputError: ConfigError, FormatError) with that message.
template <class Error = InputError>
std::string read_text(const std::string& path, std::string_view kind) {
  TextOrError r = try_read_text(path, kind);
  if (!r.error.empty()) throw Error(r.error);
  return std::move(r.text);
}

}  // namespace boidloop::io
