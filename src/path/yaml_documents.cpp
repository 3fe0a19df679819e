#include "path/yaml_documents.h"

#include <yaml-cpp/eventhandler.h>

#include <optional>
#include <sstream>

namespace flypath {
namespace {

/// Notes where each document starts (its first node, or its `---` when it
/// holds nothing) and nothing else: the documents are not built.
class DocumentStarts : public YAML::EventHandler {
  public:
    /// Where the document last handled starts.
    const YAML::Mark& start() const { return nodeSeen_ ? firstNode_ : documentStart_; }

    void OnDocumentStart(const YAML::Mark& mark) override {
        documentStart_ = mark;
        nodeSeen_ = false;
    }
    void OnDocumentEnd() override {}
    void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
    void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override { node(mark); }
    void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                  const std::string&) override {
        node(mark);
    }
    void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                         YAML::EmitterStyle::value) override {
        node(mark);
    }
    void OnSequenceEnd() override {}
    void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                    YAML::EmitterStyle::value) override {
        node(mark);
    }
    void OnMapEnd() override {}

  private:
    void node(const YAML::Mark& mark) {
        if (!nodeSeen_)
            firstNode_ = mark;
        nodeSeen_ = true;
    }

    YAML::Mark documentStart_;
    YAML::Mark firstNode_;
    bool nodeSeen_ = false;
};

std::string unexpectedText(const std::string& text, const YAML::Mark& mark) {
    if (mark.pos < 0 || static_cast<std::size_t>(mark.pos) >= text.size())
        return "unexpected text that starts no value";
    return "unexpected '" + std::string(1, text[static_cast<std::size_t>(mark.pos)]) +
           "' that starts no value";
}

}  // namespace

YamlDocuments loadYamlDocuments(const std::string& text) {
    std::istringstream stream(text);
    YAML::Parser parser(stream);
    DocumentStarts starts;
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
    YamlDocuments documents;
    if (!documentMarks.empty()) {
        // The text is known to parse and to end; build its first document.
        documents.first = YAML::Load(text);
        documents.others.assign(documentMarks.begin() + 1, documentMarks.end());
    }
    return documents;
}

}  // namespace flypath
