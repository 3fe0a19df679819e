// manifest.json's frames read and written in one pass (render/manifest_entries_pvt.h):
// the bytes nlohmann's dump(2) writes, and the entries its parser reads.
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "render/manifest.h"

using namespace flypath;

namespace {

using Json = nlohmann::ordered_json;

/// Every `"cpu_seconds": X` value of a manifest's text, in order.
std::vector<std::string> cpuTexts(const std::string& text) {
    std::vector<std::string> values;
    const std::string key = "\"cpu_seconds\": ";
    for (std::size_t at = text.find(key); at != std::string::npos; at = text.find(key, at)) {
        at += key.size();
        values.push_back(text.substr(at, text.find('\n', at) - at));
    }
    return values;
}

/// The same manifest written compactly: nlohmann's parser reads all of it.
std::string compact(const std::string& text) {
    return nlohmann::json::parse(text).dump() + "\n";
}

void checkSameEntries(const RenderManifest& a, const RenderManifest& b) {
    REQUIRE(a.frames().size() == b.frames().size());
    for (const auto& [frame, entry] : a.frames()) {
        const ManifestEntry* other = b.find(frame);
        REQUIRE(other != nullptr);
        CHECK(other->hash == entry.hash);
        CHECK(other->cpuSeconds == entry.cpuSeconds);
    }
    CHECK(a.dropped() == b.dropped());
}

std::string hexHash(std::mt19937_64& random) {
    char text[17];
    std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(random()));
    return text;
}

}  // namespace

TEST_CASE("manifest cpu_seconds are written as nlohmann's dump writes them", "[render]") {
    // Every millisecond up to 200 s, then random ones up to the writer's own range
    // (100,000 s) and beyond it, where nlohmann writes them itself.
    std::vector<double> seconds;
    for (long long millis = 0; millis <= 200'000; ++millis)
        seconds.push_back(static_cast<double>(millis) / 1e3);
    std::mt19937_64 random(22);
    std::uniform_int_distribution<long long> millis(0, 200'000'000);
    for (int i = 0; i < 100'000; ++i)
        seconds.push_back(static_cast<double>(millis(random)) / 1e3);
    for (const double odd : {1e-7, 0.0004999, 0.0005, 123.4564999, 1e17, 3.25e-3})
        seconds.push_back(odd);
    RenderManifest manifest;
    for (std::size_t i = 0; i < seconds.size(); ++i)
        manifest.set(static_cast<int>(i), {"0123456789abcdef", seconds[i]});
    const std::vector<std::string> written = cpuTexts(manifest.toJson());
    REQUIRE(written.size() == seconds.size());
    std::size_t differ = 0;
    for (std::size_t i = 0; i < seconds.size(); ++i) {
        if (written[i] != Json(std::round(seconds[i] * 1e3) / 1e3).dump()) {
            UNSCOPED_INFO(seconds[i] << " written as " << written[i]);
            ++differ;
        }
    }
    CHECK(differ == 0);
}

TEST_CASE("a manifest as flypath writes it reads as nlohmann's parser reads it", "[render]") {
    std::mt19937_64 random(7);
    RenderManifest manifest;
    RenderRecord record;
    record.pathFile = "/work/paths/\"frames\": {fly}.yaml";  // the head's own "frames"
    record.orientation = "slerp";
    record.quality = "preview";
    record.frameCount = 5000;
    record.width = 8;
    record.height = 6;
    record.selection = "0-4999";
    manifest.setRecord(record);
    std::uniform_real_distribution<double> cost(0.0, 90.0);
    for (int frame = 0; frame < 5000; frame += 1 + static_cast<int>(random() % 3))
        manifest.set(frame, {hexHash(random), std::round(cost(random) * 1e3) / 1e3});
    const std::string text = manifest.toJson();
    const RenderManifest fast = RenderManifest::parse(text, "m.json");
    checkSameEntries(manifest, fast);
    checkSameEntries(RenderManifest::parse(compact(text), "m.json"), fast);
    REQUIRE(fast.record());
    CHECK(fast.record()->pathFile == record.pathFile);
    CHECK(fast.toJson() == text);
}

TEST_CASE("a manifest laid out otherwise is read by nlohmann's parser, entry by entry",
          "[render]") {
    RenderManifest manifest;
    manifest.set(3, {"0123456789abcdef", 0.25});
    manifest.set(10, {"fedcba9876543210", 2.0});
    const std::string text = manifest.toJson();
    auto edited = [&](const std::string& from, const std::string& to) {
        std::string copy = text;
        const std::size_t at = copy.find(from);
        REQUIRE(at != std::string::npos);
        copy.replace(at, from.size(), to);
        return RenderManifest::parse(copy, "m.json");
    };
    // Each of these leaves the one-pass layout: what they mean is nlohmann's reading.
    CHECK(edited("\"10\"", "\"010\"").find(10)->hash == "fedcba9876543210");
    CHECK(edited("0.25", "2.5e-1").find(3)->cpuSeconds == 0.25);
    CHECK(edited("\"10\"", "\"3\"").find(3)->hash == "fedcba9876543210");  // the later wins
    CHECK(edited("\"10\"", "\"3\"").frames().size() == 1);
    CHECK(edited("fedcba9876543210", "FEDCBA9876543210").dropped() ==
          std::vector<std::string>{"frame 10: hash 'FEDCBA9876543210' is not 16 hex digits"});
    CHECK(edited("0.25", "-0.25").dropped() ==
          std::vector<std::string>{"frame 3: cpu_seconds is not a number >= 0"});
    CHECK(edited("2.0\n", "2.0, \"note\": [1]\n").find(10)->cpuSeconds == 2.0);
    CHECK_THROWS_WITH(edited("\n  }\n}\n", "\n  }\n}\n,"), Catch::Contains("m.json"));
    CHECK_THROWS_WITH(edited("\"flypath_manifest\": 1", "\"flypath_manifest\": 2"),
                      Catch::Contains("version 2"));
    // A head with an earlier "frames" of its own (spelt with an escape): both are read.
    const RenderManifest twice =
        edited("\"hash\": \"fnv1a-64\",",
               "\"hash\": \"fnv1a-64\", \"fr\\u0061mes\": {\"1\": {\"hash\": "
               "\"00000000000000aa\"}},");
    CHECK(twice.frames().size() == 3);
    CHECK(twice.find(1)->hash == "00000000000000aa");
}
