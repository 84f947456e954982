#pragma once
// The sweep library in one include: sweep files, their runs, and running them.

#include "sweep/points.hpp"     // IWYU pragma: export
#include "sweep/results.hpp"    // IWYU pragma: export
#include "sweep/run_dir.hpp"    // IWYU pragma: export
#include "sweep/run_sweep.hpp"  // IWYU pragma: export
#include "sweep/spec.hpp"       // IWYU pragma: export
