#pragma once
/// How many frames one renderer process gets when the user does not say
/// (`--chunk-frames`): the rule and its measured constants.
///
/// A povray process costs about 0.065 CPU-s to start and stop whatever it
/// renders, as much as a whole 320x240 preview frame of the benchmark scene:
/// rendering several frames per process saves that per frame it adds. What
/// chunks cost is balance: the run's processes must all have work until the
/// end, and POV-Ray's front end polls with sleeps, so a core stays busy only
/// with several processes on it (render_options.h: 8 per core). Hence:
///
///   k = min(ceil(R / P), ceil(s / (0.05 f)))
///
/// with R the frames the run has left to render when the size is decided,
/// P the processes (-j), s the backend's start-up CPU (ProcessCosts) and f
/// the measured CPU seconds per frame: enough frames per process to give
/// every one of the P slots one chunk, but no more than it takes to bring the
/// start-up under 5 % of the chunk's frames (a 2-CPU-s frame gains nothing).
/// f comes from the manifest of an earlier render into OUTDIR (the median
/// of its cpu_seconds), else from the first frames this run finishes; until
/// then frames start one per process, except with a backend whose start-up
/// takes a second or more of wall time (Blender), which chunks by R / P from
/// the start.

#include "render/render_backend.h"

namespace flypath {

/// The start-up share of a chunk's CPU the rule accepts.
inline constexpr double kChunkStartShare = 0.05;

/// The rule above; `frameCpuSeconds` <= 0 when nothing is measured yet.
/// Always at least 1.
int automaticChunkFrames(int remaining, int processes, const ProcessCosts& costs,
                         double frameCpuSeconds);

}  // namespace flypath
