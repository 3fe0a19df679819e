#include "path/yaml_tree.h"

namespace flypath {

bool YamlNode::isNull() const {
    return !tree_ || tree_->entries_[index_].kind == YamlTree::Null;
}

bool YamlNode::isScalar() const {
    return tree_ && tree_->entries_[index_].kind == YamlTree::Scalar;
}

bool YamlNode::isSequence() const {
    return tree_ && tree_->entries_[index_].kind == YamlTree::Sequence;
}

bool YamlNode::isMap() const {
    return tree_ && tree_->entries_[index_].kind == YamlTree::Map;
}

bool YamlNode::isQuoted() const {
    return isScalar() && tree_->entries_[index_].quoted;
}

const std::string& YamlNode::scalar() const {
    static const std::string none;
    return isScalar() ? tree_->scalars_[tree_->entries_[index_].first] : none;
}

YAML::Mark YamlNode::mark() const {
    YAML::Mark mark = YAML::Mark::null_mark();
    if (tree_) {
        const YamlTree::Entry& e = tree_->entries_[index_];
        mark.pos = e.pos;
        mark.line = e.line;
        mark.column = e.column;
    }
    return mark;
}

std::size_t YamlNode::size() const {
    return isSequence() || isMap() ? tree_->entries_[index_].count : 0;
}

YamlNode YamlNode::child(std::size_t i) const {
    return YamlNode(tree_, tree_->children_[tree_->entries_[index_].first + i]);
}

YamlNode YamlNode::operator[](std::size_t i) const {
    return child(i);
}

YamlNode YamlNode::key(std::size_t i) const {
    return child(2 * i);
}

YamlNode YamlNode::value(std::size_t i) const {
    return child(2 * i + 1);
}

YamlNode YamlTree::root() const {
    return empty_ ? YamlNode() : YamlNode(this, root_);
}

std::uint32_t YamlTree::Builder::add(const YAML::Mark& mark, YAML::anchor_t anchor, int kind) {
    const auto index = static_cast<std::uint32_t>(tree_.entries_.size());
    Entry entry;
    entry.kind = static_cast<Kind>(kind);
    entry.pos = mark.pos;
    entry.line = mark.line;
    entry.column = mark.column;
    tree_.entries_.push_back(entry);
    if (anchor != YAML::NullAnchor) {
        if (anchors_.size() <= anchor)
            anchors_.resize(anchor + 1);
        anchors_[anchor] = index;
    }
    return index;
}

void YamlTree::Builder::attach(std::uint32_t index) {
    if (depth_ > 0) {
        open_[depth_ - 1].push_back(index);
    } else if (!rootSet_) {
        tree_.root_ = index;
        tree_.empty_ = false;
        rootSet_ = true;
    }
}

void YamlTree::Builder::open(std::uint32_t index) {
    attach(index);
    if (open_.size() == depth_)
        open_.emplace_back();
    open_[depth_].clear();
    open_[depth_].push_back(index);  // the collection itself, then its children
    ++depth_;
}

void YamlTree::Builder::close() {
    std::vector<std::uint32_t>& members = open_[depth_ - 1];
    Entry& entry = tree_.entries_[members.front()];
    entry.first = static_cast<std::uint32_t>(tree_.children_.size());
    const std::size_t children = members.size() - 1;
    entry.count = static_cast<std::uint32_t>(entry.kind == Map ? children / 2 : children);
    tree_.children_.insert(tree_.children_.end(), members.begin() + 1, members.end());
    --depth_;
}

void YamlTree::Builder::OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) {
    attach(add(mark, anchor, Null));
}

void YamlTree::Builder::OnAlias(const YAML::Mark&, YAML::anchor_t anchor) {
    // The parser has checked that the anchor exists; the alias is its node.
    attach(anchors_[anchor]);
}

void YamlTree::Builder::OnScalar(const YAML::Mark& mark, const std::string& tag,
                                 YAML::anchor_t anchor, const std::string& value) {
    const std::uint32_t index = add(mark, anchor, Scalar);
    Entry& entry = tree_.entries_[index];
    entry.quoted = tag == "!";
    entry.first = static_cast<std::uint32_t>(tree_.scalars_.size());
    tree_.scalars_.push_back(value);
    attach(index);
}

void YamlTree::Builder::OnSequenceStart(const YAML::Mark& mark, const std::string&,
                                        YAML::anchor_t anchor, YAML::EmitterStyle::value) {
    open(add(mark, anchor, Sequence));
}

void YamlTree::Builder::OnSequenceEnd() {
    close();
}

void YamlTree::Builder::OnMapStart(const YAML::Mark& mark, const std::string&,
                                   YAML::anchor_t anchor, YAML::EmitterStyle::value) {
    open(add(mark, anchor, Map));
}

void YamlTree::Builder::OnMapEnd() {
    close();
}

}  // namespace flypath
