#include "export/chan_file.h"

#include <optional>

#include "blender/camera_frames.h"
#include "rotation/euler.h"

namespace flypath {

ChanSensor chanSensor(int width, int height) {
    ChanSensor sensor;
    sensor.widthMm = blender::kSensorWidthMm;
    sensor.heightMm = blender::kSensorWidthMm * height / width;
    return sensor;
}

std::string chanText(const CameraExport& camera) {
    const CameraPath& path = *camera.path;
    const EulerSequence xyz = *parseEulerSequence("xyz");  // Blender's 'XYZ': Rz Ry Rx
    std::optional<EulerAngles> previous;
    std::string text;
    const auto number = exportNumber;
    for (const Pose& pose : camera.poses) {
        const Vec3 t = blender::toYUpPoint(pose.position);
        const EulerAngles r = eulerFromQuat(xyz, blender::toYUpQuat(pose.orientation), previous);
        previous = r;
        text += std::to_string(pose.frame + camera.frameOffset) + " " + number(t.x) + " " +
                number(t.y) + " " + number(t.z) + " " + number(r.x) + " " + number(r.y) + " " +
                number(r.z) + " " +
                number(blender::verticalFov(pose.fov, path.width, path.height)) + "\n";
    }
    return text;
}

}  // namespace flypath
