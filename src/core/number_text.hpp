#pragma once
// The shortest decimal text that reads back as the same double, spelled as std::to_chars spells it
// ("0.2", "20000", "1e-05"): how messages and config files show numbers. Some standard libraries
// (the libc++ of Debian's emscripten) lack the floating-point std::to_chars, so there the same
// text is found with snprintf.

#include <cstddef>
#include <string>
#include <string_view>

namespace boidloop {

/// The shortest round-trip text of v: std::to_chars where the library has it, else the portable
/// one.
std::string shortest_text(double v);

/// The same text from snprintf and strtod alone: the shortest %.*e that reads back as v, then
/// the shorter of its fixed and scientific spellings (fixed on a tie), as std::to_chars chooses.
std::string shortest_text_portable(double v);

/// Reads a decimal number at the start of `text` as std::from_chars does (an optional '-', digits,
/// a point, an exponent; "inf" and "nan"), into `value`; returns the characters read, 0 for none.
/// std::from_chars where the library has it for doubles, else strtod on the same characters.
std::size_t read_number(std::string_view text, double& value);

}  // namespace boidloop
