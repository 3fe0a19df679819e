#include "blender/blender_scene.h"

#include <algorithm>
#include <cmath>

namespace flypath::blender {

BlenderFrameRate blenderFrameRate(double fps) {
    BlenderFrameRate rate;
    rate.fps = static_cast<int>(std::max(1.0, std::min(32767.0, std::round(fps))));
    rate.fpsBase = rate.fps / fps;
    return rate;
}

}  // namespace flypath::blender
