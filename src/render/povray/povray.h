#pragma once
/// Everything flypath knows about the `povray` program: where it is, what
/// identifies its version, the command line for one frame, and how to read
/// its log.

#include <filesystem>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "core/child_process.h"
#include "core/enum_names.h"

namespace flypath {

/// Antialiasing level: preview has none, final uses adaptive supersampling.
enum class RenderQuality { Preview, Final };

/// "preview", "final".
const EnumNames<RenderQuality>& renderQualityNames();

/// The povray executable and a string that changes when it does.
struct PovrayTool {
    std::filesystem::path executable;
    /// What identifies the program wherever it is installed: the `POV-Ray
    /// ...` line of `povray --version` and a hash of the executable's content.
    /// Its path and modification time are left out, so that the same povray
    /// at another path (another node, a container) hashes alike. Costs one
    /// `--version` run per render (0.23 s of wall time here, nearly no CPU).
    std::string identity;
};

/// PovrayTool::identity, worked out while flypath does other things: the
/// constructor starts `povray --version` (0.2 s of wall time, nearly no CPU)
/// and returns; get() waits for it on first use (from any thread; the
/// object must live on the thread that made it, as ChildProcess says).
class PovrayIdentity {
  public:
    explicit PovrayIdentity(std::filesystem::path executable);
    const std::string& get() const;

  private:
    std::filesystem::path executable_;
    mutable std::optional<ChildProcess> versionRun_;  ///< until get() has read it
    mutable std::once_flag once_;
    mutable std::string identity_;
};

/// The install command printed when povray is missing.
inline constexpr const char* kPovrayInstallHint = "apt-get install povray povray-includes";

/// Finds `program` (a name looked up on PATH, or a path containing '/').
/// Throws Error(ToolMissing) with the install command when it is not there.
std::filesystem::path requirePovray(const std::string& program = "povray");

/// requirePovray, and the program's identity (runs `povray --version`).
PovrayTool findPovray(const std::string& program = "povray");

/// The version `program --version` reports ("3.7.0.10.unofficial"), or
/// nullopt when it is not installed or says no version.
std::optional<std::string> povrayVersion(const std::string& program = "povray");
/// The `POV-Ray 3.7.0.10...` line `executable --version` prints on stderr, or
/// "POV-Ray version unknown" when it prints none or cannot run.
std::string povrayVersionLine(const std::filesystem::path& executable);

/// POV-Ray's include search path: the `Library_Path` entries of the system
/// povray.ini (/etc/povray/3.7/povray.ini), or the Debian default folders when
/// it cannot be read.
std::vector<std::filesystem::path> povrayLibraryPaths();

/// What determines the command line of one frame.
struct PovrayFrameCommand {
    std::filesystem::path sceneFile;   ///< +I: the frame's scene, relative to the working dir
    std::filesystem::path outputFile;  ///< +O: a PNG, relative to the working dir
    std::filesystem::path includeDir;  ///< +L: the folder of the path's scene
    int width = 320;
    int height = 240;
    double time = 0.0;  ///< +K: the scene's `clock`
    RenderQuality quality = RenderQuality::Preview;
    int threads = 1;  ///< +WT
    /// When set, the include folder reaches povray through this INI file
    /// (relative to the working dir; povrayLibraryIniText) instead of `+L`,
    /// which POV-Ray splits at a space, `'` or `$(`. `flypath emit` leaves it
    /// empty: its render.sh keeps `+L`.
    std::filesystem::path libraryIni;
};

/// The options that determine the image (everything but file names, the
/// include path and the thread count), in the order they are passed: hashed by
/// the manifest. The include path (+L) is the scene's folder, a location: the
/// manifest hashes the files found there by content and relative name
/// instead, so that the same inputs at another mount point hash alike.
std::vector<std::string> povrayImageOptions(const PovrayFrameCommand& command);

/// povrayImageOptions but the last, the clock: what every frame of a run shares.
std::vector<std::string> povrayPictureOptions(const PovrayFrameCommand& command);

/// The last of povrayImageOptions: `+K` and the frame's clock, exactly.
std::string povrayClockOption(double time);

/// The full argument list after the program name: `-D` (no display), `+I`,
/// `+O`, then povrayImageOptions (`+FN` (PNG), `+W`/`+H`, antialiasing,
/// `+K`), `+L` (or the libraryIni file in its place), `+WT`. Shell-outs stay
/// forbidden by povray.conf; nothing here loosens it.
std::vector<std::string> povrayArguments(const PovrayFrameCommand& command);

/// True when an INI file can name `folder` as it is: printable ASCII without
/// `"`. Measured with POV-Ray 3.7.0.10: a quoted Library_Path holds spaces,
/// `'`, `$(`, `;`, `#`, `=` and backslashes, but POV-Ray turns each non-ASCII
/// character of an option into a space and a `"` ends the value.
bool povrayIniCanName(const std::filesystem::path& folder);

/// The INI text that adds `folder` to POV-Ray's include search path:
/// `Library_Path="FOLDER"`. Throws InternalError when !povrayIniCanName.
std::string povrayLibraryIniText(const std::filesystem::path& folder);

/// The first error messages of a POV-Ray log (continuation lines joined),
/// e.g. "File 'gallery.pov' line 12: Parse Error: Expected ...". Skips the
/// warnings flypath makes harmless ("More than one camera in scene", missing
/// assumed_gamma) and the banner.
std::vector<std::string> povrayErrorLines(const std::string& log, size_t maxLines = 6);

/// When the log shows that POV-Ray's I/O restrictions (povray.conf) refused a
/// file, a message naming that file and the configuration; else empty.
std::string povrayIoRefusal(const std::string& log);

/// True when the log shows the scene itself at fault: a parse error, or an
/// I/O restriction refusing one of its files. Another run of povray would
/// fail the same way, so such a frame is not tried again.
bool povrayBlamesScene(const std::string& log);

/// The last `count` non-empty lines of a log, trimmed: what a failure report
/// quotes when POV-Ray printed no error message that povrayErrorLines finds.
std::vector<std::string> lastLogLines(const std::string& log, size_t count = 3);

/// True when a warning line is one flypath hides from the user: the "More
/// than one camera" warning its own camera causes in third-party scenes.
bool isHiddenPovrayWarning(const std::string& line);

}  // namespace flypath
