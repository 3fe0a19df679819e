#pragma once
/// Nuke's .chan, as Blender's importer reads it (`flypath export --format chan`).

#include <string>

#include "export/camera_export.h"

namespace flypath {

/// The sensor that makes a .chan importer reproduce the horizontal fov: 36 mm wide, as
/// tall as the picture's proportions make it (36 x 27 for 4:3).
struct ChanSensor {
    double widthMm = 36.0;
    double heightMm = 27.0;
};
ChanSensor chanSensor(int width, int height);

/// Nuke .chan: one line per frame, `frame tx ty tz rx ry rz vfov`, in the Y-up right-handed
/// frame (camera looking -Z), rotations in degrees in the order XYZ as Blender's importer
/// reads it (R = Rz Ry Rx; made continuous from frame to frame), and the vertical field of
/// view in degrees. No header: Nuke reads numbers only.
std::string chanText(const CameraExport& camera);

}  // namespace flypath
