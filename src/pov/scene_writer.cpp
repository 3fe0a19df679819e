#include "pov/scene_writer.h"

#include <charconv>
#include <cstdio>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/number_format.h"
#include "path/scene_name.h"
#include "rotation/quaternion.h"

namespace flypath {

namespace {

// Where exactNumber's numbers go: each reads back as the same double, so the
// emitted camera is the pose exactly, and never nan (a scene is not written
// rather than written wrong).
constexpr const char* kScene = "a POV-Ray scene";

/// The rest of a motion-blurred frame's scene: the sub-frame it renders is
/// `flypath_subframe` (a chunk's driver declares it; rendered alone, POV-Ray's
/// frame_number of a +KFI0 +KFF(N-1) run), `flypath_time` is that sub-frame's
/// time, and the camera is that sub-frame's pose.
std::string motionBlurSceneText(const Pose& pose, const std::string& sceneInclude, int width,
                                int height) {
    const std::string count = std::to_string(pose.subframes.size());
    std::string text = "#declare flypath_frame_time = " + exactNumber(pose.time, kScene) + ";\n";
    text += "#declare flypath_subframes = " + count + ";\n";
    text += "#ifndef (flypath_subframe) #declare flypath_subframe = frame_number; #end\n";
    text += "#declare flypath_subframe_times = array[" + count + "] {";
    for (size_t i = 0; i < pose.subframes.size(); ++i)
        text += (i ? ", " : "") + exactNumber(pose.subframes[i].time, kScene);
    text += "};\n#declare flypath_time = flypath_subframe_times[flypath_subframe];\n";
    text += "#include " + sdlIncludeName(sceneInclude) + "\n";
    text += "#switch (flypath_subframe)\n";
    for (size_t i = 0; i < pose.subframes.size(); ++i) {
        text += "#case (" + std::to_string(i) + ")\n";
        text += cameraText(pose.subframes[i], width, height);
        text += "#break\n";
    }
    return text + "#end\n";
}

/// POV-Ray's focal blur for a thin lens (path/lens.h): `aperture` in POV-Ray's own unit,
/// the focal point in the camera's own frame (before `matrix`, which carries it with the
/// camera) and exactly `samples` rays a pixel (a minimum below the maximum lets POV-Ray stop
/// early on dark pixels, which leaves an out-of-focus light as scattered dots).
std::string focalBlurText(const PoseLens& lens) {
    const std::string samples = std::to_string(lens.samples);
    return "  aperture " + exactNumber(povrayAperture(lens.aperture), kScene) + "\n" +
           "  focal_point <0, 0, " + exactNumber(lens.focusDistance, kScene) + ">\n" +
           "  blur_samples " + samples + ", " + samples + "\n";
}

}  // namespace

std::string sdlIncludeName(const std::string& fileName) {
    const std::string problem = sceneFileNameProblem(fileName);
    if (!problem.empty()) {
        throw Error(ExitCode::BadInput, "scene file '" + withVisibleControls(fileName) +
                                            "' cannot be included by POV-Ray: " + problem);
    }
    std::string literal = "\"";
    for (const char c : fileName) {
        if (c == '"')
            literal += '\\';
        literal += c;
    }
    return literal + "\"";
}

std::string frameStem(int frame) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "frame_%04d", frame);
    return buffer;
}

namespace {

void appendWhole(std::string& text, long long value) {
    char digits[24];
    text.append(digits, std::to_chars(digits, digits + sizeof digits, value).ptr);
}

/// cameraText appended to `text`: built in place, with no temporary string a number
/// (status hashes every frame's scene, a million at the scale of issue 22).
void appendCameraText(std::string& text, const Pose& pose, int width, int height) {
    const Mat3 m = toMatrix(pose.orientation);  // m[c] is column c: the image of local axis c
    text += "camera {\n  perspective\n  location <0, 0, 0>\n  right x*";
    appendWhole(text, width);
    text += '/';
    appendWhole(text, height);
    text += "\n  up y\n  angle ";
    appendExactNumber(text, pose.fov, kScene);
    text += '\n';
    if (pose.lens)
        text += focalBlurText(*pose.lens);
    text += "  matrix <";
    for (int axis = 0; axis < 3; ++axis) {
        for (int row = 0; row < 3; ++row) {
            appendExactNumber(text, m[axis][row], kScene);
            text += row < 2 ? ", " : ",\n          ";
        }
    }
    appendExactNumber(text, pose.position.x, kScene);
    text += ", ";
    appendExactNumber(text, pose.position.y, kScene);
    text += ", ";
    appendExactNumber(text, pose.position.z, kScene);
    text += ">\n}\n";
}

}  // namespace

std::string cameraText(const Pose& pose, int width, int height) {
    std::string text;
    appendCameraText(text, pose, width, height);
    return text;
}

std::string frameSceneText(const Pose& pose, const std::string& sceneInclude, int width,
                           int height) {
    constexpr std::size_t kSharpSceneBytes = 512;  // a sharp frame's scene, with room
    std::string text;
    text.reserve(kSharpSceneBytes + sceneInclude.size());
    text += "// Generated by flypath: frame ";
    appendWhole(text, pose.frame);
    text += ". Edit the path file, not this file.\n#version 3.7;\n#declare flypath_frame = ";
    appendWhole(text, pose.frame);
    text += ";\n";
    if (!pose.subframes.empty())
        return text + motionBlurSceneText(pose, sceneInclude, width, height);
    text += "#declare flypath_time = ";
    appendExactNumber(text, pose.time, kScene);
    text += ";\n#include ";
    text += sdlIncludeName(sceneInclude);
    text += '\n';
    appendCameraText(text, pose, width, height);
    return text;
}

std::filesystem::path writeFrameScene(const std::filesystem::path& outDir, const Pose& pose,
                                      const std::string& sceneInclude, int width, int height) {
    const std::filesystem::path file = outDir / "pov" / (frameStem(pose.frame) + ".pov");
    writeFileAtomically(file, frameSceneText(pose, sceneInclude, width, height));
    return file;
}

}  // namespace flypath
