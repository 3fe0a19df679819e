#pragma once
/// The renderer `flypath compare` uses for each mode: the render runner.

#include <optional>

#include "commands/compare_command.h"

namespace flypath {

/// Settings passed through to the render runner for every mode.
struct CompareRenderSettings {
    int jobs = 0;                      ///< povray processes at once; 0: one per core
    std::optional<int> width, height;  ///< overrides the path's size
    bool finalQuality = false;         ///< antialiased (`--quality final`)
    bool force = false;
};

/// A ModeRenderer that runs the render runner into each mode's folder,
/// reusing identical frames of the earlier modes.
ModeRenderer runnerRenderer(const CompareRenderSettings& settings);

}  // namespace flypath
