// The demo scene: paths/markers_orbit.yaml names the gallery for both renderers (POV-Ray's
// scenes/gallery.pov and the .blend scenes/gallery_blend.py builds). A few tiny frames of
// that path, rendered by each through `flypath render --renderer`, must show the red, green
// and blue axis arrows on the same pixels: each arrow's bounding box, edge by edge, within
// 2 px. The same check between different poses must fail (so it can), which also shows
// that the pictures change from pose to pose. A Blender scene or camera in the wrong frame
// (an axis swapped or mirrored) puts the arrows elsewhere.

#include <algorithm>
#include <array>
#include <climits>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include <OpenImageIO/imagebuf.h>

#include "blender_test_support.h"
#include "commands/render_command.h"
#include "core/atomic_file.h"
#include "image/frame_sequence.h"
#include "render/output_layout.h"
#include "render_test_support.h"

using namespace flypath;
namespace fs = std::filesystem;

namespace {

constexpr int kWidth = 160, kHeight = 120;
// Three poses 120 degrees apart round the orbit, none looking along an arrow.
const std::vector<int> kFrames{6, 42, 78};
// Each renderer shades the arrows its own way (POV-Ray's lights and highlights, Workbench's
// studio light) and Workbench antialiases, so a pixel counts by its hue and the arrows are
// compared by their extent, which edge pixels move by at most one (measured over 8 poses:
// no edge more than 1 px apart). Centroids are not: Workbench's filter thins the 4 px
// shafts to 3 px of clear hue, which moves the green arrow's centroid 2 px towards its cone.
constexpr int kTolerancePx = 2;
constexpr int kMinPixels = 40;
const char* const kArrows[] = {"red +x", "green +y", "blue +z"};

// paths/markers_orbit.yaml with its two scenes named by absolute paths: POV-Ray's in the
// source tree, Blender's built into the build tree (the repository holds no .blend).
fs::path examplePath(const fs::path& dir, const fs::path& blend) {
    std::string text = readWholeFile(fs::path(FLYPATH_SOURCE_DIR) / "paths" / "markers_orbit.yaml");
    const std::string scenes =
        "scene: {povray: ../scenes/gallery.pov, blender: ../out/gallery.blend}";
    const std::size_t at = text.find(scenes);
    REQUIRE(at != std::string::npos);
    text.replace(
        at, scenes.size(),
        "scene: {povray: " + (fs::path(FLYPATH_SOURCE_DIR) / "scenes" / "gallery.pov").string() +
            ", blender: " + blend.string() + "}");
    const fs::path file = dir / "markers_orbit.yaml";
    writeFileAtomically(file, text);
    return file;
}

void render(const fs::path& pathFile, const fs::path& outDir, Renderer renderer) {
    RenderCommandOptions options;
    options.pathFile = pathFile;
    options.outDir = outDir;
    options.renderer = renderer;
    options.size = std::to_string(kWidth) + "x" + std::to_string(kHeight);
    for (const int frame : kFrames)
        options.frames += (options.frames.empty() ? "" : ",") + std::to_string(frame);
    options.assemble = false;
    options.report = false;
    options.progress = ProgressStyle::Quiet;
    std::ostringstream out, err;
    const int code = runRender(options, out, err);
    INFO(err.str());
    REQUIRE(code == 0);
    REQUIRE(out.str() == "rendered 3, skipped 0, failed 0\n");
}

struct Box {
    int left = INT_MAX, right = INT_MIN, top = INT_MAX, bottom = INT_MIN;
    int pixels = 0;
};
using ArrowBoxes = std::array<Box, 3>;

// The pixels of each arrow's hue: channel k (red, green, blue) over 0.1 and more than 1.6
// times either other channel. The room's greys, the plinth and the white ball never
// qualify; looking down at the markers, no wall panel is in sight.
ArrowBoxes arrowBoxes(const fs::path& file) {
    OIIO::ImageBuf image = readRgbImage(file);
    REQUIRE(image.spec().width == kWidth);
    REQUIRE(image.spec().height == kHeight);
    ArrowBoxes boxes;
    float rgb[3];
    for (int y = 0; y < kHeight; ++y) {
        for (int x = 0; x < kWidth; ++x) {
            image.getpixel(x, y, rgb, 3);
            for (int k = 0; k < 3; ++k) {
                if (rgb[k] > 0.1f && rgb[k] > 1.6f * rgb[(k + 1) % 3] &&
                    rgb[k] > 1.6f * rgb[(k + 2) % 3]) {
                    Box& box = boxes[k];
                    box.left = std::min(box.left, x);
                    box.right = std::max(box.right, x);
                    box.top = std::min(box.top, y);
                    box.bottom = std::max(box.bottom, y);
                    ++box.pixels;
                }
            }
        }
    }
    return boxes;
}

// The largest distance, in pixels, between corresponding edges of the two pictures' arrows.
int largestEdgeGap(const ArrowBoxes& a, const ArrowBoxes& b) {
    int gap = 0;
    for (int k = 0; k < 3; ++k) {
        gap = std::max({gap, std::abs(a[k].left - b[k].left), std::abs(a[k].right - b[k].right),
                        std::abs(a[k].top - b[k].top), std::abs(a[k].bottom - b[k].bottom)});
    }
    return gap;
}

std::string describe(const ArrowBoxes& boxes) {
    std::ostringstream s;
    for (int k = 0; k < 3; ++k) {
        const Box& b = boxes[k];
        s << (k ? "; " : "") << kArrows[k] << ": x " << b.left << ".." << b.right << ", y " << b.top
          << ".." << b.bottom << ", " << b.pixels << " px";
    }
    return s.str();
}

}  // namespace

TEST_CASE(
    "the example path over the gallery shows the axis arrows on the same pixels in "
    "POV-Ray and Blender",
    "[blender][blender-run][gallery]") {
    FLYPATH_SKIP_WITHOUT_BLENDER();
    FLYPATH_SKIP_WITHOUT_POVRAY();
    const fs::path dir = test::freshOutputDir("blender_gallery");
    const fs::path pathFile = examplePath(dir, test::galleryBlend());
    render(pathFile, dir / "povray", Renderer::Povray);
    render(pathFile, dir / "blender", Renderer::Blender);

    std::vector<ArrowBoxes> pov, blender;
    for (const int frame : kFrames) {
        pov.push_back(arrowBoxes(OutputLayout(dir / "povray").image(frame)));
        blender.push_back(arrowBoxes(OutputLayout(dir / "blender").image(frame)));
    }
    for (std::size_t i = 0; i < kFrames.size(); ++i) {
        INFO("frame " << kFrames[i] << "\nPOV-Ray: " << describe(pov[i])
                      << "\nBlender: " << describe(blender[i]));
        for (int k = 0; k < 3; ++k) {
            CHECK(pov[i][k].pixels >= kMinPixels);
            CHECK(blender[i][k].pixels >= kMinPixels);
        }
        CHECK(largestEdgeGap(pov[i], blender[i]) <= kTolerancePx);
        // Another pose's picture fails the same check by far.
        const std::size_t j = (i + 1) % kFrames.size();
        INFO("against Blender's frame " << kFrames[j] << ": " << describe(blender[j]));
        CHECK(largestEdgeGap(pov[i], blender[j]) > 10 * kTolerancePx);
    }
}
