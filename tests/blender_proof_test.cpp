// The proof that flypath's Blender camera is POV-Ray's camera: the same poses (rolls,
// pitches past 60 degrees, fov changes) rendered by POV-Ray over scenes/markers.pov and by
// Blender Workbench over the same balls (scenes/markers_blend.py) put every ball's centroid
// within 0.5 px of the other renderer's and of the analytic projection. The same check on
// deliberately broken mappings (a mirrored axis, unswapped y and z, a sign slip in the
// quaternion formula) must fail: the test shows that it can.

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include <OpenImageIO/imagebuf.h>

#include "blender/blender_scene.h"
#include "blender/camera_frames.h"
#include "blender_test_support.h"
#include "core/atomic_file.h"
#include "export/blender_camera_script.h"
#include "export/chan_file.h"
#include "export/gltf_file.h"
#include "image/frame_sequence.h"
#include "pov/scene_writer.h"
#include "render/render_runner.h"
#include "render/renderer.h"
#include "render_test_support.h"

using namespace flypath;
namespace fs = std::filesystem;

namespace {

constexpr int kWidth = 320, kHeight = 240;
constexpr double kTolerancePx = 0.5;
constexpr int kMinPixels = 20;  // fewer: the ball is (nearly) hidden, not measured

struct Marker {
    Vec3 centre;
    double radius = 0.0;
    int colour = 0;  ///< r*4 + g*2 + b, channels 0 or 1
};

// The Marker(<x, y, z>, r, <r, g, b>) lines of scenes/markers.pov, as markers_blend.py
// reads them.
std::vector<Marker> readMarkers() {
    std::ifstream in(fs::path(FLYPATH_SOURCE_DIR) / "scenes" / "markers.pov");
    std::vector<Marker> markers;
    for (std::string line; std::getline(in, line);) {
        Marker m;
        double r = 0, g = 0, b = 0;
        if (std::sscanf(line.c_str(), "Marker(<%lf, %lf, %lf>, %lf, <%lf, %lf, %lf>)", &m.centre.x,
                        &m.centre.y, &m.centre.z, &m.radius, &r, &g, &b) == 7) {
            m.colour = static_cast<int>(r) * 4 + static_cast<int>(g) * 2 + static_cast<int>(b);
            markers.push_back(m);
        }
    }
    return markers;
}

// A camera `distance` from `target`, looking at it from yaw (about +y, 0 = along +z) and
// pitch (positive looks down), rolled about its view axis.
Pose poseAround(int frame, double yaw, double pitch, double roll, double distance, double fov) {
    const Vec3 target(0, 1, 0);
    const Vec3 forward(std::cos(radians(pitch)) * std::sin(radians(yaw)), -std::sin(radians(pitch)),
                       std::cos(radians(pitch)) * std::cos(radians(yaw)));
    Pose pose;
    pose.frame = frame;
    pose.time = frame;
    pose.position = target - distance * forward;
    pose.orientation =
        lookRotation(forward, Vec3(0, 1, 0)) * quatFromAxisAngle(Vec3(0, 0, 1), radians(roll));
    pose.fov = fov;
    return pose;
}

std::vector<Pose> proofPoses() {
    return {poseAround(0, 0, 5, 0, 8, 40),     poseAround(1, 25, -10, 35, 7, 45),
            poseAround(2, -40, 70, 0, 7, 50),  poseAround(3, 120, -65, -20, 8, 45),
            poseAround(4, 200, 78, 60, 9, 30), poseAround(5, 80, 20, 170, 5, 75)};
}

struct Projection {
    glm::dvec2 centroid{0.0};  ///< pixels, origin at the top-left corner
    double semiMajor = 0.0;    ///< pixels
};

// Where POV-Ray's camera (flypath's: `right x*W/H`, `up y`, horizontal `angle`) shows the
// ball: the centre of its image, an ellipse that spans tan(theta - rho) .. tan(theta + rho)
// along the radial direction (theta: the centre's angle off the axis, rho: the ball's
// angular radius). std::nullopt when not wholly in the picture.
std::optional<Projection> project(const Marker& m, const Pose& pose) {
    const Vec3 local = glm::transpose(toMatrix(pose.orientation)) * (m.centre - pose.position);
    const double distance = glm::length(local);
    const double rho = std::asin(m.radius / distance);
    const double theta = std::acos(local.z / distance);
    if (theta + rho >= radians(89.0))
        return std::nullopt;
    const double focal = kWidth / 2.0 / std::tan(radians(pose.fov) / 2.0);
    const double radial = std::hypot(local.x, local.y);
    const glm::dvec2 direction =
        radial > 0 ? glm::dvec2(local.x, local.y) / radial : glm::dvec2(0.0);
    const double near = std::tan(theta - rho), far = std::tan(theta + rho);
    Projection p;
    const double centre = focal * (near + far) / 2.0;
    p.centroid = {kWidth / 2.0 + centre * direction.x, kHeight / 2.0 - centre * direction.y};
    p.semiMajor = focal * (far - near) / 2.0;
    const double margin = p.semiMajor + 2.0;
    if (p.centroid.x < margin || p.centroid.x > kWidth - margin || p.centroid.y < margin ||
        p.centroid.y > kHeight - margin)
        return std::nullopt;
    return p;
}

struct Blob {
    glm::dvec2 sum{0.0};
    int pixels = 0;
    glm::dvec2 centroid() const { return sum / static_cast<double>(pixels); }
};

// Every colour's pixels (each channel over a half counts as 1), centroids at pixel centres.
std::map<int, Blob> blobs(const fs::path& file) {
    OIIO::ImageBuf image = readRgbImage(file);
    REQUIRE(image.spec().width == kWidth);
    REQUIRE(image.spec().height == kHeight);
    std::map<int, Blob> found;
    float rgb[3];
    for (int y = 0; y < kHeight; ++y) {
        for (int x = 0; x < kWidth; ++x) {
            image.getpixel(x, y, rgb, 3);
            const int colour = (rgb[0] > 0.5f) * 4 + (rgb[1] > 0.5f) * 2 + (rgb[2] > 0.5f);
            if (colour == 0)
                continue;
            found[colour].sum += glm::dvec2(x + 0.5, y + 0.5);
            ++found[colour].pixels;
        }
    }
    return found;
}

struct Proof {
    int measured = 0;  ///< balls compared, over all poses
    int missing = 0;   ///< balls in view that a renderer did not show where expected
    double povVsAnalytic = 0.0, blenderVsAnalytic = 0.0, povVsBlender = 0.0;  ///< largest, px
    bool passes() const {
        return measured > 0 && missing == 0 && povVsAnalytic < kTolerancePx &&
               blenderVsAnalytic < kTolerancePx && povVsBlender < kTolerancePx;
    }
    std::string describe() const {
        std::ostringstream s;
        s << measured << " balls, " << missing << " missing; largest distances: POV-Ray to "
          << "analytic " << povVsAnalytic << " px, Blender to analytic " << blenderVsAnalytic
          << " px, POV-Ray to Blender " << povVsBlender << " px";
        return s.str();
    }
};

// The proof's verdict for one set of frames: POV-Ray's frame i against Blender's frame
// blenderFirst + i. Balls that the analytic projection puts whole in the picture and
// clear of every other ball are measured.
Proof prove(const std::vector<Pose>& poses, const std::vector<Marker>& markers,
            const fs::path& povFrames, const fs::path& blenderFrames, int blenderFirst) {
    Proof proof;
    for (const Pose& pose : poses) {
        const std::map<int, Blob> pov = blobs(povFrames / (frameStem(pose.frame) + ".png"));
        const std::map<int, Blob> blender =
            blobs(blenderFrames / (frameStem(blenderFirst + pose.frame) + ".png"));
        for (const Marker& m : markers) {
            const std::optional<Projection> p = project(m, pose);
            if (!p)
                continue;
            bool clear = true;
            for (const Marker& other : markers) {
                const std::optional<Projection> q = project(other, pose);
                if (&other != &m && q &&
                    glm::length(q->centroid - p->centroid) < p->semiMajor + q->semiMajor + 2.0)
                    clear = false;
            }
            if (!clear)
                continue;
            const auto a = pov.find(m.colour), b = blender.find(m.colour);
            if (a == pov.end() || b == blender.end() || a->second.pixels < kMinPixels ||
                b->second.pixels < kMinPixels) {
                ++proof.missing;
                continue;
            }
            ++proof.measured;
            const glm::dvec2 cp = a->second.centroid(), cb = b->second.centroid();
            proof.povVsAnalytic = std::max(proof.povVsAnalytic, glm::length(cp - p->centroid));
            proof.blenderVsAnalytic =
                std::max(proof.blenderVsAnalytic, glm::length(cb - p->centroid));
            proof.povVsBlender = std::max(proof.povVsBlender, glm::length(cp - cb));
        }
    }
    return proof;
}

// Deliberately wrong frame changes, each a mistake the mapping could have had.
using BrokenMapping = blender::BlenderPose (*)(const Pose&);
blender::BlenderPose mirroredX(const Pose& pose) {
    blender::BlenderPose b = blender::toBlenderPose(pose);
    b.location.x = -b.location.x;  // and the rotation conjugated by the mirror
    b.rotation = Quat(b.rotation.w, b.rotation.x, -b.rotation.y, -b.rotation.z);
    return b;
}
blender::BlenderPose unswappedYZ(const Pose& pose) {
    blender::BlenderPose b = blender::toBlenderPose(pose);
    b.location = pose.position;
    return b;
}
blender::BlenderPose quaternionSignSlip(const Pose& pose) {
    blender::BlenderPose b = blender::toBlenderPose(pose);
    const Quat& q = pose.orientation;
    const double c = std::sqrt(0.5);
    b.rotation = Quat(c * (q.w + q.x), c * (q.w - q.x), c * (q.y + q.z), c * (q.z - q.y));
    return b;
}

}  // namespace

TEST_CASE("POV-Ray and Blender put the markers on the same pixels and broken mappings do not",
          "[blender][blender-run][povray]") {
    FLYPATH_SKIP_WITHOUT_POVRAY();
    FLYPATH_SKIP_WITHOUT_BLENDER();
    const fs::path dir = test::freshOutputDir("blender_proof");
    const std::vector<Marker> markers = readMarkers();
    REQUIRE(markers.size() == 7);
    const std::vector<Pose> poses = proofPoses();

    // POV-Ray, through flypath's own render path.
    CameraPath path;
    path.file = dir / "proof.yaml";
    path.scene = fs::path(FLYPATH_SOURCE_DIR) / "scenes" / "markers.pov";
    path.width = kWidth;
    path.height = kHeight;
    path.fps = 1.0;
    RenderOptions options;
    options.progress = ProgressStyle::Quiet;
    options.jobs = 2;
    options.frameCheck = imageReadsBack;
    std::ostringstream out, err;
    const RenderReport report =
        renderPath({Renderer::Povray}, path, poses, dir / "povray", options, out, err);
    INFO(err.str());
    REQUIRE(report.rendered == static_cast<int>(poses.size()));

    // Blender: the exported camera script keys the true poses on frames 0-5, then each
    // broken mapping's on the next six (written back through the true inverse, so that
    // the script keys exactly the broken Blender poses). One Blender run renders all.
    const std::vector<std::pair<const char*, BrokenMapping>> broken = {
        {"a mirrored x axis", mirroredX},
        {"y and z not swapped", unswappedYZ},
        {"q_b with +(y + z)", quaternionSignSlip}};
    CameraExport camera;
    camera.path = &path;
    camera.orientationName = "proof";
    camera.poses = poses;
    for (std::size_t b = 0; b < broken.size(); ++b) {
        for (const Pose& pose : poses) {
            Pose wrong = blender::fromBlenderPose(broken[b].second(pose));
            wrong.frame = static_cast<int>((b + 1) * poses.size()) + pose.frame;
            camera.poses.push_back(wrong);
        }
    }
    writeFileAtomically(dir / "camera.py", blenderCameraScript(camera));
    const fs::path blend = test::markersBlend();
    const ExitStatus status =
        test::runBlender({blend.string(), "--python", (dir / "camera.py").string(), "-o",
                          (dir / "blender" / "frame_####").string(), "-F", "PNG", "-x", "1", "-a"},
                         dir / "blender.log");
    INFO("Blender's log: " << (dir / "blender.log").string());
    REQUIRE(status.ok());

    const Proof proof = prove(poses, markers, dir / "povray" / "frames", dir / "blender", 0);
    INFO(proof.describe());
    CHECK(proof.measured >= 30);
    CHECK(proof.passes());
    WARN("the true mapping: " << proof.describe());
    for (std::size_t b = 0; b < broken.size(); ++b) {
        const Proof wrong = prove(poses, markers, dir / "povray" / "frames", dir / "blender",
                                  static_cast<int>((b + 1) * poses.size()));
        INFO(broken[b].first << ": " << wrong.describe());
        CHECK_FALSE(wrong.passes());
        WARN(broken[b].first << ": " << wrong.describe());
    }
}
