#pragma once
// A State as CSV: header "kind,x,y,vx,vy", then one row per particle, the boids first and then the
// boundary nodes in loop order. Numbers have 17 significant digits, so every double reads back
// bit for bit.

#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

#include "core/errors.hpp"
#include "core/state.hpp"

namespace boidloop::io {

/// A state file that cannot be read; what() names the source and line and what is wrong.
class FormatError : public InputError {
 public:
  using InputError::InputError;
};

/// Header "kind,x,y,vx,vy", one row per particle, boids first then nodes in loop order, kind
/// "boid" or "node", numbers printed as with %.17g (independent of the locale). Ends in a newline.
std::string state_to_csv(const State& s);

/// Parses such text; n_boids and n_nodes come from the rows, which must hold at least 1 boid and
/// 5 nodes with finite numbers. Accepts LF or CRLF line endings and a final newline. The returned
/// State has step 0. Throws FormatError naming `source`:line.
State parse_state_csv(std::string_view text, const std::string& source);

/// "node 4 has a non-finite vy (nan)" for the first non-finite value of a state read from a file
/// (a checkpoint, a trajectory frame: files that hold finite states only), or nothing.
std::optional<std::string> first_non_finite(const State& s);

/// Reads and parses a file, a regular one of at most kStateCsvLimit bytes (io/input_limits.hpp); a
/// file that cannot be read throws FormatError too.
State read_state_csv(const std::string& path);

}  // namespace boidloop::io
