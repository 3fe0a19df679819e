#pragma once
/// What a Blender scene can hold that flypath's paths must fit: its frame numbers and its
/// frame rate (docs/blender.md).

namespace flypath::blender {

/// Blender's scene frame rate: fps / fps_base with an integer fps (29.97 is 30 / 1.001).
struct BlenderFrameRate {
    int fps = 24;
    double fpsBase = 1.0;
};
/// fps rounded to a whole number (at least 1), fps_base = that / fps.
BlenderFrameRate blenderFrameRate(double fps);

/// Blender's largest frame number (MAXFRAME in Blender 3.4).
inline constexpr int kMaxBlenderFrame = 1048574;

}  // namespace flypath::blender
