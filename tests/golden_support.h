#pragma once
// Image comparison for the golden tests, the way OpenImageIO's idiff does it:
// a per-channel fail threshold and warn threshold, and the percentage of
// pixels allowed over each. Also where references live and how update mode
// is asked for. (Test-side code: the image stage's library has its own.)

#include <filesystem>
#include <string>

namespace flypath::test {

/// idiff's knobs (`-fail`, `-warn`, `-failpercent`, `-warnpercent`). Values
/// are per channel on [0, 1]; percentages are of the image's pixels.
struct ImageThresholds {
    float fail = 0.0f;         ///< a channel differing by more than this fails the pixel
    float warn = 0.0f;         ///< ... by more than this warns
    double failPercent = 0.0;  ///< more failing pixels than this: FAIL
    double warnPercent = 0.0;  ///< more warning pixels than this (and no FAIL): WARN
};

/// The thresholds of every golden comparison, calibrated on 96x72 preview
/// frames of the gallery (the "[.golden-calibration]" case in golden_test.cpp
/// and docs/golden-tests.md). Without antialiasing a pixel takes the
/// colour of whatever its one ray hits, so a camera error shows as edges
/// moving by whole pixels, never as small drifts in value:
///   fail 0.1 (25/255): a pixel is different when a channel moves by a tenth of
///     the range: an edge crossed it.
///   failPercent 2 (138 of 6912 pixels): more than one row. Turning a frame by
///     0.01 degrees (1/60 pixel) already fails up to 1.7 % of the pixels, when
///     a horizontal edge lies along a pixel row; a POV-Ray build that rounds
///     differently must pass. Turning by 1 degree fails 3.7 % or more of every
///     calibration frame, by 3 degrees 10.7 % or more.
///   warn 1/255, warnPercent 0: any pixel off by more than one 8-bit step is
///     reported, as a warning only (idiff's WARN).
/// No hard-fail threshold (idiff's `-hardfail`): that one edge moving by a
/// pixel legitimately turns single pixels from dark to light.
inline constexpr ImageThresholds kGoldenThresholds{0.1f, 1.0f / 255.0f, 2.0, 0.0};

/// idiff's verdicts (its exit codes 0, 1, 2, and 3-4 for size and file errors).
enum class Verdict { Pass, Warn, Fail, Mismatch };

struct ImageComparison {
    Verdict verdict = Verdict::Mismatch;
    double failPercent = 0.0;  ///< pixels with a channel over the fail threshold
    double warnPercent = 0.0;  ///< pixels with a channel over the warn threshold
    double meanError = 0.0;
    double rmsError = 0.0;
    double maxError = 0.0;
    int maxX = 0;
    int maxY = 0;
    std::string problem;  ///< for Mismatch: unreadable file, size or channel count

    bool passes() const { return verdict == Verdict::Pass || verdict == Verdict::Warn; }
    /// One line, e.g. "FAIL: 13.2% of pixels over 0.1 (allowed 2%), 20.1% over
    /// 0.0039, max 0.81 at (40, 12), RMS 0.0612".
    std::string describe(const ImageThresholds& thresholds = kGoldenThresholds) const;
};

/// Compares two image files with ImageBufAlgo::compare and idiff's rules.
ImageComparison compareImages(const std::filesystem::path& actual,
                              const std::filesystem::path& expected,
                              const ImageThresholds& thresholds = kGoldenThresholds);

/// True when pixel values are exactly equal (same size, channels, values).
bool identicalPixels(const std::filesystem::path& a, const std::filesystem::path& b);

/// What a failed comparison leaves behind, in the build tree.
struct FailureImages {
    std::filesystem::path actual;      ///< a copy of the rendered frame
    std::filesystem::path difference;  ///< |actual - expected| times 4, clamped
};

/// Writes `dir/<name>.actual.png` and `dir/<name>.diff.png`; a path is left
/// empty when that image cannot be made (an unreadable file, sizes differ).
FailureImages writeFailureImages(const std::filesystem::path& actual,
                                 const std::filesystem::path& expected,
                                 const std::filesystem::path& dir, const std::string& name);

/// Writes the pixels of `image` to `target` as an 8-bit PNG without metadata
/// (no dates or software names), so regenerating an unchanged reference
/// leaves its bytes unchanged. Throws std::runtime_error on failure.
void writeReferencePng(const std::filesystem::path& image, const std::filesystem::path& target);

/// True when FLYPATH_UPDATE_GOLDEN=1: regenerate the references in golden/
/// instead of comparing with them.
bool updateGoldenRequested();

}  // namespace flypath::test
