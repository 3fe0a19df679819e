#pragma once
/// How the render runner tells a finished frame from a broken one. The
/// runner is given the check (RenderOptions::frameCheck) rather than
/// including image code: src/render depends on no later stage. The command
/// layer passes OpenImageIO's imageReadsBack (commands/image_module.h).

#include <filesystem>
#include <functional>

namespace flypath {

/// True when `image` is a complete `width` x `height` image; a missing or
/// broken file is false, never an error. The runner calls it for every frame
/// povray finished and for every frame it would skip or reuse. Its first call
/// may be slow (OpenImageIO's check loads libflypath_images.so, ~0.35 s of
/// CPU), so the runner puts off checking finished frames until a core is
/// idle; it may throw Error then (the library cannot be loaded), which ends
/// the run.
using FrameCheck = std::function<bool(const std::filesystem::path& image, int width, int height)>;

}  // namespace flypath
