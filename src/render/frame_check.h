#pragma once
/// How the render runner tells a finished frame from a broken one
/// (RenderOptions::frameCheck). By default it is render/png_check.h's
/// libpng check, which needs no OpenImageIO; tests may pass OpenImageIO's
/// imageReadsBack (image/frame_sequence.h) to check with another reader.

#include <filesystem>
#include <functional>

namespace flypath {

/// True when `image` is a complete `width` x `height` image; a missing or
/// broken file is false, never an error. The runner calls it for every frame
/// the renderer closed (at once: it must be cheap, as libpng's check is,
/// about a millisecond at 320x240) and for every frame it would skip or
/// reuse. An Error it throws ends the run.
using FrameCheck = std::function<bool(const std::filesystem::path& image, int width, int height)>;

}  // namespace flypath
