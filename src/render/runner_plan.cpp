// What a run renders: every frame's scene written, unchanged frames skipped,
// identical ones reused from another OUTDIR, the rest queued
// (runner_session_pvt.h).
#include <algorithm>
#include <system_error>

#include "core/atomic_file.h"
#include "core/messages.h"
#include "render/runner_session_pvt.h"

namespace flypath {

namespace fs = std::filesystem;

namespace {

/// The median cpu_seconds of an earlier render's frames: what a frame
/// costs, for the chunk rule. 0 when there is none.
double medianFrameCpu(const RenderManifest& manifest) {
    std::vector<double> seconds;
    for (const auto& [frame, entry] : manifest.frames()) {
        if (entry.cpuSeconds > 0.0)
            seconds.push_back(entry.cpuSeconds);
    }
    if (seconds.empty())
        return 0.0;
    std::nth_element(seconds.begin(), seconds.begin() + seconds.size() / 2, seconds.end());
    return seconds[seconds.size() / 2];
}

int countOutcome(const std::vector<FrameResult>& frames, FrameOutcome outcome) {
    return static_cast<int>(std::count_if(
        frames.begin(), frames.end(), [&](const FrameResult& r) { return r.outcome == outcome; }));
}

}  // namespace

void RenderRunner::Session::plan() {
    RenderManifest loaded;
    if (!options_.claimedManifest) {  // else `render` has read it (and warned) just now
        try {
            loaded = loadOutputManifest(outDir_);
        } catch (const UnknownManifestVersion&) {
            throw;  // refused before anything is rendered or overwritten
        } catch (const Error& e) {
            warn(err_) << e.what() << "; rendering every frame again\n";
        }
        const std::string dropped = describeDroppedEntries(loaded, manifestFile(outDir_));
        if (!dropped.empty())
            warn(err_) << dropped << "\n";
    }
    const RenderManifest& manifest = options_.claimedManifest ? *options_.claimedManifest : loaded;
    const std::vector<ReuseSource> reuse = reuseSources();

    report_.frames.resize(jobs_.size());
    for (size_t i = 0; i < jobs_.size(); ++i) {
        report_.frames[i].frame = jobs_[i].frame;
        report_.frames[i].image = layout_.image(jobs_[i].frame);
    }
    int unchanged = 0;
    std::map<int, ManifestEntry> recordNow;
    frameVerifier_.emplace(layout_, options_.frameCheck, setup_.width, setup_.height);
    for (size_t i = 0; i < jobs_.size(); ++i) {
        if (signals_.take() != 0)
            report_.interrupted = true;
        if (report_.interrupted)
            break;
        planFrame(i, manifest, reuse, recordNow, unchanged);
    }
    if (!recordNow.empty())
        manifest_.commitNow(recordNow);
    beginProgress(unchanged);
    stopStarting_ = stopStarting_ || report_.interrupted;
    measuredFrameCpu_ = medianFrameCpu(manifest);
}

std::vector<RenderRunner::Session::ReuseSource> RenderRunner::Session::reuseSources() const {
    std::vector<ReuseSource> reuse;
    for (const fs::path& dir : options_.reuseFrom) {
        try {
            reuse.push_back({dir, loadOutputManifest(dir),
                             FrameVerifier(OutputLayout(dir, layout_.naming()), options_.frameCheck,
                                           setup_.width, setup_.height)});
        } catch (const Error&) {
            // An unreadable manifest there only means nothing to reuse from it.
        }
    }
    return reuse;
}

void RenderRunner::Session::planFrame(size_t i, const RenderManifest& manifest,
                                      const std::vector<ReuseSource>& reuse,
                                      std::map<int, ManifestEntry>& recordNow, int& unchanged) {
    const FrameJob& job = jobs_[i];
    FrameResult& result = report_.frames[i];
    try {
        writeFileAtomically(backend_.sceneFile(layout_, job.frame), job.sceneText);
    } catch (const Error& e) {
        // A full disk fails the frame, not the run: the summary still comes.
        result.outcome = FrameOutcome::Failed;
        result.failure = e.what();
        if (framesOutOfSpace())
            stopForLackOfSpace();
        return;
    }

    // A frame's hash is worked out when something is compared with it:
    // a first render starts its frames without waiting for povray's
    // identity (PovrayBackend::invariantHash).
    // A frame in place is trusted by its stamp, or checked in full and stamped now (an
    // older flypath's entry has none).
    const ManifestEntry* entry = manifest.find(job.frame);
    std::optional<VerifiedFrame> verified;
    if (!options_.force && entry && entry->hash == hashOf(i))
        verified = frameVerifier_->verify(job.frame, entry);
    if (verified && verified->whole) {
        result.outcome = FrameOutcome::Skipped;
        ++unchanged;
        if (verified->stamp && verified->stamp != entry->stamp)
            recordNow[job.frame] = {entry->hash, entry->cpuSeconds, verified->stamp};
    } else if (reuseFrame(reuse, i)) {
        recordNow[job.frame] = {result.hash, 0.0, fileStamp(result.image)};
        result.outcome = FrameOutcome::Reused;
    } else {
        queue_.push_back({i, 1});
    }
}

void RenderRunner::Session::beginProgress(int unchanged) {
    const int reused = countOutcome(report_.frames, FrameOutcome::Reused);
    const int unwritten = countOutcome(report_.frames, FrameOutcome::Failed);
    progress_.begin(static_cast<int>(queue_.size()) + reused + unwritten, unchanged);
    for (const FrameResult& r : report_.frames) {
        if (r.outcome == FrameOutcome::Reused || r.outcome == FrameOutcome::Failed)
            progress_.frameDone(r);
    }
}

const std::string& RenderRunner::Session::hashOf(size_t i) {
    std::string& hash = report_.frames[i].hash;
    if (hash.empty())
        hash = runner_.contentHash(jobs_[i]);
    return hash;
}

bool RenderRunner::Session::readsBack(const fs::path& image) const {
    return options_.frameCheck(image, setup_.width, setup_.height);
}

bool RenderRunner::Session::reuseFrame(const std::vector<ReuseSource>& sources, size_t i) {
    const FrameResult& result = report_.frames[i];
    for (const ReuseSource& source : sources) {
        const ManifestEntry* there = source.manifest.find(result.frame);
        const fs::path image = OutputLayout(source.outDir, layout_.naming()).image(result.frame);
        if (!there || there->hash != hashOf(i) || !source.frames.verify(result.frame, there).whole)
            continue;
        const fs::path temporary = temporaryFileFor(result.image);
        std::error_code ec;
        fs::remove(temporary, ec);
        fs::create_hard_link(image, temporary, ec);
        if (ec)
            fs::copy_file(image, temporary, ec);
        if (!ec)
            fs::rename(temporary, result.image, ec);
        if (!ec)
            return true;
        fs::remove(temporary, ec);
    }
    return false;
}

}  // namespace flypath
