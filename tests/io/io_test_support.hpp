#pragma once
// Shared by the io tests.

#include <gtest/gtest.h>

#include <string>
#include <string_view>

namespace boidloop::io::testing {

/// Passes when `text` contains `part`, and shows both when it does not.
inline ::testing::AssertionResult Contains(const std::string& text, std::string_view part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "'" << text << "' does not contain '" << part << "'";
}

}  // namespace boidloop::io::testing
