#pragma once
/// JSON as flypath writes it (status --json, sample --format json, the glTF
/// export): through nlohmann-json, never by hand, so that every string is
/// escaped as JSON requires.

#include <string>

#include <nlohmann/json.hpp>

namespace flypath {

/// `value` as JSON text, on one line (`indent` -1) or indented. Always valid
/// JSON: bytes of a string that are not UTF-8 (a file name is any bytes) are
/// written as U+FFFD instead of raw.
std::string dumpJson(const nlohmann::ordered_json& value, int indent = -1);

}  // namespace flypath
