#pragma once
/// What `check` adds for camera motion: the peak bank of each segment under `follow`,
/// the turn between keys a follow path leaves unoriented, and the angular speed a
/// `shake:` adds.

#include <iosfwd>

#include "path/path_report.h"

namespace flypath {

/// Fills the report's motion figures (bank per segment when the file's mode is follow
/// with a bank, the segments' turns where keys have no orientation, shake's RMS angular
/// speed). `report`'s modes, segments and key times are already set.
void addMotionFigures(const CameraPath& path, PathReport& report);

/// The lines under check's table about shake (nothing without one).
void printMotionNotes(std::ostream& out, const CameraPath& path, const PathReport& report);

}  // namespace flypath
