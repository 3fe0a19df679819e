#include "commands/status_command.h"

#include <algorithm>
#include <iterator>
#include <map>
#include <ostream>
#include <system_error>

#include <nlohmann/json.hpp>

#include "commands/render_command.h"
#include "core/child_process.h"
#include "core/error.h"
#include "core/json_text.h"
#include "core/messages.h"
#include "core/parallel_tasks.h"
#include "core/usable_cpus.h"
#include "render/farm_settings.h"
#include "render/frame_spec.h"
#include "render/frame_verifier.h"
#include "render/manifest.h"
#include "render/output_layout.h"
#include "render/png_check.h"
#include "render/render_runner.h"

namespace flypath {

namespace fs = std::filesystem;

namespace {

/// Sorted frames as ranges of consecutive numbers.
std::vector<FrameRange> rangesOf(const std::vector<int>& frames) {
    std::vector<FrameRange> ranges;
    for (const int frame : frames) {
        if (!ranges.empty() && ranges.back().last + 1 == frame) {
            ranges.back().last = frame;
        } else {
            ranges.push_back({frame, frame});
        }
    }
    return ranges;
}

std::string describe(const std::vector<int>& frames) {
    return describeFrameRanges(rangesOf(frames), 20);
}

using Json = nlohmann::ordered_json;

bool contains(const std::vector<int>& sorted, int frame) {
    return std::binary_search(sorted.begin(), sorted.end(), frame);
}

/// What an OUTDIR is checked against, and where that was read (for --verbose).
struct CheckedSettings {
    FarmSettings settings;
    int startNumber = 0;
    bool farm = false;
    std::string source;
    /// The programs farm/render.yaml names (what the farm's tasks run): a record to
    /// compare with, never run.
    std::string recordedPovray, recordedBlender;
};

/// Where `program` resolves to (findOnPath, then canonical), or the name itself:
/// for comparing two names of one program. Runs nothing.
std::string resolvedProgram(const std::string& program) {
    const std::optional<fs::path> found = findOnPath(program);
    if (!found)
        return program;
    std::error_code ec;
    const fs::path canonical = fs::canonical(*found, ec);
    return (ec ? *found : canonical).string();
}

/// A warning when the farm's tasks run another program than the one status hashes
/// with: their frames then count as stale, and the user should know why.
void noteOtherProgram(const std::string& recorded, const std::string& used, const std::string& flag,
                      const fs::path& settingsFile, std::ostream& notes) {
    if (recorded.empty() || resolvedProgram(recorded) == resolvedProgram(used))
        return;
    warn(notes) << settingsFile.string() << " says its tasks run '" << recorded
                << "'; status runs no program an OUTDIR names, and hashes with '" << used << "' ("
                << flag << "): frames rendered with another program count as stale (give " << flag
                << " to check against it)\n";
}

/// The settings `flypath render` recorded in the manifest.
FarmSettings settingsOfRecord(const RenderRecord& record, const fs::path& manifest) {
    const std::string what = "the render record in '" + manifest.string() + "'";
    FarmSettings settings;
    settings.pathFile = record.pathFile;
    settings.orientation = orientationModeNames().parse(record.orientation);
    if (!settings.orientation)
        throw Error(ExitCode::IoError, what + " names an unknown orientation mode");
    const std::optional<RenderQuality> quality = renderQualityNames().parse(record.quality);
    if (!quality)
        throw Error(ExitCode::IoError, what + " names an unknown quality");
    settings.quality = *quality;
    if (record.width > 0 && record.height > 0)
        settings.size = std::to_string(record.width) + "x" + std::to_string(record.height);
    settings.frames = record.selection;
    return settings;
}

CheckedSettings checkedSettings(const StatusCommandOptions& options,
                                const RenderManifest& manifest) {
    CheckedSettings checked;
    if (std::optional<FarmSettings> farm = readFarmSettings(options.outDir)) {
        checked.settings = std::move(*farm);
        checked.farm = true;
        checked.source = farmSettingsFile(options.outDir).string();
        // A shared OUTDIR is writable by others: the programs come from this command
        // line (or PATH), never from a file in it.
        checked.recordedPovray = checked.settings.povray;
        checked.recordedBlender = checked.settings.blender.program;
        checked.settings.povray = options.povray;
        checked.settings.blender.program = options.blender.program;
        return checked;
    }
    const fs::path manifestPath = manifestFile(options.outDir);
    if (manifest.record()) {
        checked.settings = settingsOfRecord(*manifest.record(), manifestPath);
        checked.startNumber = manifest.record()->startNumber;
        checked.source = "the render record in " + manifestPath.string();
        std::error_code ec;
        if (options.pathFile.empty() && !fs::exists(checked.settings.pathFile, ec)) {
            throw Error(ExitCode::BadInput,
                        "'" + checked.settings.pathFile.string() + "', the path file " +
                            manifestPath.string() +
                            " records, is not there (moved, or on another mount): give it with "
                            "--path");
        }
    } else if (options.pathFile.empty()) {
        throw Error(ExitCode::BadInput,
                    "'" + options.outDir.string() +
                        "' holds no record of what it renders (no farm/render.yaml, no render "
                        "record in manifest.json: lock-free runs write none): give the path "
                        "file it renders with --path");
    } else {
        checked.source = "--path";
    }
    if (!options.pathFile.empty())
        checked.settings.pathFile = options.pathFile;
    checked.settings.povray = options.povray;
    checked.settings.renderer = options.renderer;
    checked.settings.blender = options.blender;
    return checked;
}

/// What status finds for one frame.
enum class FrameState : unsigned char { Done, Missing, Stale };

/// The manifest's entries of a task's frames, found by walking its map in frame order
/// rather than searching it for each frame: a million searches of a million entries
/// took 0.5 CPU-s (issue 22). Frames out of order are searched for.
class EntryCursor {
  public:
    explicit EntryCursor(const std::map<int, ManifestEntry>& entries)
        : entries_(entries), at_(entries.begin()) {}

    /// `frame`'s entry, or null.
    const ManifestEntry* find(int frame) {
        constexpr int kSteps = 4;  // further ahead, a search is cheaper
        int steps = 0;
        if (at_ != entries_.begin() && std::prev(at_)->first >= frame)
            steps = kSteps;  // behind the cursor
        for (; steps < kSteps && at_ != entries_.end() && at_->first < frame; ++steps)
            ++at_;
        if (steps == kSteps)
            at_ = entries_.lower_bound(frame);
        return at_ != entries_.end() && at_->first == frame ? &at_->second : nullptr;
    }

  private:
    const std::map<int, ManifestEntry>& entries_;
    std::map<int, ManifestEntry>::const_iterator at_;  ///< the first entry past the last frame
};

/// Each frame's state: its image whole (its stamp the manifest's, or render's frame
/// check: render/frame_verifier.h), its hash compared with the manifest's. The frames
/// are checked on every usable core, in tasks of kFramesPerTask, and each task makes its
/// frames' jobs one after another in one FrameJob: a million frames' jobs at once took
/// 800 MB, and a fresh job a frame spent most of status's time in malloc and page faults
/// (issue 22). The result does not depend on how many cores.
class FrameStates {
  public:
    FrameStates(FrameJobMaker make, const RenderRunner& runner, const RenderManifest& manifest,
                const OutputLayout& layout, FrameCheck check, bool full)
        : make_(std::move(make)),
          runner_(runner),
          manifest_(manifest),
          verifier_(layout, std::move(check), runner.setup().width, runner.setup().height, full) {}

    std::vector<FrameState> of(const std::vector<const Pose*>& poses) const {
        if (!poses.empty())
            runner_.backend().invariantHash();  // the renderer's identity, once, on this thread
        std::vector<FrameState> states(poses.size());
        const std::size_t tasks = (poses.size() + kFramesPerTask - 1) / kFramesPerTask;
        runTasks(tasks, usableCpuCount(), [&](std::size_t task) {
            FrameJob job;
            EntryCursor entries(manifest_.frames());
            const std::size_t end = std::min(poses.size(), (task + 1) * kFramesPerTask);
            for (std::size_t i = task * kFramesPerTask; i < end; ++i)
                states[i] = stateOf(*poses[i], entries.find(poses[i]->frame), job);
        });
        return states;
    }

  private:
    static constexpr std::size_t kFramesPerTask = 1024;

    /// `pose`'s state against its manifest `entry` (null: none); `job` is the task's,
    /// made over for this frame.
    FrameState stateOf(const Pose& pose, const ManifestEntry* entry, FrameJob& job) const {
        make_(pose, job);  // for a missing frame too: a pose the renderer refuses is an error
        if (!verifier_.verify(pose.frame, entry).whole)
            return FrameState::Missing;
        return entry && entry->hash == runner_.contentHash(job) ? FrameState::Done
                                                                : FrameState::Stale;
    }

    FrameJobMaker make_;
    const RenderRunner& runner_;
    const RenderManifest& manifest_;
    FrameVerifier verifier_;
};

}  // namespace

OutputStatus outputStatus(const StatusCommandOptions& options, std::ostream& err) {
    std::ostream discarded(nullptr);  // no buffer: writes nothing
    std::ostream& notes = options.quiet ? discarded : err;
    RenderManifest manifest;
    try {
        manifest = loadOutputManifest(options.outDir);
    } catch (const UnknownManifestVersion&) {
        throw;
    } catch (const Error& e) {
        warn(notes) << e.what() << "; counting every frame as not done\n";
    }
    const CheckedSettings checked = checkedSettings(options, manifest);
    const FarmSettings& settings = checked.settings;
    OutputStatus status;
    if (checked.farm)
        status.chunkSize = settings.chunkSize;

    RenderOptions render;
    render.quality = settings.quality;
    render.povray = settings.povray;
    render.naming = FrameNaming{4, checked.startNumber};
    render.frameCheck = pngIsWhole;  // a frame is done when its PNG is whole
    const PreparedFrames prepared =
        prepareFrames(settings.pathFile, options.outDir, settings.orientation, settings.frames,
                      settings.size, render, notes);
    // The runner and jobs the render used: the same hashes.
    const Renderer renderer = chooseRenderer(prepared.path, settings.renderer);
    if (checked.farm) {
        const bool blender = renderer == Renderer::Blender;
        noteOtherProgram(blender ? checked.recordedBlender : checked.recordedPovray,
                         blender ? settings.blender.program : settings.povray,
                         blender ? "--blender" : "--povray", farmSettingsFile(options.outDir),
                         notes);
    }
    const RenderRunner runner =
        makeRunner({renderer, settings.blender}, prepared.path, prepared.render, options.outDir);
    const std::vector<const Pose*> poses = selectedPoses(prepared.poses, prepared.render);
    if (options.verbose) {
        say(err) << "status: " << poses.size() << " frames of " << settings.pathFile.string()
                 << " (from " << checked.source << "), rendered with "
                 << rendererNames().nameOf(renderer) << " over "
                 << runner.setup().sceneFile.string() << " at " << runner.setup().width << "x"
                 << runner.setup().height << '\n';
    }

    const FrameStates states{
        rendererJobMaker(renderer, prepared.path, prepared.render),
        runner,
        manifest,
        OutputLayout(options.outDir, prepared.render.naming.value_or(FrameNaming{})),
        prepared.render.frameCheck,
        options.full};
    const std::vector<FrameState> frameStates = states.of(poses);
    status.selection.reserve(poses.size());
    for (std::size_t i = 0; i < poses.size(); ++i) {
        const int frame = poses[i]->frame;
        status.selection.push_back(frame);
        std::vector<int>& list = frameStates[i] == FrameState::Missing ? status.missing
                                 : frameStates[i] == FrameState::Done  ? status.done
                                                                       : status.stale;
        list.push_back(frame);
    }
    if (status.chunkSize > 0) {
        const int chunks = chunkCount(status.selection.size(), status.chunkSize);
        for (int k = 0; k < chunks; ++k) {
            for (const int frame : frameChunk(status.selection, status.chunkSize, k)) {
                if (!contains(status.done, frame)) {
                    status.incompleteChunks.push_back(k);
                    break;
                }
            }
        }
    }
    return status;
}

namespace {

/// The status as JSON: outdir, complete, selected, done, missing_frames,
/// stale_frames and, for a farm OUTDIR, chunk_size, chunks and
/// incomplete_chunks ({chunk, first, last, missing_frames, stale_frames}).
Json statusJson(const fs::path& outDir, const OutputStatus& status) {
    Json json = {{"outdir", outDir.string()},           {"complete", status.complete()},
                 {"selected", status.selection.size()}, {"done", status.done.size()},
                 {"missing_frames", status.missing},    {"stale_frames", status.stale}};
    if (status.chunkSize > 0) {
        json["chunk_size"] = status.chunkSize;
        json["chunks"] = chunkCount(status.selection.size(), status.chunkSize);
        Json chunks = Json::array();
        for (const int k : status.incompleteChunks) {
            const std::vector<int> chunk = frameChunk(status.selection, status.chunkSize, k);
            std::vector<int> missing;
            std::vector<int> stale;
            for (const int frame : chunk) {
                if (contains(status.missing, frame))
                    missing.push_back(frame);
                if (contains(status.stale, frame))
                    stale.push_back(frame);
            }
            chunks.push_back({{"chunk", k},
                              {"first", chunk.front()},
                              {"last", chunk.back()},
                              {"missing_frames", missing},
                              {"stale_frames", stale}});
        }
        json["incomplete_chunks"] = std::move(chunks);
    }
    return json;
}

/// One field per line, and one incomplete chunk per line.
/// `value` on one line with a space after each `,` and `:` (`[0, 1, 2]`,
/// `{"chunk": 1, "first": 10}`): the layout status --json has always had.
std::string oneLine(const Json& value) {
    if (!value.is_array() && !value.is_object())
        return dumpJson(value);
    std::string text = value.is_array() ? "[" : "{";
    const char* separator = "";
    for (const auto& [key, item] : value.items()) {
        text += separator;
        if (value.is_object())
            text += dumpJson(key) + ": ";
        text += oneLine(item);
        separator = ", ";
    }
    return text + (value.is_array() ? "]" : "}");
}

void printStatusJson(const Json& json, std::ostream& out) {
    const char* separator = "{\n  ";
    for (const auto& [key, value] : json.items()) {
        out << separator << dumpJson(key) << ": ";
        separator = ",\n  ";
        if (key != "incomplete_chunks" || value.empty()) {
            out << oneLine(value);
            continue;
        }
        const char* item = "[\n    ";
        for (const Json& chunk : value) {
            out << item << oneLine(chunk);
            item = ",\n    ";
        }
        out << "\n  ]";
    }
    out << "\n}\n";
}

}  // namespace

int runStatus(const StatusCommandOptions& options, std::ostream& out, std::ostream& err) {
    const OutputStatus status = outputStatus(options, err);
    const int code = status.complete() ? 0 : 1;
    if (options.incompleteChunks) {
        std::string list;
        for (const int k : status.incompleteChunks)
            list += (list.empty() ? "" : ",") + std::to_string(k);
        out << list << '\n';
        return code;
    }
    if (options.json) {
        printStatusJson(statusJson(options.outDir, status), out);
        return code;
    }
    out << options.outDir.string() << ": " << status.done.size() << " of "
        << status.selection.size() << " frames done, " << status.missing.size() << " missing, "
        << status.stale.size() << " stale\n";
    if (!status.missing.empty())
        out << "missing: " << describe(status.missing) << '\n';
    if (!status.stale.empty())
        out << "stale (the path would render them differently now): " << describe(status.stale)
            << '\n';
    if (status.chunkSize > 0) {
        const int chunks = chunkCount(status.selection.size(), status.chunkSize);
        out << "chunks of " << status.chunkSize << ": " << chunks - status.incompleteChunks.size()
            << " of " << chunks << " complete\n";
        for (const int k : status.incompleteChunks) {
            const std::vector<int> chunk = frameChunk(status.selection, status.chunkSize, k);
            std::vector<int> notDone;
            for (const int frame : chunk) {
                if (!contains(status.done, frame))
                    notDone.push_back(frame);
            }
            out << "chunk " << k << " (frames " << chunk.front() << " to " << chunk.back()
                << ") incomplete: " << describe(notDone) << '\n';
        }
    }
    return code;
}

}  // namespace flypath
