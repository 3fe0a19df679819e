#pragma once
/// glTF 2.0 (`flypath export --format gltf`).

#include <string>

#include "export/camera_export.h"

namespace flypath {

/// glTF 2.0 (JSON, its buffer inline as a base64 data URI): one perspective camera on
/// the node `flypath_camera`, an animation `flypath` with LINEAR translation and rotation
/// samplers (Y up, right-handed, camera looking -Z) at times (i + frameOffset) / fps,
/// so that an importer at the path's fps puts flypath frame i on frame i + frameOffset.
/// The camera's yfov is the first frame's: core glTF cannot animate it. Float32 throughout.
std::string gltfText(const CameraExport& camera);

}  // namespace flypath
