// OUTDIR/manifest.journal (render/manifest_journal_pvt.h): a large manifest takes a
// few new entries as journal lines instead of a rewrite, every reader applies them,
// and nothing left behind or put in its place changes what OUTDIR records.
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <string>

#include <catch2/catch.hpp>

#include "render/manifest.h"
#include "render/manifest_journal_pvt.h"
#include "render_test_support.h"

using namespace flypath;

namespace fs = std::filesystem;

namespace {

std::string contentOf(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// A hash for frame `frame` of generation `generation`: 16 hex digits.
std::string hashOf(int frame, int generation) {
    char text[17];
    std::snprintf(text, sizeof text, "%08x%08x", static_cast<unsigned>(generation),
                  static_cast<unsigned>(frame));
    return text;
}

FileStamp stampOf(int frame) {
    return {74, 1'798'000'000, 123'456'789, static_cast<std::uint64_t>(frame) + 1};
}

std::map<int, ManifestEntry> entries(int first, int count, int generation) {
    std::map<int, ManifestEntry> out;
    for (int frame = first; frame < first + count; ++frame)
        out[frame] = {hashOf(frame, generation), 0.05, stampOf(frame)};
    return out;
}

/// An OUTDIR whose manifest.json has `frames` entries (generation 1), written whole.
fs::path outDirWith(const std::string& name, int frames) {
    const fs::path dir = test::freshOutputDir("manifest_journal/" + name);
    commitManifestEntries(dir, entries(0, frames, 1));
    return dir;
}

constexpr int kLarge = static_cast<int>(manifest_journal::kJournalMinFrames);

}  // namespace

TEST_CASE("a small manifest is written whole at every commit, with no journal", "[manifest]") {
    const fs::path dir = outDirWith("small", 100);
    commitManifestEntries(dir, entries(5, 1, 2));
    CHECK_FALSE(fs::exists(manifest_journal::journalFile(dir)));
    const RenderManifest manifest = RenderManifest::load(manifestFile(dir));
    CHECK(manifest.journalId().empty());
    CHECK(manifest.find(5)->hash == hashOf(5, 2));
    CHECK(contentOf(manifestFile(dir)).find("\"journal\"") == std::string::npos);
}

TEST_CASE("a large manifest takes new entries in its journal, and every reader applies it",
          "[manifest]") {
    const fs::path dir = outDirWith("large", kLarge);
    const std::string before = contentOf(manifestFile(dir));
    const std::string id = RenderManifest::load(manifestFile(dir)).journalId();
    REQUIRE(id.size() == 16);
    CHECK(manifest_journal::journalIdOfFile(manifestFile(dir)) == id);

    commitManifestEntries(dir, entries(5, 2, 2));       // frames 5 and 6 again
    commitManifestEntries(dir, entries(kLarge, 1, 2));  // and one past the end
    CHECK(contentOf(manifestFile(dir)) == before);      // not rewritten
    const std::string journal = contentOf(manifest_journal::journalFile(dir));
    CHECK(journal.rfind("{\"flypath_manifest_journal\": 1, \"extends\": \"" + id + "\"}\n", 0) ==
          0);
    CHECK(std::count(journal.begin(), journal.end(), '\n') == 4);

    std::string problem;
    for (const RenderManifest& read :
         {loadOutputManifest(dir), loadManifestForUpdate(dir, problem)}) {
        CHECK(read.frames().size() == static_cast<std::size_t>(kLarge) + 1);
        CHECK(read.find(4)->hash == hashOf(4, 1));
        CHECK(read.find(5)->hash == hashOf(5, 2));
        CHECK(read.find(6)->hash == hashOf(6, 2));
        CHECK(read.find(kLarge)->hash == hashOf(kLarge, 2));
        CHECK(read.find(5)->stamp == stampOf(5));
        CHECK(read.find(5)->cpuSeconds == 0.05);
        CHECK(read.dropped().empty());
    }
    CHECK(problem.empty());
    // manifest.json by itself is the state before the journal.
    CHECK(RenderManifest::load(manifestFile(dir)).find(5)->hash == hashOf(5, 1));
}

TEST_CASE("the journal is merged into manifest.json when it outgrows a sixteenth of it",
          "[manifest]") {
    const fs::path dir = outDirWith("compaction", kLarge);
    const std::string firstId = RenderManifest::load(manifestFile(dir)).journalId();
    commitManifestEntries(dir, entries(0, 10, 2));
    REQUIRE(fs::exists(manifest_journal::journalFile(dir)));
    // About 100 bytes a line: 12,000 lines are past 1 MiB (and a sixteenth of 2.6 MB).
    commitManifestEntries(dir, entries(100, 12'000, 3));
    CHECK_FALSE(fs::exists(manifest_journal::journalFile(dir)));
    const RenderManifest whole = RenderManifest::load(manifestFile(dir));
    CHECK(whole.journalId().size() == 16);
    CHECK(whole.journalId() != firstId);  // a new id: an old journal can never apply
    CHECK(whole.find(3)->hash == hashOf(3, 2));
    CHECK(whole.find(12'099)->hash == hashOf(12'099, 3));
    CHECK(whole.find(12'100)->hash == hashOf(12'100, 1));
}

TEST_CASE("a journal left behind by a rewrite, or naming another manifest, is never applied",
          "[manifest]") {
    const fs::path dir = outDirWith("left_behind", kLarge);
    commitManifestEntries(dir, entries(7, 1, 2));
    const std::string oldJournal = contentOf(manifest_journal::journalFile(dir));
    // A rewrite (as a claim makes) merges the journal in and retires it ...
    RenderManifest manifest = loadOutputManifest(dir);
    manifest.set(7, {hashOf(7, 3), 0.05, stampOf(7)});
    writeManifest(dir, manifest);
    CHECK_FALSE(fs::exists(manifest_journal::journalFile(dir)));
    // ... and if a crash left the old journal in place, its older entry does not win.
    std::ofstream(manifest_journal::journalFile(dir), std::ios::binary) << oldJournal;
    CHECK(loadOutputManifest(dir).find(7)->hash == hashOf(7, 3));
    CHECK(loadOutputManifest(dir).dropped().empty());
    // The next commit replaces it rather than appending to it.
    commitManifestEntries(dir, entries(8, 1, 4));
    const RenderManifest after = loadOutputManifest(dir);
    CHECK(after.find(7)->hash == hashOf(7, 3));
    CHECK(after.find(8)->hash == hashOf(8, 4));
}

TEST_CASE("a journal line cut short is left out and named, and the next one starts a new line",
          "[manifest]") {
    const fs::path dir = outDirWith("torn", kLarge);
    commitManifestEntries(dir, entries(1, 1, 2));
    std::ofstream(manifest_journal::journalFile(dir), std::ios::binary | std::ios::app)
        << "{\"frame\": 2, \"hash\": \"00000002000";  // a crash in the middle of a write
    RenderManifest read = loadOutputManifest(dir);
    CHECK(read.find(1)->hash == hashOf(1, 2));
    // Which frame the cut line was for is not known: manifest.json's entry stays, and
    // the frame's file (stamped otherwise now) is checked and hashed in full again.
    CHECK(read.find(2)->hash == hashOf(2, 1));
    REQUIRE(read.dropped().size() == 1);
    CHECK(read.dropped().front() == "manifest.journal line 3: not a frame's entry");

    commitManifestEntries(dir, entries(3, 1, 2));
    read = loadOutputManifest(dir);
    CHECK(read.find(3)->hash == hashOf(3, 2));
    CHECK(read.dropped().size() == 1);
    CHECK(contentOf(manifest_journal::journalFile(dir)).find("0002000\n{\"frame\": 3,") !=
          std::string::npos);
}

TEST_CASE("a FIFO, a device or a link in place of the journal neither blocks nor redirects",
          "[manifest]") {
    const fs::path dir = outDirWith("special", kLarge);
    const fs::path journal = manifest_journal::journalFile(dir);
    SECTION("a FIFO") {
        REQUIRE(::mkfifo(journal.c_str(), 0600) == 0);
    }
    SECTION("/dev/zero") {
        fs::create_symlink("/dev/zero", journal);
    }
    SECTION("a link to a file elsewhere") {
        std::ofstream(dir / "elsewhere") << "kept\n";
        fs::create_symlink(dir / "elsewhere", journal);
    }
    // Read: its entries are left out (it has none a reader could trust), the rest stay.
    const RenderManifest read = loadOutputManifest(dir);
    CHECK(read.frames().size() == static_cast<std::size_t>(kLarge));
    REQUIRE(read.dropped().size() == 1);
    CHECK_THAT(read.dropped().front(), Catch::Contains("manifest.journal"));
    // Written: never through it; manifest.json is written whole and it is gone.
    commitManifestEntries(dir, entries(9, 1, 2));
    CHECK_FALSE(fs::exists(fs::symlink_status(journal)));
    CHECK(RenderManifest::load(manifestFile(dir)).find(9)->hash == hashOf(9, 2));
    if (fs::exists(dir / "elsewhere"))
        CHECK(contentOf(dir / "elsewhere") == "kept\n");
}

TEST_CASE("a journal of another version is refused as another version's manifest is",
          "[manifest]") {
    const fs::path dir = outDirWith("future", kLarge);
    const std::string id = RenderManifest::load(manifestFile(dir)).journalId();
    std::ofstream(manifest_journal::journalFile(dir))
        << "{\"flypath_manifest_journal\": 2, \"extends\": \"" << id << "\"}\n";
    CHECK_THROWS_AS(loadOutputManifest(dir), UnknownManifestVersion);
    std::string problem;
    CHECK_THROWS_WITH(loadManifestForUpdate(dir, problem),
                      Catch::Contains("manifest journal of another version"));
}
