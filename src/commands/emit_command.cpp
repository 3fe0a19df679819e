#include "commands/emit_command.h"

#include <algorithm>
#include <ostream>
#include <set>
#include <system_error>

#include "blender/camera_export.h"
#include "commands/render_command.h"
#include "commands/shell_words.h"
#include "core/atomic_file.h"
#include "core/exact_number.h"
#include "path/path_file.h"
#include "path/sampling.h"
#include "pov/scene_dependencies.h"
#include "pov/scene_writer.h"
#include "render/blender/blender_backend.h"
#include "render/frame_spec.h"
#include "render/output_layout.h"
#include "render/povray/povray_jobs.h"

namespace flypath {

namespace fs = std::filesystem;

namespace {

// The script's fixed part: options, the frame spec, skipping, the parallel
// run through xargs (each frame a `--one` call of the script itself), the
// temporary name renamed after povray exits 0, and the summary line.
constexpr const char* kScriptBody = R"SH(
# One frame: povray writes frames/NAME.tmp-sh-PID.png, renamed once it exits 0.
render_one() {
  name=$(name_of "$1")
  clock_of "$1"
  tmp="frames/$name.tmp-sh-$$.png"
  # $common and $library hold plain words (no spaces, no quotes).
  # shellcheck disable=SC2086
  if "$povray" -D "+Ipov/$name.pov" "+O$tmp" $common "+K$clock" $library "+WT$threads" \
       >"logs/$name.log" 2>&1 && [ -s "$tmp" ] && mv -f "$tmp" "frames/$name.png"; then
    echo "$name rendered"
    return 0
  fi
  rm -f "$tmp"
  echo "$name failed (logs/$name.log)"
  return 1
}

usage() {
  echo "usage: ./render.sh [-j JOBS] [FRAMES]   FRAMES as flypath takes them: 0-99, 0-99x2, 5,9,20-30" >&2
  exit 2
}

# The frame numbers of a spec, one per line; exits 2 on a bad item.
expand() {
  printf '%s\n' "$1" | tr ',' '\n' | while IFS= read -r item; do
    case $item in ''|*[!0-9x-]*) echo "render.sh: '$item' is not a frame, A-B or A-BxS" >&2; exit 2 ;; esac
    range=${item%%x*}
    step=1
    case $item in *x*) step=${item#*x} ;; esac
    first=${range%%-*}
    last=${range#*-}
    for n in "$first" "$last" "$step"; do
      case $n in ''|*[!0-9]*) echo "render.sh: '$item' is not a frame, A-B or A-BxS" >&2; exit 2 ;; esac
    done
    [ "$step" -ge 1 ] || { echo "render.sh: '$item' has a step below 1" >&2; exit 2; }
    # expr, not $((...)): a leading 0 would make sh read the number as octal.
    i=$(expr "$first" + 0)
    step=$(expr "$step" + 0)
    while [ "$i" -le "$last" ]; do echo "$i"; i=$(expr "$i" + "$step"); done
  done
}

cd "$(dirname "$0")" || exit 1
self="./$(basename "$0")"
povray=${POVRAY:-$default_povray}
threads=${THREADS:-$default_threads}
if [ "${1:-}" = --one ]; then render_one "$2"; exit $?; fi

jobs=$(( $(nproc 2>/dev/null || echo 1) * 8 ))
while [ $# -gt 0 ]; do
  case $1 in
    -j) [ $# -ge 2 ] || usage; jobs=$2; shift 2 ;;
    -h|--help) usage ;;
    -*) usage ;;
    *) break ;;
  esac
done
[ $# -le 1 ] || usage
case $jobs in ''|*[!0-9]*|0) echo "render.sh: -j wants a whole number >= 1" >&2; exit 2 ;; esac
if [ $# -eq 1 ]; then
  frames=$(expand "$1") || exit 2
else
  frames=$(for f in pov/frame_*.pov; do
    [ -e "$f" ] || continue
    f=${f#pov/frame_}
    expr "${f%.pov}" - "$start_number"
  done)
fi
mkdir -p frames logs || exit 1
todo=""
skipped=0
for frame in $frames; do
  name=$(name_of "$frame")
  [ -f "pov/$name.pov" ] || { echo "render.sh: frame $frame was not emitted (no pov/$name.pov)" >&2; exit 2; }
  if [ -s "frames/$name.png" ]; then skipped=$((skipped + 1)); else todo="$todo $frame"; fi
done
out="logs/render.sh.$$.out"
export POVRAY="$povray" THREADS="$threads"
# shellcheck disable=SC2086
printf '%s\n' $todo | grep . | xargs -r -n 1 -P "$jobs" "$self" --one | tee "$out"
rendered=$(grep -c ' rendered$' "$out")
failed=$(grep -c ' failed (' "$out")
rm -f "$out"
echo "rendered $rendered, skipped $skipped, failed $failed"
[ "$failed" -eq 0 ] || exit 3
)SH";

}  // namespace

std::string renderScript(const RenderSetup& setup, const RenderOptions& options,
                         const std::vector<FrameJob>& jobs, const std::string& povray,
                         const std::string& library) {
    std::string script =
        "#!/bin/sh\n"
        "# Written by flypath emit: renders this folder's frames with POV-Ray 3.7, in parallel.\n"
        "#   ./render.sh [-j JOBS] [FRAMES]\n"
        "# FRAMES as flypath takes them (0-99, 0-99x2, 5,9,20-30; default: every emitted frame).\n"
        "# Run it from anywhere: frames go to frames/, logs to logs/ beside it. Frames already in\n"
        "# frames/ are skipped; a frame is written under a temporary name and renamed once povray\n"
        "# exits 0. JOBS: povray processes at once (default 8 per CPU). POVRAY names the program,\n"
        "# THREADS its render threads (default: emit's --threads). Exits 0, 2 (bad arguments)\n"
        "# or 3 (some frames failed).\n"
        "set -u\n"
        "default_povray=" +
        shellQuote(povray) + "\n";
    // +WT: the threads `render` gives a process, before its last wave (render/runner_launch.cpp).
    script += "default_threads=" + std::to_string(std::max(1, options.threadsPerProcess)) + "\n";
    std::string common;
    const std::vector<std::string> image =
        jobs.empty() ? std::vector<std::string>{}
                     : povrayImageOptions(frameCommand(setup, options, jobs.front()));
    for (const std::string& option : image) {
        if (option.rfind("+K", 0) != 0)
            common += (common.empty() ? "" : " ") + option;
    }
    // Frame files are named as `flypath render` names them (OutputLayout).
    const FrameNaming naming = options.naming.value_or(FrameNaming{});
    script += "name_format='frame_%0" + std::to_string(naming.digits) + "d'\n";
    // Frame N is file number N + start_number (`--start-number`); FRAMES count from 0.
    script += "start_number=" + std::to_string(naming.startNumber) + "\n";
    script +=
        "# A frame's file name without its extension.\n"
        "name_of() { printf \"$name_format\" \"$(expr \"$1\" + \"$start_number\")\"; }\n";
    script += "common=" + shellQuote(common) + "\n";
    script += "library=" + shellQuote(library) + "\n";
    script += "# POV-Ray's clock for each frame.\nclock_of() {\n  case $1 in\n";
    for (const FrameJob& job : jobs)
        script += "    " + std::to_string(job.frame) +
                  ") clock=" + exactNumber(job.time, "render.sh") + " ;;\n";
    script += "    *) clock=0 ;;\n  esac\n}\n";
    return script + kScriptBody;
}

namespace {

void makeExecutable(const fs::path& script) {
    std::error_code ec;
    fs::permissions(script, fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec,
                    fs::perm_options::add, ec);
    if (ec) {
        throw Error(ExitCode::IoError,
                    "cannot make '" + script.string() + "' executable: " + ec.message());
    }
}

// The Blender form of emit: the same files `render` would hand Blender, and a render.sh
// that runs them in one process from OUTDIR.
int emitForBlender(const EmitCommandOptions& options, const PreparedFrames& prepared,
                   std::ostream& out) {
    const fs::path& outDir = prepared.outDir;
    // Named as `render` names the frames (--start-number included).
    const FrameNaming naming = prepared.render.naming.value_or(FrameNaming{});
    const OutputLayout relative({}, naming);
    const OutputLayout layout(outDir, naming);
    const int width = prepared.render.width.value_or(prepared.path.width);
    const int height = prepared.render.height.value_or(prepared.path.height);
    const std::vector<FrameJob> jobs = blenderFrameJobs(prepared.poses, prepared.render);
    std::string chunk;
    for (const FrameJob& job : jobs) {
        writeFileAtomically(layout.blenderPose(job.frame), job.sceneText);
        chunk += std::to_string(job.frame) + "\t" + relative.blenderPose(job.frame).string() +
                 "\t" + relative.image(job.frame).string() + "\n";
    }
    const fs::path chunkFile = relative.blenderChunk(jobs.front().frame, jobs.back().frame);
    writeFileAtomically(outDir / chunkFile, chunk);
    writeFileAtomically(layout.blenderDriver(), blender::blenderRenderScript());
    blender::CameraExport camera;
    camera.path = &prepared.path;
    camera.poses = prepared.poses;
    camera.orientationName = std::string(toString(prepared.path.orientation));
    writeFileAtomically(outDir / "camera.py", blender::blenderCameraScript(camera));

    // The command line `render` runs, with the program as given and paths relative to OUTDIR.
    BlenderChunkCommand command;
    command.threads = prepared.render.threadsPerProcess;
    command.blend = fs::absolute(prepared.path.blenderScene);
    command.driver = relative.blenderDriver();
    command.chunkFile = chunkFile;
    command.engine = options.blender.engine;
    command.samples = options.blender.samples;
    command.width = width;
    command.height = height;
    std::string line = shellQuote(options.blender.program);
    for (const std::string& word : blenderChunkArguments(command))
        line += " " + shellQuote(word);
    const fs::path script = outDir / "render.sh";
    writeFileAtomically(script,
                        "#!/bin/sh\n"
                        "# Generated by flypath emit: every frame in one Blender process.\n"
                        "# Frames go to frames/ beside it; camera.py keys the same camera\n"
                        "# for use in Blender itself.\n"
                        "cd \"$(dirname \"$0\")\" || exit 1\n"
                        "mkdir -p frames || exit 1\n" +
                            line + "\n");
    makeExecutable(script);
    out << "wrote " << jobs.size() << (jobs.size() == 1 ? " pose" : " poses") << " to "
        << layout.blenderDir().string() << ", " << (outDir / "camera.py").string() << " and "
        << script.string() << '\n';
    return 0;
}

}  // namespace

int runEmit(const EmitCommandOptions& options, std::ostream& out, std::ostream& err) {
    const PreparedFrames prepared =
        prepareFrames(options.pathFile, options.outDir, options.orientation, options.frames,
                      options.size, options.render, err);
    if (chooseRenderer(prepared.path, options.renderer) == Renderer::Blender) {
        // A .blend names the files it reads (images, linked libraries) by absolute paths or
        // relative to itself, and only Blender can rewrite them: a copy would still read the
        // originals, or nothing, on another machine.
        if (options.bundle) {
            throw Error(ExitCode::BadInput,
                        "--bundle copies POV-Ray scenes; a Blender scene (" +
                            prepared.path.blenderScene.string() +
                            ") cannot be bundled, since the files it reads are named inside the "
                            ".blend: emit without --bundle (render.sh reads the .blend where it "
                            "is), or render with `flypath farm slurm` on nodes that share its "
                            "folder");
        }
        return emitForBlender(options, prepared, out);
    }
    const RenderOptions& render = prepared.render;
    const RenderSetup setup = renderSetup(prepared.path, render);
    const std::vector<FrameJob> jobs = frameJobs(prepared.path, prepared.poses, render);
    const fs::path& outDir = prepared.outDir;
    const OutputLayout layout(outDir, render.naming.value_or(FrameNaming{}));

    // How povray reaches the scene's folder: the bundle's copy by relative
    // names, else the folder itself through an INI file (a +L option is split
    // at spaces, `'` and `$(`).
    std::string library;
    int copied = 0;
    if (options.bundle) {
        const std::vector<fs::path> libraryPaths = povrayLibraryPaths();
        const fs::path bundleRoot = fs::absolute(outDir).lexically_normal();
        for (const fs::path& file : sceneDependencies(setup.sceneFile, libraryPaths)) {
            const std::string name = portableDependencyName(file, setup.sceneFile, libraryPaths);
            const std::string prefix = "<library>/";
            const fs::path target =
                (name.rfind(prefix, 0) == 0
                     ? bundleRoot / kBundleLibraryDir / name.substr(prefix.size())
                     : bundleRoot / kBundleSceneDir / name)
                    .lexically_normal();
            const fs::path inside = target.lexically_relative(bundleRoot);
            if (inside.empty() || *inside.begin() == "..") {
                err << "flypath: warning: " << file.string()
                    << " lies outside the scene's folder, too far up to copy into the bundle; "
                       "the bundle renders only where it is at the same place\n";
                continue;
            }
            writeFileAtomically(target, readWholeFile(file));
            ++copied;
        }
        library = std::string("+L") + kBundleSceneDir + " +L" + kBundleLibraryDir;
    } else {
        const fs::path folder = fs::absolute(setup.sceneFile).lexically_normal().parent_path();
        if (!povrayIniCanName(folder)) {
            throw Error(ExitCode::BadInput,
                        "the scene's folder '" + folder.string() +
                            "' cannot be named to POV-Ray in an INI file (non-ASCII or a '\"'): "
                            "use --bundle, which copies the scene into OUTDIR");
        }
        const fs::path ini = OutputLayout().povDir() / "library.ini";  // relative to OUTDIR
        writeFileAtomically(outDir / ini, povrayLibraryIniText(folder));
        library = ini.string();
    }

    std::set<fs::path> scenes;
    for (const FrameJob& job : jobs) {
        writeFileAtomically(layout.scene(job.frame), job.sceneText);
        scenes.insert(layout.scene(job.frame).filename());
    }
    // An earlier emit's frames that this one does not have would otherwise
    // stay and be rendered by render.sh.
    int removed = 0;
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(layout.povDir(), ec)) {
        const std::string file = entry.path().filename().string();
        if (file.rfind("frame_", 0) == 0 && entry.path().extension() == ".pov" &&
            !scenes.count(entry.path().filename())) {
            std::error_code removeError;
            if (fs::remove(entry.path(), removeError))
                ++removed;
        }
    }

    const fs::path script = outDir / "render.sh";
    writeFileAtomically(script, renderScript(setup, render, jobs, render.povray, library));
    makeExecutable(script);
    out << "wrote " << jobs.size() << (jobs.size() == 1 ? " scene" : " scenes") << " to "
        << layout.povDir().string() << " and " << script.string();
    if (options.bundle)
        out << ", and copied " << copied << (copied == 1 ? " scene file" : " scene files");
    if (removed > 0)
        out << "; removed " << removed << " scenes of frames no longer emitted";
    out << '\n';
    return 0;
}

}  // namespace flypath
