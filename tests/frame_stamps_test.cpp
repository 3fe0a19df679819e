// Frame stamps (core/file_stamp.h, render/frame_verifier.h): the manifest records each
// accepted frame's size, mtime and inode; status and re-render planning trust a frame
// whose stamp is unchanged and decode the others (issue 22).
#include <fcntl.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "commands/render_command.h"
#include "commands/status_command.h"
#include "core/atomic_file.h"
#include "core/file_stamp.h"
#include "fake_povray_support.h"
#include "image_test_support.h"
#include "render/manifest.h"

using namespace flypath;
namespace fs = std::filesystem;

namespace {

/// tests/data/render/tiny.yaml (10 frames, 64x48) rendered into dir/out by the fake
/// povray, which copies `dir/frame.png` (a whole 64x48 PNG) for every frame.
struct StampedFolder {
    fs::path dir, out, pathFile;
    test::FakePovray fake;

    explicit StampedFolder(const std::string& name)
        : dir(test::freshOutputDir(name)),
          out(dir / "out"),
          pathFile(test::copyRenderData("tiny.yaml", dir)),
          fake("", dir / "frame.png", dir / "marker") {
        test::copyRenderData("tiny.pov", dir);
        test::copyRenderData("tiny_parts.inc", dir);
        test::syntheticFrame(1, 64, 48).write((dir / "frame.png").string());
    }

    /// `flypath render` of the whole path (or `frames`): its summary line.
    std::string render(const std::string& frames = "", bool lockFree = false) const {
        RenderCommandOptions options;
        options.pathFile = pathFile;
        options.outDir = out;
        options.frames = frames;
        options.progress = ProgressStyle::Quiet;
        options.assemble = false;
        options.report = false;
        options.render = fake.options();
        options.render.frameCheck = nullptr;  // the runner's own: libpng's pngIsWhole
        options.render.lockFreeManifest = lockFree;
        std::ostringstream text, err;
        runRender(options, text, err);
        INFO(err.str());
        std::string summary = text.str();
        summary.erase(summary.find_last_not_of('\n') + 1);
        return summary.substr(summary.rfind('\n') + 1);
    }

    OutputStatus status(bool full = false) const {
        StatusCommandOptions options;
        options.outDir = out;
        options.pathFile = pathFile;  // a lock-free render records none
        options.povray = test::fakePovrayProgram().string();
        options.full = full;
        std::ostringstream err;
        return outputStatus(options, err);
    }

    fs::path frame(int n) const {
        char name[32];
        std::snprintf(name, sizeof name, "frame_%04d.png", n);
        return out / "frames" / name;
    }
};

/// Overwrites 8 bytes inside `file` (its IDAT) in place, then puts back its mtime
/// (as `touch -r` would): the same size, mtime and inode, other bytes.
void corruptKeepingStamp(const fs::path& file) {
    struct stat before {};
    REQUIRE(::stat(file.c_str(), &before) == 0);
    {
        std::fstream io(file, std::ios::in | std::ios::out | std::ios::binary);
        io.seekp(static_cast<std::streamoff>(before.st_size / 2));
        io.write("XXXXXXXX", 8);
    }
    const struct timespec times[2] = {before.st_atim, before.st_mtim};
    REQUIRE(::utimensat(AT_FDCWD, file.c_str(), times, 0) == 0);
    const std::optional<FileStamp> after = fileStamp(file);
    REQUIRE(after);
    REQUIRE(after->size == static_cast<std::uint64_t>(before.st_size));
    REQUIRE(after->inode == before.st_ino);
}

std::vector<int> range(int first, int last) {
    std::vector<int> frames;
    for (int f = first; f <= last; ++f)
        frames.push_back(f);
    return frames;
}

}  // namespace

TEST_CASE("a file stamp is written and read back exactly, and nothing else reads as one",
          "[stamps]") {
    const FileStamp stamp{1234, 1766550000, 5, 98765};
    CHECK(fileStampText(stamp) == "1234 1766550000.000000005 98765");
    CHECK(parseFileStamp(fileStampText(stamp)) == stamp);
    const FileStamp big{~std::uint64_t{0}, 9'000'000'000'000, 999'999'999, ~std::uint64_t{0}};
    CHECK(parseFileStamp(fileStampText(big)) == big);
    for (const char* bad :
         {"", "1234", "1234 1766550000 98765", "1234 1766550000.5 98765", "-1 1.000000000 2",
          "01 1.000000000 2", "1 1.000000000 2 ", "1 1.0000000000 2", "1 1.00000000x 2",
          "1  1.000000000 2", "1 1.000000000 99999999999999999999999"}) {
        INFO(bad);
        CHECK_FALSE(parseFileStamp(bad));
    }
}

TEST_CASE(
    "manifest entries keep their stamps through both readers, and entries without one "
    "read as before",
    "[stamps]") {
    RenderManifest manifest;
    manifest.set(0, {"0123456789abcdef", 0.25, FileStamp{74, 1798085911, 628730095, 5455976}});
    manifest.set(1, {"fedcba9876543210", 2.0});  // an older flypath's entry
    manifest.set(7, {"00000000000000aa", 0.0, FileStamp{1, 0, 0, 1}});
    const std::string text = manifest.toJson();
    CHECK_THAT(text, Catch::Contains("      \"cpu_seconds\": 0.25,\n      \"stat\": \"74 "
                                     "1798085911.628730095 5455976\"\n    }"));
    // nlohmann's dump(2) of the same document writes the same bytes.
    CHECK(nlohmann::ordered_json::parse(text).dump(2) + "\n" == text);
    const RenderManifest fast = RenderManifest::parse(text, "m.json");
    const RenderManifest slow =
        RenderManifest::parse(nlohmann::json::parse(text).dump() + "\n", "m.json");
    for (const RenderManifest* read : {&fast, &slow}) {
        REQUIRE(read->frames().size() == 3);
        CHECK(read->find(0)->stamp == manifest.find(0)->stamp);
        CHECK_FALSE(read->find(1)->stamp);
        CHECK(read->find(1)->hash == "fedcba9876543210");
        CHECK(read->find(7)->stamp == manifest.find(7)->stamp);
        CHECK(read->dropped().empty());
    }
    CHECK(fast.toJson() == text);
    // A stamp that does not read costs its frame a full check, not its entry.
    std::string damaged = text;
    damaged.replace(damaged.find("74 1798085911"), 2, "x4");
    const RenderManifest kept = RenderManifest::parse(damaged, "m.json");
    REQUIRE(kept.find(0));
    CHECK(kept.find(0)->hash == "0123456789abcdef");
    CHECK_FALSE(kept.find(0)->stamp);
    CHECK(kept.dropped().empty());
}

TEST_CASE("status trusts an unchanged stamp, decodes a changed one, and --full decodes all",
          "[stamps][status]") {
    const StampedFolder folder("stamps_status");
    REQUIRE(folder.render() == "rendered 10, skipped 0, failed 0");
    const RenderManifest manifest = RenderManifest::load(folder.out / "manifest.json");
    REQUIRE(manifest.frames().size() == 10);
    for (const auto& [frame, entry] : manifest.frames()) {
        INFO("frame " << frame);
        REQUIRE(entry.stamp);
        CHECK(entry.stamp == fileStamp(folder.frame(frame)));
    }
    CHECK(folder.status().done == range(0, 9));

    // The known limit: bytes corrupted in place with the size and mtime put back are
    // trusted, which proves status did not decode the frame; --full finds it.
    corruptKeepingStamp(folder.frame(3));
    CHECK(folder.status().done == range(0, 9));
    const OutputStatus full = folder.status(true);
    CHECK(full.missing == std::vector<int>{3});
    // A changed stamp is decoded: another valid PNG of the wrong size, a truncated one,
    // and another whole frame of the right size (other bytes, other size and mtime).
    test::syntheticFrame(2, 32, 24).write(folder.frame(5).string());
    fs::resize_file(folder.frame(6), fs::file_size(folder.frame(6)) - 20);
    test::syntheticFrame(7, 64, 48).write(folder.frame(8).string());
    const OutputStatus changed = folder.status();
    CHECK(changed.missing == std::vector<int>{5, 6});
    CHECK(changed.stale.empty());
    CHECK(folder.status(true).missing == (std::vector<int>{3, 5, 6}));

    // A render trusts the same stamps: frame 3 is skipped (until --force), 5 and 6
    // render again, and frame 8, checked whole, is stamped anew.
    CHECK(folder.render() == "rendered 2, skipped 8, failed 0");
    const RenderManifest after = RenderManifest::load(folder.out / "manifest.json");
    CHECK(after.find(8)->stamp == fileStamp(folder.frame(8)));
    CHECK(after.find(8)->stamp != manifest.find(8)->stamp);
    CHECK(after.find(5)->stamp == fileStamp(folder.frame(5)));
    CHECK(folder.status().done == range(0, 9));
}

TEST_CASE(
    "a manifest of an older flypath (no stamps) is checked in full, then stamped by a "
    "render",
    "[stamps][status]") {
    const StampedFolder folder("stamps_old_manifest");
    REQUIRE(folder.render() == "rendered 10, skipped 0, failed 0");
    // What an older flypath wrote: the same entries without "stat".
    const fs::path file = folder.out / "manifest.json";
    nlohmann::ordered_json old = nlohmann::ordered_json::parse(readWholeFile(file));
    for (auto& [frame, entry] : old["frames"].items())
        entry.erase("stat");
    writeFileAtomically(file, old.dump(2) + "\n");
    REQUIRE(readWholeFile(file).find("\"stat\"") == std::string::npos);
    const RenderManifest unstamped = RenderManifest::load(file);
    for (const auto& [frame, entry] : unstamped.frames())
        REQUIRE_FALSE(entry.stamp);

    // With no stamp to trust, the frame corrupted with its stamp kept is decoded.
    corruptKeepingStamp(folder.frame(4));
    const OutputStatus status = folder.status();
    CHECK(status.missing == std::vector<int>{4});
    CHECK(status.done.size() == 9);
    // A render renders it again and records every frame's stamp.
    CHECK(folder.render() == "rendered 1, skipped 9, failed 0");
    const RenderManifest stamped = RenderManifest::load(file);
    for (const auto& [frame, entry] : stamped.frames()) {
        INFO("frame " << frame);
        CHECK(entry.stamp == fileStamp(folder.frame(frame)));
    }
    CHECK(folder.status().done == range(0, 9));
}

TEST_CASE("lock-free fragments record stamps that status trusts", "[stamps][status]") {
    const StampedFolder folder("stamps_lock_free");
    REQUIRE(folder.render("0-4", true) == "rendered 5, skipped 0, failed 0");
    const RenderManifest merged = loadOutputManifest(folder.out);
    REQUIRE(merged.frames().size() == 5);
    for (const auto& [frame, entry] : merged.frames())
        CHECK(entry.stamp == fileStamp(folder.frame(frame)));
    corruptKeepingStamp(folder.frame(2));
    const OutputStatus status = folder.status();
    CHECK(status.done == range(0, 4));
    CHECK(status.missing == range(5, 9));
    CHECK(folder.status(true).missing == (std::vector<int>{2, 5, 6, 7, 8, 9}));
}
