#pragma once
/// Splitting a YAML text into documents with a parse that always ends.
///
/// yaml-cpp 0.7's YAML::LoadAll never returns on some inputs: for a file
/// holding only `,` and a newline, SingleDocParser::HandleNode meets the
/// flow-entry token at document level, reports a null node without consuming
/// it, so Parser::HandleNextDocument returns true forever and LoadAll appends
/// null documents until memory runs out (about 250 MB/s here; upstream issue
/// #1040, fixed after 0.8.0, not in Debian 12's 0.7.0).

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "path/yaml_tree.h"

namespace flypath {

struct YamlDocuments {
    YamlTree first;                  ///< the first document; empty when the text holds none
    std::vector<YAML::Mark> others;  ///< where each document after the first starts
};

/// What YAML::LoadAll reads from `text`, but bounded: a document that
/// consumes no input (so that the next one would start at the same place) is a
/// syntax error at that place. Throws YAML::Exception, as LoadAll does. The
/// text is parsed once: the first document's tree is built as it is read.
YamlDocuments loadYamlDocuments(const std::string& text);

}  // namespace flypath
