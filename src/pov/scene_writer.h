#pragma once
/// POV-Ray scene emission: one small scene file per frame that declares the
/// frame, includes the path's scene and overrides its camera with the pose.
///
/// Flypath scenes guard their own stand-alone camera with
/// `#ifndef (flypath_frame) camera { ... } #end`, so the emitted camera is the
/// only one; for other scenes POV-Ray keeps the last camera (ours) and warns,
/// and the runner keeps that warning out of the user's way.

#include <filesystem>
#include <string>

#include "path/camera_path.h"

namespace flypath {

/// `frame_0007`: 0-based, at least 4 digits (more when the number needs them).
std::string frameStem(int frame);

/// The camera block for one pose: `perspective`, `location <0,0,0>`,
/// `right x*W/H`, `up y`, `angle FOV`, and the pose as one `matrix`. POV-Ray
/// maps a point as a row vector (P' = P*M + t), so the matrix rows are the
/// world images of the camera's local x, y, z axes (the columns of
/// toMatrix(q)), then the position. A pose with a lens (path/lens.h) adds `aperture`,
/// `focal_point` and `blur_samples` before the matrix. Numbers are written exactly (exactNumber: 17
/// digits) so they read back exactly.
std::string cameraText(const Pose& pose, int width, int height);

/// `fileName` as the string of an `#include`: in quotes, each quote in it
/// written `\"` (POV-Ray 3.7 takes every other character of an include name
/// as written). Throws Error(BadInput) for a name POV-Ray cannot include
/// (sceneFileNameProblem), so that no name ever becomes SDL.
std::string sdlIncludeName(const std::string& fileName);

/// The whole per-frame scene: `#version 3.7;`, `flypath_frame`, `flypath_time`,
/// `#include "<sceneInclude>"` (sdlIncludeName), then cameraText(). A motion-blurred
/// pose (Pose::subframes) gets one camera per sub-frame, chosen by
/// `flypath_subframe` (declared by a chunk's driver, else POV-Ray's `frame_number`),
/// and `flypath_time` is that sub-frame's time (`flypath_frame_time` the frame's). `sceneInclude`
/// is the name POV-Ray resolves through its library path (the runner passes the scene's folder as
/// `+L`), normally the scene file's name.
std::string frameSceneText(const Pose& pose, const std::string& sceneInclude, int width,
                           int height);

/// frameSceneText appended to `text` (reserving what the frame needs): `flypath status`
/// writes a million frames' scenes, to hash them, into one reused buffer a thread.
void appendFrameSceneText(std::string& text, const Pose& pose, const std::string& sceneInclude,
                          int width, int height);

/// Writes the frame's scene to `OUTDIR/pov/frame_NNNN.pov` (atomically; left
/// untouched when unchanged) and returns its path.
std::filesystem::path writeFrameScene(const std::filesystem::path& outDir, const Pose& pose,
                                      const std::string& sceneInclude, int width, int height);

}  // namespace flypath
