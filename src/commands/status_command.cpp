#include "commands/status_command.h"

#include <algorithm>
#include <ostream>
#include <system_error>

#include "commands/farm_settings.h"
#include "commands/render_command.h"
#include "core/error.h"
#include "core/json_text.h"
#include "render/frame_spec.h"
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

std::string jsonList(const std::vector<int>& values) {
    std::string json = "[";
    for (std::size_t i = 0; i < values.size(); ++i)
        json += (i ? ", " : "") + std::to_string(values[i]);
    return json + "]";
}

bool contains(const std::vector<int>& sorted, int frame) {
    return std::binary_search(sorted.begin(), sorted.end(), frame);
}

}  // namespace

OutputStatus outputStatus(const StatusCommandOptions& options, std::ostream& err) {
    std::optional<FarmSettings> farm = readFarmSettings(options.outDir);
    OutputStatus status;
    if (!farm) {
        if (options.pathFile.empty()) {
            throw Error(ExitCode::BadInput,
                        "'" + options.outDir.string() +
                            "' was not made by `flypath farm` (no farm/render.yaml): give the "
                            "path file it renders with --path");
        }
        farm = FarmSettings{};
        farm->pathFile = options.pathFile;
    } else {
        status.chunkSize = farm->chunkSize;
    }
    RenderOptions render;
    render.quality = farm->quality;
    render.povray = farm->povray;
    render.frameCheck = pngIsWhole;  // a frame is done when its PNG is whole
    const PreparedFrames prepared = prepareFrames(farm->pathFile, options.outDir, farm->orientation,
                                                  farm->frames, farm->size, render, err);
    const RenderRunner runner(renderSetup(prepared.path, prepared.render), prepared.render);
    const std::vector<FrameJob> jobs = frameJobs(prepared.path, prepared.poses, prepared.render);

    RenderManifest manifest;
    try {
        manifest = loadOutputManifest(options.outDir);
    } catch (const UnknownManifestVersion&) {
        throw;
    } catch (const Error& e) {
        err << "flypath: warning: " << e.what() << "; counting every frame as not done\n";
    }
    const OutputLayout layout(options.outDir);
    const RenderSetup& setup = runner.setup();
    for (const FrameJob& job : jobs) {
        status.selection.push_back(job.frame);
        if (!render.frameCheck(layout.image(job.frame), setup.width, setup.height)) {
            status.missing.push_back(job.frame);
            continue;
        }
        const ManifestEntry* entry = manifest.find(job.frame);
        if (entry && entry->hash == runner.contentHash(job)) {
            status.done.push_back(job.frame);
        } else {
            status.stale.push_back(job.frame);
        }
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
        // The layout by hand, as sample's; the string through nlohmann-json, so that a
        // folder name that is not UTF-8 is still valid JSON.
        out << "{\n  \"outdir\": " << dumpJson(options.outDir.string())
            << ",\n  \"complete\": " << (status.complete() ? "true" : "false")
            << ",\n  \"selected\": " << status.selection.size()
            << ",\n  \"done\": " << status.done.size()
            << ",\n  \"missing_frames\": " << jsonList(status.missing)
            << ",\n  \"stale_frames\": " << jsonList(status.stale);
        if (status.chunkSize > 0) {
            out << ",\n  \"chunk_size\": " << status.chunkSize
                << ",\n  \"chunks\": " << chunkCount(status.selection.size(), status.chunkSize)
                << ",\n  \"incomplete_chunks\": [";
            for (std::size_t i = 0; i < status.incompleteChunks.size(); ++i) {
                const int k = status.incompleteChunks[i];
                const std::vector<int> chunk = frameChunk(status.selection, status.chunkSize, k);
                std::vector<int> missing;
                std::vector<int> stale;
                for (const int frame : chunk) {
                    if (contains(status.missing, frame))
                        missing.push_back(frame);
                    if (contains(status.stale, frame))
                        stale.push_back(frame);
                }
                out << (i ? ",\n" : "\n") << "    {\"chunk\": " << k
                    << ", \"first\": " << chunk.front() << ", \"last\": " << chunk.back()
                    << ", \"missing_frames\": " << jsonList(missing)
                    << ", \"stale_frames\": " << jsonList(stale) << "}";
            }
            out << (status.incompleteChunks.empty() ? "]" : "\n  ]");
        }
        out << "\n}\n";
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
