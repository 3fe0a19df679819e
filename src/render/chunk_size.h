#pragma once
/// How many frames one renderer process gets when the user does not say
/// (`--chunk-frames`): the rule and its measured constants.
///
/// A povray process costs about 0.065 CPU-s to start and stop whatever it
/// renders, as much as a whole 320x240 preview frame of the benchmark scene:
/// rendering several frames per process saves that per frame it adds. What
/// chunks cost is balance: the run's processes must all have work until the
/// end, and POV-Ray's front end polls with sleeps, so a core stays busy only
/// with several processes on it (render_options.h: 8 per core). Hence, for
/// every chunk the runner starts:
///
///   k = min(ceil(U / P), c)
///
/// with U the frames of the run not finished yet (queued, and those of the
/// running chunks not yet in place), P the processes (-j), and c the cap:
/// ceil(s / (0.05 f)) once a frame's CPU seconds f are known (s: the
/// backend's start-up CPU, ProcessCosts): no more frames than it takes to
/// bring the start-up under 5 % of the chunk's (a 2-CPU-s frame gains
/// nothing). Before any frame is measured, c is kUnmeasuredChunkFrames, or
/// none for a backend whose start-up takes a second or more of wall time
/// (Blender). f comes from the manifest of an earlier render into OUTDIR (the
/// median of its cpu_seconds), else from the frames this run has finished
/// (their mean): frames are accepted one by one as each is closed, so the
/// first one measures f while the first wave's chunks still render.
///
/// U counts the frames in flight too, so the whole first wave gets one size,
/// an equal share of the run for each of the P slots: a first render of 25
/// frames with P = 16 runs as 12 chunks of 2 and one single frame, all
/// started at once and finishing together. Near the end, once fewer frames
/// are unfinished than there are slots, chunks shrink to one frame, so the
/// last wave is single frames (which get a thread per core,
/// runner_launch.cpp) rather than a long chunk that keeps one core busy alone.

#include "render/render_backend.h"

namespace flypath {

/// The start-up share of a chunk's CPU the rule accepts.
inline constexpr double kChunkStartShare = 0.05;

/// The cap before any frame's cost is known. Chunks of 4 keep a first render
/// of up to 4 P frames (64 on 2 cores) chunked by the balance term alone, and
/// bound what a long first render commits before f is known to 4 frames per
/// slot: if frames turn out expensive (f of 0.33 CPU-s or more, where the
/// cap is 4 or less), the first wave is no coarser than the measured rule.
inline constexpr int kUnmeasuredChunkFrames = 4;

/// The rule above; `frameCpuSeconds` <= 0 when nothing is measured yet.
/// Always at least 1.
int automaticChunkFrames(int unfinished, int processes, const ProcessCosts& costs,
                         double frameCpuSeconds);

}  // namespace flypath
