#pragma once
/// A YAML document as a compact tree, built from yaml-cpp's parser events.
///
/// It holds what the readers (yaml_reader.h) ask of a YAML::Node: the kind,
/// the scalar text, whether a scalar was quoted, the mark, sequence elements
/// and map pairs in file order (duplicate keys kept), an alias sharing its
/// anchor's node. YAML::Load's node tree costs about 7 KB per path key
/// (valgrind massif, issue 12); this tree about 0.8 KB, in three flat arrays.

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/mark.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace flypath {

class YamlTree;

/// One node of a YamlTree, a view (the tree must outlive it). A default node
/// is null with a null mark, as the YAML::Node of a text with no document.
class YamlNode {
  public:
    YamlNode() = default;

    bool isNull() const;
    bool isScalar() const;
    bool isSequence() const;
    bool isMap() const;
    /// A scalar written in quotes (yaml-cpp's non-specific tag "!").
    bool isQuoted() const;
    /// The text of a scalar; empty for any other node.
    const std::string& scalar() const;
    /// Where the node starts, 0-based (for a null value: the next token).
    YAML::Mark mark() const;
    /// Elements of a sequence, pairs of a map, 0 for any other node.
    std::size_t size() const;
    /// Element `i` of a sequence (i < size()).
    YamlNode operator[](std::size_t i) const;
    /// The key and the value of pair `i` of a map (i < size()).
    YamlNode key(std::size_t i) const;
    YamlNode value(std::size_t i) const;

  private:
    friend class YamlTree;
    YamlNode(const YamlTree* tree, std::uint32_t index) : tree_(tree), index_(index) {}
    YamlNode child(std::size_t i) const;

    const YamlTree* tree_ = nullptr;
    std::uint32_t index_ = 0;
};

/// A document's nodes. Its YamlNode views point at the tree: do not move it while they live.
class YamlTree {
  public:
    /// The document's root: a null node when the tree is empty.
    YamlNode root() const;

    /// Builds a tree from one document's events (YAML::Parser::HandleNextDocument),
    /// as yaml-cpp's own NodeBuilder does for YAML::Load.
    class Builder : public YAML::EventHandler {
      public:
        explicit Builder(YamlTree& tree) : tree_(tree) {}

        void OnDocumentStart(const YAML::Mark&) override {}
        void OnDocumentEnd() override {}
        void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override;
        void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override;
        void OnScalar(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                      const std::string& value) override;
        void OnSequenceStart(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                             YAML::EmitterStyle::value style) override;
        void OnSequenceEnd() override;
        void OnMapStart(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                        YAML::EmitterStyle::value style) override;
        void OnMapEnd() override;

      private:
        std::uint32_t add(const YAML::Mark& mark, YAML::anchor_t anchor, int kind);
        void attach(std::uint32_t index);
        void open(std::uint32_t index);
        void close();

        YamlTree& tree_;
        /// The children of each open collection, innermost last (reused, not freed).
        std::vector<std::vector<std::uint32_t>> open_;
        std::size_t depth_ = 0;
        std::vector<std::uint32_t> anchors_;  ///< node of each anchor (yaml-cpp counts from 1)
        bool rootSet_ = false;
    };

  private:
    friend class YamlNode;
    enum Kind : std::uint8_t { Null, Scalar, Sequence, Map };
    struct Entry {
        Kind kind = Null;
        bool quoted = false;
        int pos = 0;
        int line = 0;
        int column = 0;
        /// A scalar: its index in scalars_. A collection: its first child in
        /// children_ (a map's children are key, value, key, value, ...).
        std::uint32_t first = 0;
        std::uint32_t count = 0;  ///< elements or pairs
    };
    std::vector<Entry> entries_;
    std::vector<std::uint32_t> children_;
    std::vector<std::string> scalars_;
    std::uint32_t root_ = 0;
    bool empty_ = true;
};

}  // namespace flypath
