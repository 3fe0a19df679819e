#include "path/yaml_documents.h"

#include <yaml-cpp/eventhandler.h>

#include <istream>
#include <optional>
#include <streambuf>

namespace flypath {
namespace {

/// Notes where each document starts (its first node, or its `---` when it
/// holds nothing), and hands the events of the first document to `builder`
/// (the later ones are not built).
class DocumentStarts : public YAML::EventHandler {
  public:
    explicit DocumentStarts(YamlTree::Builder& builder) : builder_(&builder) {}

    /// Where the document last handled starts.
    const YAML::Mark& start() const { return nodeSeen_ ? firstNode_ : documentStart_; }

    void OnDocumentStart(const YAML::Mark& mark) override {
        documentStart_ = mark;
        nodeSeen_ = false;
    }
    void OnDocumentEnd() override { builder_ = nullptr; }
    void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override {
        if (builder_)
            builder_->OnNull(mark, anchor);
    }
    void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override {
        node(mark);
        if (builder_)
            builder_->OnAlias(mark, anchor);
    }
    void OnScalar(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                  const std::string& value) override {
        node(mark);
        if (builder_)
            builder_->OnScalar(mark, tag, anchor, value);
    }
    void OnSequenceStart(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                         YAML::EmitterStyle::value style) override {
        node(mark);
        if (builder_)
            builder_->OnSequenceStart(mark, tag, anchor, style);
    }
    void OnSequenceEnd() override {
        if (builder_)
            builder_->OnSequenceEnd();
    }
    void OnMapStart(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                    YAML::EmitterStyle::value style) override {
        node(mark);
        if (builder_)
            builder_->OnMapStart(mark, tag, anchor, style);
    }
    void OnMapEnd() override {
        if (builder_)
            builder_->OnMapEnd();
    }

  private:
    void node(const YAML::Mark& mark) {
        if (!nodeSeen_)
            firstNode_ = mark;
        nodeSeen_ = true;
    }

    YamlTree::Builder* builder_;  ///< null after the first document
    YAML::Mark documentStart_;
    YAML::Mark firstNode_;
    bool nodeSeen_ = false;
};

/// Reads a string in place (std::istringstream would copy it: 12 MB for a
/// 100,000-key path). yaml-cpp only reads and puts back what it read.
class StringReader : public std::streambuf {
  public:
    explicit StringReader(const std::string& text) {
        char* begin = const_cast<char*>(text.data());  // the get area is never written
        setg(begin, begin, begin + text.size());
    }
};

std::string unexpectedText(const std::string& text, const YAML::Mark& mark) {
    if (mark.pos < 0 || static_cast<std::size_t>(mark.pos) >= text.size())
        return "unexpected text that starts no value";
    return "unexpected '" + std::string(1, text[static_cast<std::size_t>(mark.pos)]) +
           "' that starts no value";
}

}  // namespace

YamlDocuments loadYamlDocuments(const std::string& text) {
    StringReader reader(text);
    std::istream stream(&reader);
    YAML::Parser parser(stream);
    YamlDocuments documents;
    YamlTree::Builder builder(documents.first);
    DocumentStarts starts(builder);
    std::vector<YAML::Mark> documentMarks;
    std::optional<int> previousDocumentPos;
    while (parser.HandleNextDocument(starts)) {
        // The scanner's position is not public; a document that begins where
        // the previous one began consumed nothing and would repeat forever.
        const YAML::Mark& start = starts.start();
        if (previousDocumentPos && *previousDocumentPos == start.pos)
            throw YAML::ParserException(start, unexpectedText(text, start));
        previousDocumentPos = start.pos;
        documentMarks.push_back(start);
    }
    if (!documentMarks.empty())
        documents.others.assign(documentMarks.begin() + 1, documentMarks.end());
    return documents;
}

}  // namespace flypath
