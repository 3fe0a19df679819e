#include "commands/import_command.h"

#include <unistd.h>
#include <ostream>
#include <system_error>

#include "blender/blender_tool.h"
#include "blender/imported_path.h"
#include "core/atomic_file.h"
#include "core/error.h"

namespace flypath {

namespace fs = std::filesystem;

namespace {

// A private folder for the reader script and its dump, removed however the import ends.
class ScratchDir {
  public:
    ScratchDir()
        : dir_(fs::temp_directory_path() / ("flypath-import-" + std::to_string(getpid()))) {
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    ~ScratchDir() {
        std::error_code ignored;
        fs::remove_all(dir_, ignored);
    }
    ScratchDir(const ScratchDir&) = delete;
    ScratchDir& operator=(const ScratchDir&) = delete;
    const fs::path& path() const { return dir_; }

  private:
    fs::path dir_;
};

// The last lines of Blender's log, for an error message.
std::string logTail(const fs::path& log, int lines = 8) {
    const std::string text = tryReadWholeFile(log).value_or("");
    if (text.empty())  // a Blender that printed nothing (or is not Blender)
        return "(empty)";
    std::size_t start = text.size();
    while (lines-- >= 0 && start > 0) {
        const std::size_t newline = text.rfind('\n', start - 1);
        if (newline == std::string::npos)
            return text;
        start = newline;
    }
    return text.substr(start + 1);
}

}  // namespace

int runImport(const ImportOptions& options, std::ostream& out, std::ostream& err) {
    std::error_code ec;
    if (!fs::is_regular_file(options.scene, ec))
        throw Error(ExitCode::IoError,
                    "cannot read '" + options.scene.string() + "': no such file");
    const fs::path blender = blender::findBlender(options.blender);
    const ScratchDir scratch;
    const fs::path script = scratch.path() / "read_camera.py";
    const fs::path dump = scratch.path() / "camera.txt";
    const fs::path log = scratch.path() / "blender.log";
    writeFileAtomically(script, blender::cameraReaderScript());
    const fs::path scene = fs::absolute(options.scene);
    std::vector<std::string> args = {scene.string(), "--python",    script.string(),
                                     "--",           dump.string(), scene.string()};
    if (!options.camera.empty())
        args.push_back(options.camera);
    if (options.verbose) {
        err << "flypath: import: running " << blender.string() << " -b on " << scene.string()
            << " to read camera "
            << (options.camera.empty() ? "(the scene's)" : "'" + options.camera + "'") << '\n';
    }
    const ExitStatus status = blender::runBlender(blender, args, log);
    const std::optional<std::string> text = tryReadWholeFile(dump);
    if (!status.ok() || !text) {
        throw Error(ExitCode::IoError, "Blender could not read '" + options.scene.string() + "' (" +
                                           status.describe() + "); the end of its log:\n" +
                                           logTail(log));
    }
    const blender::CameraDump camera = blender::parseCameraDump(*text);
    if (!camera.error.empty())
        throw Error(ExitCode::BadInput, options.scene.string() + ": " + camera.error);

    if (options.verbose) {
        err << "flypath: import: read " << camera.frames.size() << " frames of camera '"
            << camera.camera << "'" << (options.everyFrame ? ", one key per frame" : "") << '\n';
    }
    const blender::ImportedPath path =
        blender::importedPath(camera, options.everyFrame, options.scene.filename().string());
    writeFileAtomically(options.output, path.yaml);
    for (const std::string& warning : path.warnings)
        err << "flypath: warning: " << warning << '\n';
    out << "wrote " << options.output.string() << ": camera '" << camera.camera << "', "
        << path.keys << " keys, orientation " << path.orientation << ", Blender frames "
        << camera.frames.front().frame << "-" << camera.frames.back().frame << " at " << camera.fps
        << " fps\n";
    return 0;
}

}  // namespace flypath
