#pragma once
// `boidloop render INPUT`: one frame as a PNG or SVG picture.

#include "cli/render_command.hpp"

namespace boidloop::cli {

/// The snapshot of o.inputs[0] (exactly one) at --frame, to --out (default: frame_K.png beside
/// the trajectory, or NAME.png beside NAME.csv). Returns 0; bad input throws.
int render_snapshot(const RenderOptions& o);

}  // namespace boidloop::cli
