#include "export/gltf_file.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

#include "blender/camera_frames.h"
#include "core/error.h"
#include "core/json_text.h"

namespace flypath {
namespace {

std::string base64(const std::vector<unsigned char>& bytes) {
    static const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    out.reserve((bytes.size() + 2) / 3 * 4);
    for (std::size_t i = 0; i < bytes.size(); i += 3) {
        const std::uint32_t b0 = bytes[i];
        const std::uint32_t b1 = i + 1 < bytes.size() ? bytes[i + 1] : 0;
        const std::uint32_t b2 = i + 2 < bytes.size() ? bytes[i + 2] : 0;
        const std::uint32_t triple = (b0 << 16) | (b1 << 8) | b2;
        out += digits[(triple >> 18) & 63];
        out += digits[(triple >> 12) & 63];
        out += i + 1 < bytes.size() ? digits[(triple >> 6) & 63] : '=';
        out += i + 2 < bytes.size() ? digits[triple & 63] : '=';
    }
    return out;
}

// Little-endian float32, as glTF stores every number here.
void appendFloat(std::vector<unsigned char>& bytes, double value) {
    const float f = static_cast<float>(value);
    std::uint32_t bits = 0;
    std::memcpy(&bits, &f, sizeof bits);
    for (int shift = 0; shift < 32; shift += 8)
        bytes.push_back(static_cast<unsigned char>((bits >> shift) & 0xff));
}

// A float32 as JSON, so that min/max equal the stored values exactly.
std::string float32(double value) {
    return exportNumber(static_cast<double>(static_cast<float>(value)));
}

}  // namespace

std::string gltfText(const CameraExport& camera) {
    const CameraPath& path = *camera.path;
    const std::size_t n = camera.poses.size();
    std::vector<unsigned char> bytes;
    bytes.reserve(n * 4 * 8);
    double firstTime = 0.0, lastTime = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        const double time = (camera.poses[i].frame + camera.frameOffset) / path.fps;
        // glTF stores times as float32: refuse, rather than write infinity, a time beyond it.
        if (!(std::abs(time) <= std::numeric_limits<float>::max())) {
            throw Error(ExitCode::BadInput,
                        "at " + exportNumber(path.fps) + " fps, frame " +
                            std::to_string(camera.poses[i].frame + camera.frameOffset) +
                            " is at a time beyond the float32 seconds glTF stores; raise --fps");
        }
        appendFloat(bytes, time);
        if (i == 0)
            firstTime = time;
        lastTime = time;
    }
    const std::size_t translationOffset = bytes.size();
    for (const Pose& pose : camera.poses) {
        const Vec3 t = blender::toYUpPoint(pose.position);
        appendFloat(bytes, t.x);
        appendFloat(bytes, t.y);
        appendFloat(bytes, t.z);
    }
    const std::size_t rotationOffset = bytes.size();
    for (const Pose& pose : camera.poses) {
        const Quat q = blender::toYUpQuat(pose.orientation);
        appendFloat(bytes, q.x);  // glTF writes quaternions [x, y, z, w]
        appendFloat(bytes, q.y);
        appendFloat(bytes, q.z);
        appendFloat(bytes, q.w);
    }
    const Pose& first = camera.poses.front();
    const Vec3 t0 = blender::toYUpPoint(first.position);
    const Quat q0 = blender::toYUpQuat(first.orientation);
    const std::string count = std::to_string(n);

    std::string json = "{\n";
    json += "  \"asset\": {\"version\": \"2.0\", \"generator\": \"flypath export\"},\n";
    // The file name through nlohmann-json: any bytes, valid JSON (U+FFFD for non-UTF-8).
    json += "  \"extras\": {\"flypath\": {\"path\": " + dumpJson(path.file.string()) +
            ", \"orientation\": \"" + camera.orientationName +
            "\", \"fps\": " + exportNumber(path.fps) +
            ", \"frameOffset\": " + std::to_string(camera.frameOffset) +
            ", \"width\": " + std::to_string(path.width) +
            ", \"height\": " + std::to_string(path.height) + "}},\n";
    json += "  \"scene\": 0,\n  \"scenes\": [{\"nodes\": [0]}],\n";
    json += "  \"nodes\": [{\"name\": \"flypath_camera\", \"camera\": 0, \"translation\": [" +
            float32(t0.x) + ", " + float32(t0.y) + ", " + float32(t0.z) + "], \"rotation\": [" +
            float32(q0.x) + ", " + float32(q0.y) + ", " + float32(q0.z) + ", " + float32(q0.w) +
            "]}],\n";
    json +=
        "  \"cameras\": [{\"name\": \"flypath_camera\", \"type\": \"perspective\", "
        "\"perspective\": {\"yfov\": " +
        exportNumber(radians(blender::verticalFov(first.fov, path.width, path.height))) +
        ", \"aspectRatio\": " + exportNumber(static_cast<double>(path.width) / path.height) +
        ", \"znear\": 0.1, \"zfar\": 1000}}],\n";
    json +=
        "  \"animations\": [{\"name\": \"flypath\", \"channels\": [\n"
        "    {\"sampler\": 0, \"target\": {\"node\": 0, \"path\": \"translation\"}},\n"
        "    {\"sampler\": 1, \"target\": {\"node\": 0, \"path\": \"rotation\"}}],\n"
        "   \"samplers\": [\n"
        "    {\"input\": 0, \"output\": 1, \"interpolation\": \"LINEAR\"},\n"
        "    {\"input\": 0, \"output\": 2, \"interpolation\": \"LINEAR\"}]}],\n";
    json += "  \"accessors\": [\n";
    json += "    {\"bufferView\": 0, \"componentType\": 5126, \"count\": " + count +
            ", \"type\": \"SCALAR\", \"min\": [" + float32(firstTime) + "], \"max\": [" +
            float32(lastTime) + "]},\n";
    json += "    {\"bufferView\": 1, \"componentType\": 5126, \"count\": " + count +
            ", \"type\": \"VEC3\"},\n";
    json += "    {\"bufferView\": 2, \"componentType\": 5126, \"count\": " + count +
            ", \"type\": \"VEC4\"}],\n";
    json += "  \"bufferViews\": [\n";
    json += "    {\"buffer\": 0, \"byteOffset\": 0, \"byteLength\": " +
            std::to_string(translationOffset) + "},\n";
    json += "    {\"buffer\": 0, \"byteOffset\": " + std::to_string(translationOffset) +
            ", \"byteLength\": " + std::to_string(rotationOffset - translationOffset) + "},\n";
    json += "    {\"buffer\": 0, \"byteOffset\": " + std::to_string(rotationOffset) +
            ", \"byteLength\": " + std::to_string(bytes.size() - rotationOffset) + "}],\n";
    json += "  \"buffers\": [{\"byteLength\": " + std::to_string(bytes.size()) +
            ", \"uri\": \"data:application/octet-stream;base64," + base64(bytes) + "\"}]\n";
    json += "}\n";
    return json;
}

}  // namespace flypath
