#pragma once
// What the three forms of `boidloop render` (snapshot, montage, movie) share on the way out: the
// output's directory, the label and style of a picture, and the message that says what was
// written.

#include <filesystem>
#include <string>

#include "cli/render_command.hpp"
#include "render/snapshot.hpp"

namespace boidloop::cli {

/// The time label of a snapshot, "t = 12.5 t_R": one decimal, or two or three where the time is
/// not a multiple of 0.1 (0.05 gives "t = 0.05 t_R"); "" for a time that is not finite.
std::string time_label(double t);

/// The label of a picture at time `t`: none with --no-label, else --label, else time_label(t).
std::string picture_label(const RenderOptions& o, double t);

/// The snapshot style of --size (else `default_size`), --view and --springs; no label.
render::SnapshotStyle snapshot_style(const RenderOptions& o, int default_size);

/// Creates the directory `out` goes in, when it names one; std::invalid_argument when it cannot.
void make_parent_directory(const std::filesystem::path& out);

/// "boidloop: <what>" on stderr, unless --quiet.
void say(const RenderOptions& o, const std::string& what);

}  // namespace boidloop::cli
