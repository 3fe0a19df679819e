#pragma once
/// Which scene file names POV-Ray 3.7 can `#include`: the check `flypath
/// check` applies to the `scene:` field, so that a name never turns into SDL
/// and never fails every frame. pov/scene_writer.h writes the include.

#include <string>

namespace flypath {

/// Why POV-Ray 3.7 cannot `#include "..."` a file named `fileName` (the last
/// component of the scene's path, without its folder), or empty when it can.
/// Measured with POV-Ray 3.7.0.10: the characters of an include name are taken
/// as written, except that `\"` stands for a quote; so a name can hold spaces,
/// `#`, `'`, `$(`, `;` and lone backslashes, but not a backslash before a quote
/// or at its end. Every byte outside printable ASCII is refused: POV-Ray turns
/// each non-ASCII character of a file name into a space (`é.pov` is looked for
/// as ` .pov`), and a control character (a newline) cannot be written in a
/// string at all. The folder is not limited by this (render/povray/povray.h).
std::string sceneFileNameProblem(const std::string& fileName);

/// `text` with every control character written as `\xNN`, for a message
/// that names a file on one line.
std::string withVisibleControls(const std::string& text);

}  // namespace flypath
