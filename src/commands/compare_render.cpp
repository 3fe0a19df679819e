#include "commands/compare_render.h"

#include "core/error.h"

namespace flypath {

// The render runner (src/render/render_runner.h) is not on this branch yet:
// until it is, rendering refuses with a clear message and --no-render works.
ModeRenderer runnerRenderer(const CompareRenderSettings&) {
    return [](const ModeRenderRequest&, std::ostream&, std::ostream&) -> ModeRenderOutcome {
        throw Error(ExitCode::ToolMissing,
                    "rendering for `flypath compare` needs the render runner, which this build "
                    "does not have yet; use --no-render for the report alone");
    };
}

}  // namespace flypath
