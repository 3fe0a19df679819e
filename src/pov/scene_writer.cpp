#include "pov/scene_writer.h"

#include <algorithm>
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

/// POV-Ray's focal blur for a thin lens (path/lens.h): `aperture` in POV-Ray's own unit,
/// the focal point in the camera's own frame (before `matrix`, which carries it with the
/// camera) and exactly `samples` rays a pixel (a minimum below the maximum lets POV-Ray stop
/// early on dark pixels, which leaves an out-of-focus light as scattered dots).
void appendFocalBlurText(std::string& text, const PoseLens& lens) {
    text += "  aperture ";
    appendExactNumber(text, povrayAperture(lens.aperture), kScene);
    text += "\n  focal_point <0, 0, ";
    appendExactNumber(text, lens.focusDistance, kScene);
    text += ">\n  blur_samples ";
    appendWhole(text, lens.samples);
    text += ", ";
    appendWhole(text, lens.samples);
    text += '\n';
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
        appendFocalBlurText(text, *pose.lens);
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

/// The rest of a motion-blurred frame's scene, appended to `text`: the sub-frame it renders
/// is `flypath_subframe` (a chunk's driver declares it; rendered alone, POV-Ray's
/// frame_number of a +KFI0 +KFF(N-1) run), `flypath_time` is that sub-frame's time, and the
/// camera is that sub-frame's pose.
void appendMotionBlurSceneText(std::string& text, const Pose& pose, const std::string& sceneInclude,
                               int width, int height) {
    const auto count = static_cast<long long>(pose.subframes.size());
    text += "#declare flypath_frame_time = ";
    appendExactNumber(text, pose.time, kScene);
    text += ";\n#declare flypath_subframes = ";
    appendWhole(text, count);
    text += ";\n#ifndef (flypath_subframe) #declare flypath_subframe = frame_number; #end\n";
    text += "#declare flypath_subframe_times = array[";
    appendWhole(text, count);
    text += "] {";
    for (size_t i = 0; i < pose.subframes.size(); ++i) {
        if (i > 0)
            text += ", ";
        appendExactNumber(text, pose.subframes[i].time, kScene);
    }
    text += "};\n#declare flypath_time = flypath_subframe_times[flypath_subframe];\n";
    text += "#include ";
    text += sdlIncludeName(sceneInclude);
    text += "\n#switch (flypath_subframe)\n";
    for (size_t i = 0; i < pose.subframes.size(); ++i) {
        text += "#case (";
        appendWhole(text, static_cast<long long>(i));
        text += ")\n";
        appendCameraText(text, pose.subframes[i], width, height);
        text += "#break\n";
    }
    text += "#end\n";
}

}  // namespace

std::string cameraText(const Pose& pose, int width, int height) {
    std::string text;
    appendCameraText(text, pose, width, height);
    return text;
}

void appendFrameSceneText(std::string& text, const Pose& pose, const std::string& sceneInclude,
                          int width, int height) {
    // Right-sized, so that a new string is allocated once: a sharp frame's header is about
    // 130 bytes and its camera 420 (a lens adds 90), a blurred frame has a camera a sub-frame.
    constexpr std::size_t kHeaderBytes = 160;
    constexpr std::size_t kCameraBytes = 512;
    text.reserve(text.size() + kHeaderBytes + sceneInclude.size() +
                 kCameraBytes * std::max<std::size_t>(1, pose.subframes.size()));
    text += "// Generated by flypath: frame ";
    appendWhole(text, pose.frame);
    text += ". Edit the path file, not this file.\n#version 3.7;\n#declare flypath_frame = ";
    appendWhole(text, pose.frame);
    text += ";\n";
    if (!pose.subframes.empty()) {
        appendMotionBlurSceneText(text, pose, sceneInclude, width, height);
        return;
    }
    text += "#declare flypath_time = ";
    appendExactNumber(text, pose.time, kScene);
    text += ";\n#include ";
    text += sdlIncludeName(sceneInclude);
    text += '\n';
    appendCameraText(text, pose, width, height);
}

std::string frameSceneText(const Pose& pose, const std::string& sceneInclude, int width,
                           int height) {
    std::string text;
    appendFrameSceneText(text, pose, sceneInclude, width, height);
    return text;
}

std::filesystem::path writeFrameScene(const std::filesystem::path& outDir, const Pose& pose,
                                      const std::string& sceneInclude, int width, int height) {
    const std::filesystem::path file = outDir / "pov" / (frameStem(pose.frame) + ".pov");
    writeFileAtomically(file, frameSceneText(pose, sceneInclude, width, height));
    return file;
}

}  // namespace flypath
