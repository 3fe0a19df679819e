#include "render/render_runner.h"

#include "core/check.h"
#include "render/content_hash.h"
#include "render/png_check.h"
#include "render/runner_session_pvt.h"

namespace flypath {

namespace fs = std::filesystem;

std::string RenderReport::summaryLine() const {
    return "rendered " + std::to_string(rendered) + ", skipped " + std::to_string(skipped) +
           ", failed " + std::to_string(failed);
}

ExitCode RenderReport::exitCode() const {
    if (interrupted)
        return ExitCode::Interrupted;
    if (failed > 0)
        return ExitCode::FramesFailed;
    return ExitCode::Ok;
}

RenderRunner::RenderRunner(RenderSetup setup, RenderOptions options,
                           std::shared_ptr<const RenderBackend> backend)
    : setup_(std::move(setup)), options_(std::move(options)), backend_(std::move(backend)) {
    FLYPATH_CHECK(backend_ != nullptr, "a RenderRunner needs a backend (render/renderer.h)");
    checkRenderSetup(setup_);
    if (!options_.frameCheck)
        options_.frameCheck = pngIsWhole;
}

std::string RenderRunner::contentHash(const FrameJob& job) const {
    ContentHash hash;
    hash.addField(backend_->invariantHash());
    hash.addField(job.sceneText);
    backend_->forEachImageOption(job, [&hash](std::string_view option) { hash.addField(option); });
    return hash.hex();
}

RenderReport RenderRunner::run(const std::vector<FrameJob>& jobs, const fs::path& outDir,
                               std::ostream& out, std::ostream& err) const {
    return Session(*this, jobs, outDir.empty() ? fs::path(".") : outDir, out, err).run();
}

}  // namespace flypath
