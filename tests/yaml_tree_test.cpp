// YamlTree: the same tree yaml-cpp's YAML::Load builds (kinds, scalars,
// quoting, marks, pairs in order), so that the path loader reads and reports
// exactly what it read and reported from YAML::Node (path/yaml_tree.h).

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>

#include "path/yaml_documents.h"

using namespace flypath;

namespace {

/// Compares `mine` with yaml-cpp's node, recursively; `where` names the node in failures.
void requireSameTree(const YamlNode& mine, const YAML::Node& theirs, const std::string& where) {
    INFO("node " << where);
    REQUIRE(mine.isNull() == theirs.IsNull());
    REQUIRE(mine.isScalar() == theirs.IsScalar());
    REQUIRE(mine.isSequence() == theirs.IsSequence());
    REQUIRE(mine.isMap() == theirs.IsMap());
    CHECK(mine.mark().pos == theirs.Mark().pos);
    CHECK(mine.mark().line == theirs.Mark().line);
    CHECK(mine.mark().column == theirs.Mark().column);
    if (theirs.IsScalar()) {
        CHECK(mine.scalar() == theirs.Scalar());
        CHECK(mine.isQuoted() == (theirs.Tag() == "!"));
    }
    if (theirs.IsSequence()) {
        REQUIRE(mine.size() == theirs.size());
        for (std::size_t i = 0; i < theirs.size(); ++i)
            requireSameTree(mine[i], theirs[i], where + "[" + std::to_string(i) + "]");
    }
    if (theirs.IsMap()) {
        std::size_t i = 0;
        for (auto it = theirs.begin(); it != theirs.end(); ++it, ++i) {
            REQUIRE(i < mine.size());
            const std::string pair = where + "{" + std::to_string(i) + "}";
            requireSameTree(mine.key(i), it->first, pair + ".key");
            requireSameTree(mine.value(i), it->second, pair + ".value");
        }
        CHECK(mine.size() == i);
    }
}

void requireSameAsYamlLoad(const std::string& text) {
    INFO("text: " << text.substr(0, 200));
    const YamlDocuments documents = loadYamlDocuments(text);
    requireSameTree(documents.first.root(), YAML::Load(text), "root");
}

/// A path like bench/make_long_path.py's, every key form and both YAML
/// styles in turn, with a few of the problems the loader reports.
std::string generatedPath(int keys) {
    std::ostringstream out;
    out << "fps: 24\nsize: [320, 240]\nkeys:\n";
    char line[256];
    for (int i = 0; i < keys; ++i) {
        const double a = 0.37 * i;
        std::snprintf(line, sizeof line, "%.6f, %.6f, %.6f", 20 * std::sin(a),
                      2 + std::sin(0.11 * i), 20 * std::cos(0.7 * a));
        const std::string position = line;
        const double yaw = std::fmod(37.0 * i, 360.0) - 180.0;
        switch (i % 6) {
            case 0:
                out << "  - time: " << i * 0.5 << "\n    position: [" << position
                    << "]\n    quaternion: [" << std::cos(yaw / 2) << ", 0, " << std::sin(yaw / 2)
                    << ", 0]\n";
                break;
            case 1:
                out << "  - {time: " << i * 0.5 << ", position: [" << position
                    << "], euler: {order: YXZ, degrees: [" << yaw << ", 10, 0]}}\n";
                break;
            case 2:
                out << "  - time: '" << i * 0.5 << "'\n    position: [" << position
                    << "]\n    look_at: [0, 0, 0]\n    lookat: ~\n";
                break;
            case 3:
                out << "  - frame: " << i * 12 << "\n    position: &p" << i << " [" << position
                    << "]\n    axis_angle: {axis: [0, 1, 0], degrees: !!str " << yaw << "}\n";
                break;
            case 4:
                out << "  - time: " << i * 0.5 << "\n    position: *p" << i - 1
                    << "\n    fov:\n    euler:\n      order: \"zyx\"\n      degrees: [1, 2, 3]\n";
                break;
            default:
                out << "  - {time: " << i * 0.5 << ", time: 1, position: [" << position
                    << "], quaternion: [1, 0, 0, 0], tension: 0.5}\n";
                break;
        }
    }
    out << "closed: append\n";
    return out.str();
}

}  // namespace

TEST_CASE("a generated 2,000-key path reads into the tree YAML::Load builds", "[yaml]") {
    requireSameAsYamlLoad(generatedPath(2000));
}

TEST_CASE("YAML's corners read into the tree YAML::Load builds", "[yaml]") {
    const char* texts[] = {
        "a: 1\n",
        "~\n",
        "just a scalar\n",
        "'quoted'\n",
        "- a\n- 'b'\n- \"c\"\n- ! d\n- !!str 5\n- !custom e\n-\n- ~\n- null\n",
        "a:\nb: ~\nc: {}\nd: []\n",
        "a: 1\na: 2\nb: 3\n",
        "? [x, y]\n: complex key\n? {k: v}\n: 2\n[1, 2]: flow key\n",
        "base: &b {x: 1, y: [1, 2]}\nother: *b\nlist: [*b, &s scalar, *s]\n",
        "{a: 1, b: [2, 3], c: {d: 4}}\n",
        "text: |\n  two\n  lines\nfolded: >\n  one\n  line\n",
        "# comment only before\n---\nfirst: document\n---\nsecond: document\n",
        "---\n---\n",
        "keys:\n  - time: 0\n    position: [0, 0, 0]\n  -\n  - [1, 2]\n",
    };
    for (const char* text : texts)
        requireSameAsYamlLoad(text);
}

TEST_CASE("a text with no document reads as a null root with a null mark", "[yaml]") {
    const YamlDocuments documents = loadYamlDocuments("# nothing\n");
    CHECK(documents.first.root().isNull());
    CHECK(documents.first.root().mark().is_null());
    CHECK(documents.first.root().size() == 0);
    CHECK(documents.first.root().scalar().empty());
}
