#include "render/mode_renderer.h"

namespace flypath {

ModeRenderer runnerRenderer(const RenderOptions& options, const std::optional<Renderer>& renderer,
                            const BlenderRenderOptions& blender) {
    return [options, renderer, blender](const ModeRenderRequest& request, std::ostream& out,
                                        std::ostream& err) -> ModeRenderOutcome {
        RenderOptions render = options;
        render.frames = request.frames;
        render.reuseFrom = request.reuseFrom;
        render.naming = request.naming;
        const RenderReport report =
            renderPath({chooseRenderer(*request.path, renderer), blender}, *request.path,
                       *request.poses, request.outDir, render, out, err);
        ModeRenderOutcome outcome;
        outcome.rendered = report.rendered;
        outcome.skipped = report.skipped;
        outcome.reused = report.reused;
        outcome.failed = report.failed;
        outcome.interrupted = report.interrupted;
        return outcome;
    };
}

}  // namespace flypath
