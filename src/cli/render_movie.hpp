#pragma once
// `boidloop render --movie OUT INPUT`: every K-th frame of a trajectory as an H.264 movie, through
// ffmpeg.

#include "cli/render_command.hpp"

namespace boidloop::cli {

/// The movie of the trajectory of o.inputs[0] (exactly one) to --movie (.mp4, .mov or .mkv).
/// Returns 0, or 1 when ffmpeg is missing or fails (said on stderr); bad input throws.
int render_movie(const RenderOptions& o);

}  // namespace boidloop::cli
