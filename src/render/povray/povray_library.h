#pragma once
/// How the povray processes of one run reach the scene's folder, whatever
/// its name: an INI file holding `Library_Path="FOLDER"` (POV-Ray splits a
/// `+L` option at a space, a `'` or a `$(`, and fails every frame with
/// "Failed to parse command-line option"). A folder an INI file cannot name
/// either (non-ASCII, a `"`, a control character: POV-Ray turns non-ASCII
/// characters of options into spaces) is reached through a symbolic link in
/// OUTDIR/pov that flypath names, and the INI names the link.
///
/// Both files are this run's temporaries (`pov/povray.tmp-PID.ini`,
/// `pov/scene-folder.tmp-PID`): removed when the object goes, and by a later
/// run's OutputLayout::removeStaleTemporaries after a SIGKILL.

#include <filesystem>
#include <string>

#include "render/output_layout.h"

namespace flypath {

class PovrayLibrary {
  public:
    /// Writes the INI file (and the link when needed) for `folder` into
    /// `layout`'s pov/. Throws Error(IoError) naming the file.
    PovrayLibrary(const OutputLayout& layout, const std::filesystem::path& folder);
    ~PovrayLibrary();
    PovrayLibrary(const PovrayLibrary&) = delete;
    PovrayLibrary& operator=(const PovrayLibrary&) = delete;

    /// The INI file relative to OUTDIR, as povray (working in OUTDIR) names
    /// it: PovrayFrameCommand::libraryIni.
    std::filesystem::path iniFile() const;

    /// A line of POV-Ray's output with the link's name (when there is one)
    /// replaced by the real folder, so that messages name the user's files.
    std::string withRealFolder(std::string line) const;

  private:
    OutputLayout layout_;
    std::filesystem::path folder_;
    std::filesystem::path ini_;   ///< relative to OUTDIR
    std::filesystem::path link_;  ///< relative to OUTDIR; empty: no link
};

}  // namespace flypath
