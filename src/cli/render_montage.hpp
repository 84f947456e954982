#pragma once
// `boidloop render --montage OUT`: several runs in rows of panels (the layout of the paper's
// Fig. 1), a title per row and a value per panel: the parameter the row varies, or the run's name.

#include "cli/render_command.hpp"

namespace boidloop::cli {

/// The montage of --row TITLE INPUT... (one row each), or of the INPUTs in rows of --columns
/// panels, to --montage (.png or .svg). Returns 0; bad input throws.
int render_montage(const RenderOptions& o);

}  // namespace boidloop::cli
