#pragma once
/// The rays `check --clearance` casts from each point (docs/clearance.md), one definition
/// for every renderer: POV-Ray's probe scene (pov/clearance_probe.h) writes them into its
/// macro, Blender's probe (blender/clearance_probe.h) hands them to its script in Blender's
/// frame. Directions here are in POV-Ray's frame (+y up).

#include <vector>

#include "rotation/quaternion.h"

namespace flypath {

/// Rays per probe point: a Fibonacci sphere of this many directions.
inline constexpr int kProbeDirections = 128;

/// `count` unit directions evenly spread over the sphere (a Fibonacci lattice,
/// deterministic): direction i at height 1 - (2i + 1) / count, turned i golden angles.
std::vector<Vec3> probeDirections(int count);

/// The largest angle from any direction on the sphere to the nearest of `directions`
/// (degrees), estimated on a fine lattice of `samples` directions: the fan's blind spot.
double probeCoveringAngleDegrees(const std::vector<Vec3>& directions, int samples = 200000);

/// The refinement of the nearest hit: a pattern search over directions around it, four
/// rays a step (towards +-U and +-V, U = the ray x up normalised, or ray x right within
/// acos 0.9 of up, V = ray x U; each try the current best direction plus tan(step) times
/// one of them), the step halved when none comes closer, from kRefineFirstStepDegrees
/// until it falls below kRefineLeastStepRadians or after kRefineMaxRounds rounds.
inline constexpr double kRefineFirstStepDegrees = 15.0;
inline constexpr double kRefineLeastStepRadians = 1e-5;
inline constexpr int kRefineMaxRounds = 64;
/// |ray . up| at which the search's U turns from ray x up to ray x right.
inline constexpr double kRefineUpLimit = 0.9;

}  // namespace flypath
