#pragma once
// What a file's name says about it.

#include <filesystem>
#include <string>

namespace boidloop::io {

/// The extension of `path` with its dot, in lower case (ASCII letters only): ".png" for
/// "Frame.PNG", "" for "README" or a path ending in '/'.
std::string lower_extension(const std::filesystem::path& path);

}  // namespace boidloop::io
