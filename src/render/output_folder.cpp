#include "render/output_folder.h"

#include <unistd.h>

#include <algorithm>
#include <numeric>
#include <ostream>
#include <string>
#include <system_error>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/input_file.h"
#include "core/messages.h"

namespace flypath {

namespace fs = std::filesystem;

std::vector<int> selectedFrames(const RenderRecord& record) {
    return parseFrameSpec(record.selection, record.frameCount);
}

int selectionStep(const std::vector<int>& frames) {
    int step = 0;
    for (std::size_t i = 1; i < frames.size(); ++i)
        step = std::gcd(step, frames[i] - frames[i - 1]);
    return std::max(step, 1);
}

std::optional<std::pair<int, int>> pngSize(const fs::path& file) {
    static const unsigned char kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    unsigned char header[24] = {};
    FileProblem problem;  // a FIFO or device in frames/ is no PNG, and is not waited on
    const UniqueFd fd = openRegularFile(file, problem);
    if (!fd.valid() || ::read(fd.get(), header, sizeof header) != sizeof header ||
        !std::equal(std::begin(kSignature), std::end(kSignature), header) ||
        std::string(reinterpret_cast<const char*>(header + 12), 4) != "IHDR") {
        return std::nullopt;
    }
    auto big = [&](int at) {
        return static_cast<int>((static_cast<unsigned>(header[at]) << 24) |
                                (static_cast<unsigned>(header[at + 1]) << 16) |
                                (static_cast<unsigned>(header[at + 2]) << 8) | header[at + 3]);
    };
    return std::make_pair(big(16), big(20));
}

namespace {

std::string sizeText(int width, int height) {
    return std::to_string(width) + "x" + std::to_string(height);
}

std::string namingText(const FrameNaming& naming) {
    return naming.stem(0) + ".png for frame 0";
}

/// What differs between the folder's record and this render's, in words
/// ("320x240, preview quality"), or empty when they agree.
std::string differences(const RenderRecord& old, const RenderRecord& now, std::string& was) {
    std::string is;
    auto add = [&](const std::string& before, const std::string& after) {
        was += (was.empty() ? "" : ", ") + before;
        is += (is.empty() ? "" : ", ") + after;
    };
    // The same file, or a file with the same bytes elsewhere (another node's mount).
    const bool samePath = old.pathFile == jsonText(now.pathFile) ||
                          (!old.pathHash.empty() && old.pathHash == now.pathHash);
    if (!samePath)
        add("of " + old.pathFile, "of " + jsonText(now.pathFile));
    if (old.width != now.width || old.height != now.height)
        add("at " + sizeText(old.width, old.height), "at " + sizeText(now.width, now.height));
    if (old.quality != now.quality)
        add(old.quality + " quality", now.quality + " quality");
    // A record without a mode (an older flypath's) says nothing about it.
    if (!old.orientation.empty() && old.orientation != now.orientation)
        add("in " + old.orientation + " orientation", "in " + now.orientation + " orientation");
    if (namingOf(old) != namingOf(now))
        add("named " + namingText(namingOf(old)), "named " + namingText(namingOf(now)));
    return is;
}

/// The folder name suggested for a render that does not belong in `outDir`.
fs::path otherFolder(const fs::path& outDir, const RenderRecord& old, const RenderRecord& now) {
    std::string name = outDir.filename().string();
    if (name.empty() || name == "." || name == "..")
        name = "out";
    if (old.width != now.width || old.height != now.height)
        name += "-" + sizeText(now.width, now.height);
    if (old.quality != now.quality)
        name += "-" + now.quality;
    if (!old.orientation.empty() && old.orientation != now.orientation)
        name += "-" + now.orientation;
    if (name == outDir.filename().string())
        name += "-2";
    return outDir.parent_path() / name;
}

/// A folder without a record (an older flypath's): the size of a frame of
/// another size than `now`'s, if any.
std::optional<std::pair<int, int>> otherSizedFrame(const std::vector<FrameName>& frames,
                                                   const OutputLayout& layout,
                                                   const RenderRecord& now) {
    for (const FrameName& f : frames) {
        const auto size = pngSize(layout.framesDir() / f.name());
        if (size && (size->first != now.width || size->second != now.height))
            return size;
    }
    return std::nullopt;
}

/// Removes every frame's files (frames/, pov/, logs/) and assemble's default
/// outputs: what --force replaces.
void removeAllFrames(const OutputLayout& layout) {
    std::error_code ec;
    for (const fs::path& dir : {layout.framesDir(), layout.povDir(), layout.logsDir()}) {
        for (const auto& entry : fs::directory_iterator(dir, ec)) {
            if (entry.path().filename().string().rfind("frame_", 0) == 0)
                fs::remove(entry.path(), ec);
        }
    }
    for (const char* output : {OutputLayout::kGif, OutputLayout::kMp4, OutputLayout::kSheet})
        fs::remove(layout.root() / output, ec);
}

std::vector<int> unionOf(std::vector<int> a, const std::vector<int>& b) {
    a.insert(a.end(), b.begin(), b.end());
    std::sort(a.begin(), a.end());
    a.erase(std::unique(a.begin(), a.end()), a.end());
    return a;
}

/// The frame files there, by name (a path each took 600 MB at a million frames).
std::vector<FrameName> framesIn(const OutputLayout& layout) {
    std::error_code ec;
    if (!fs::is_directory(layout.framesDir(), ec))
        return {};
    return scanFrameNames(layout.framesDir());
}

/// Forgets the entries of frames past the path's last; true when there were any.
bool eraseFramesPast(RenderManifest& manifest, int frameCount) {
    bool erased = false;
    for (auto it = manifest.frames().begin(); it != manifest.frames().end();) {
        const int frame = it->first;
        ++it;
        if (frame >= frameCount) {
            manifest.erase(frame);
            erased = true;
        }
    }
    return erased;
}

}  // namespace

FolderClaim claimOutputFolder(const fs::path& outDir, const RenderRecord& record, bool force,
                              std::ostream& err) {
    FolderClaim claim;
    claim.record = record;
    claim.record.pathFile = jsonText(record.pathFile);
    const OutputLayout layout(outDir, namingOf(record));
    const OutputDirLock lock(outDir);
    std::string problem;
    RenderManifest manifest = loadManifestForUpdate(outDir, problem);
    if (!problem.empty())
        warn(err) << problem << "; rendering every frame again\n";
    const std::string dropped = describeDroppedEntries(manifest, manifestFile(outDir));
    if (!dropped.empty())
        warn(err) << dropped << "\n";

    std::vector<FrameName> frames = framesIn(layout);
    const std::optional<RenderRecord>& old = manifest.record();
    // What the frames there are of: the record, or for a folder without one
    // (an older flypath's) this render's settings at the size its PNGs have.
    RenderRecord previous = claim.record;
    if (old) {
        previous = *old;
    } else if (const auto size = otherSizedFrame(frames, layout, record)) {
        previous.width = size->first;
        previous.height = size->second;
    }
    std::string was;
    const std::string is = differences(previous, record, was);
    const bool conflict = !is.empty() && !frames.empty();
    if (conflict && !force) {
        throw Error(ExitCode::BadInput,
                    outDir.string() + " holds frames " + was + "; this render is " + is +
                        ". An output folder holds the frames of one path at one size, "
                        "quality and orientation mode: render into another folder (e.g. -o " +
                        otherFolder(outDir, previous, record).string() +
                        "), or add --force to replace its frames");
    }
    if (conflict) {
        removeAllFrames(layout);
        manifest.clearFrames();
        frames.clear();
        claim.cleared = true;
        say(err) << "--force: removed the frames " << was << " from " << outDir.string() << "\n";
    }

    // Renders with these settings add up their selections, while the path
    // keeps its frame count.
    if (old && !claim.cleared && old->frameCount == record.frameCount && is.empty()) {
        try {
            claim.record.selection = formatFrameSpec(
                unionOf(selectedFrames(*old), parseFrameSpec(record.selection, record.frameCount)));
        } catch (const Error&) {
            // A record whose selection does not parse: this run's alone.
        }
    }

    std::vector<int> stale;
    for (const FrameName& f : frames) {
        const long long frame = layout.naming().frameOf(f.number);
        if (frame < 0 || frame >= record.frameCount)
            stale.push_back(f.number);
    }
    claim.staleFrames = frameRanges(stale);
    if (!stale.empty()) {
        const std::string ranges = describeFrameRanges(claim.staleFrames, 10);
        const std::string count =
            std::to_string(stale.size()) + (stale.size() == 1 ? " frame file" : " frame files");
        if (force) {
            for (const FrameName& f : frames) {
                const long long frame = layout.naming().frameOf(f.number);
                if (frame < 0 || frame >= record.frameCount) {
                    std::error_code ec;
                    fs::remove(layout.framesDir() / f.name(), ec);
                }
            }
            say(err) << "--force: removed " << count << " the path no longer has (" << ranges
                     << ") from " << layout.framesDir().string() << "\n";
        } else {
            warn(err) << layout.framesDir().string() << " holds " << count
                      << " the path no longer has (" << ranges << "; it has " << record.frameCount
                      << (record.frameCount == 1 ? " frame" : " frames")
                      << "): assemble leaves them out; --force removes them\n";
        }
    }
    const bool erased = eraseFramesPast(manifest, record.frameCount);
    const bool changed = !old || *old != claim.record || erased || claim.cleared ||
                         !problem.empty() || !manifest.dropped().empty();
    manifest.setRecord(claim.record);
    if (changed)
        writeManifest(outDir, manifest);
    if (!hasManifestFragments(outDir))
        claim.manifest = std::make_shared<const RenderManifest>(std::move(manifest));
    return claim;
}

}  // namespace flypath
