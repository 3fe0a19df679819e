#pragma once
/// Generic readers for YAML input files: fields of a map, numbers, vectors,
/// words and enum names, each problem collected as a diagnostic with a
/// 1-based location. They know nothing of a path file's schema (path_parser.h
/// holds that), so any other YAML input can reuse them.

#include <yaml-cpp/mark.h>

#include <optional>
#include <string>
#include <vector>

#include "core/enum_names.h"
#include "core/error.h"
#include "path/suggest.h"
#include "path/yaml_tree.h"
#include "rotation/quaternion.h"

namespace flypath {

/// Collects diagnostics with 1-based locations from yaml-cpp's 0-based marks.
class Reporter {
  public:
    explicit Reporter(std::string file) : file_(std::move(file)) {}

    /// The location of `mark` in this reporter's file (no line:col when unknown).
    SourceLocation at(const YAML::Mark& mark) const;
    void error(const YAML::Mark& mark, std::string message);
    void warning(const YAML::Mark& mark, std::string message);
    bool hasErrors() const { return flypath::hasErrors(diagnostics_); }
    std::vector<Diagnostic>& diagnostics() { return diagnostics_; }

  private:
    std::string file_;
    std::vector<Diagnostic> diagnostics_;
};

/// `s` in single quotes, as messages name fields and values.
std::string quote(const std::string& s);

/// What a node is, for "expected X, got Y" messages.
std::string kindOf(const YamlNode& node);

/// A null node's mark points past it (at the next token), so messages about a
/// missing value go to `fallback` (its field name) instead.
YAML::Mark markOf(const YamlNode& value, const YAML::Mark& fallback);

/// One field of a YAML map.
struct Field {
    std::string name;
    YamlNode key;
    YamlNode value;
    YAML::Mark keyMark() const { return key.mark(); }
    YAML::Mark valueMark() const { return markOf(value, key.mark()); }
};

/// The fields of a map, with unknown names (and a did-you-mean) and
/// duplicates reported. `context` ends the messages ("in key 3").
class Fields {
  public:
    Fields(const YamlNode& map, const std::string& context, const std::vector<std::string>& allowed,
           Reporter& reporter);

    const Field* find(const std::string& name) const;
    const std::vector<Field>& all() const { return fields_; }
    /// The allowed names that the unknown fields (reported already) were
    /// likely meant to be, e.g. "look_at" for a field 'lookat'.
    const std::vector<std::string>& suggestedForUnknown() const { return suggested_; }

  private:
    std::vector<Field> fields_;
    std::vector<std::string> suggested_;
};

/// A field a schema requires in a map, and how its message shows it: the hint follows the
/// name (" [x, y, z]", " (for instance YXZ)", or nothing).
struct RequiredField {
    std::string name;
    std::string hint;
};

/// The `required` fields of `fields`, in the order asked; when some are missing, an error
/// at `mark` for each ("OWNER has no 'NAME'HINT", owner as "'euler'" or "key 3") and
/// nullopt.
std::optional<std::vector<const Field*>> requireFields(const Fields& fields,
                                                       const std::string& owner,
                                                       const YAML::Mark& mark,
                                                       const std::vector<RequiredField>& required,
                                                       Reporter& r);

/// A finite number, or an error naming `what` at `mark`.
std::optional<double> readNumber(const YamlNode& node, const YAML::Mark& mark,
                                 const std::string& what, Reporter& r);

/// A list of exactly `names.size()` finite numbers, `shape` describing it.
std::optional<std::vector<double>> readNumbers(const YamlNode& node, const YAML::Mark& mark,
                                               const std::string& what,
                                               const std::vector<std::string>& names,
                                               const std::string& shape, Reporter& r);

/// [x, y, z].
std::optional<Vec3> readVec3(const Field& f, const std::string& what, Reporter& r);

/// A single word or name.
std::optional<std::string> readText(const Field& f, const std::string& what, Reporter& r);

/// True when the field is a map; otherwise an error ("must be a map {contents}").
bool expectMap(const Field& f, const std::string& what, const std::string& contents, Reporter& r);

/// Reads an enum value by name, listing the allowed names (and a did-you-mean) on error.
template <class Value>
std::optional<Value> readEnum(const Field& f, const std::string& what,
                              const EnumNames<Value>& table, Reporter& r) {
    const std::optional<std::string> text = readText(f, what, r);
    if (!text)
        return std::nullopt;
    if (std::optional<Value> value = table.parse(*text))
        return value;
    const std::vector<std::string> names = table.names();
    std::string message = "unknown " + what + " " + quote(*text);
    const std::string suggestion = closestMatch(*text, names);
    if (!suggestion.empty())
        message += "; did you mean " + quote(suggestion) + "?";
    message += " Allowed: " + joinNames(names);
    r.error(f.valueMark(), message);
    return std::nullopt;
}

}  // namespace flypath
