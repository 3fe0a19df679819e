// loadYamlDocuments: what YAML::LoadAll reads, and a syntax error where
// yaml-cpp 0.7's LoadAll would loop forever (path/yaml_documents.h).

#include <catch2/catch.hpp>

#include <string>

#include "path/yaml_documents.h"

using namespace flypath;

namespace {

/// The exception loadYamlDocuments throws for `text` (fails the test if none).
YAML::Exception syntaxErrorOf(const std::string& text) {
    try {
        loadYamlDocuments(text);
    } catch (const YAML::Exception& e) {
        return e;
    }
    FAIL("no syntax error for: " << text);
    throw;  // not reached
}

}  // namespace

TEST_CASE("a token that starts no document is a syntax error at its place", "[yaml]") {
    // Each of these made YAML::LoadAll append null documents until memory ran
    // out (checked on this machine with yaml-cpp 0.7.0+dfsg-8).
    struct Case {
        const char* text;
        int line;  // 0-based, as yaml-cpp marks
        int column;
    };
    const Case cases[] = {
        {",\n", 0, 0},    {",", 0, 0},       {",a", 0, 0},
        {"[a]\n,", 1, 0}, {"!!str ,", 0, 6}, {"&x ,", 0, 3},
    };
    for (const Case& c : cases) {
        INFO("text: " << c.text);
        const YAML::Exception e = syntaxErrorOf(c.text);
        CHECK(e.mark.line == c.line);
        CHECK(e.mark.column == c.column);
        CHECK(e.msg == "unexpected ',' that starts no value");
    }
}

TEST_CASE("documents load as YAML::LoadAll loads them", "[yaml]") {
    const std::string text = "a: 1\n---\nb: 2\n---\n[c]\n";
    const YamlDocuments documents = loadYamlDocuments(text);
    const std::vector<YAML::Node> reference = YAML::LoadAll(text);
    REQUIRE(reference.size() == 3);
    const YamlNode root = documents.first.root();
    REQUIRE(root.isMap());
    REQUIRE(root.size() == 1);
    CHECK(root.key(0).scalar() == "a");
    CHECK(root.value(0).scalar() == "1");
    CHECK(root.mark().line == reference[0].Mark().line);
    REQUIRE(documents.others.size() == 2);
    CHECK(documents.others[0].line == reference[1].Mark().line);
    CHECK(documents.others[1].line == reference[2].Mark().line);
    CHECK(documents.others[1].column == reference[2].Mark().column);
}

TEST_CASE("an empty text has no document, an empty document its '---'", "[yaml]") {
    CHECK(loadYamlDocuments("").first.root().isNull());
    CHECK(loadYamlDocuments("").others.empty());
    CHECK(loadYamlDocuments("# only a comment\n").others.empty());

    const YamlDocuments documents = loadYamlDocuments("---\n---\n");
    CHECK(documents.first.root().isNull());
    REQUIRE(documents.others.size() == 1);
    CHECK(documents.others[0].line == 1);
    CHECK(documents.others[0].column == 0);
}

TEST_CASE("yaml-cpp's own syntax errors keep their mark", "[yaml]") {
    const YAML::Exception e = syntaxErrorOf("fps: 24\nsize: [320, 240\nkeys: []\n");
    CHECK(e.mark.line == 2);
    CHECK(e.mark.column == 4);
    CHECK(e.msg.find("unexpected") == std::string::npos);
}
