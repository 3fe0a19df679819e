#include "path/yaml_reader.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>

namespace flypath {

SourceLocation Reporter::at(const YAML::Mark& mark) const {
    SourceLocation where;
    where.file = file_;
    if (mark.line >= 0 && mark.column >= 0) {
        where.line = mark.line + 1;
        where.column = mark.column + 1;
    }
    return where;
}

void Reporter::error(const YAML::Mark& mark, std::string message) {
    diagnostics_.push_back({Severity::Error, at(mark), std::move(message)});
}

void Reporter::warning(const YAML::Mark& mark, std::string message) {
    diagnostics_.push_back({Severity::Warning, at(mark), std::move(message)});
}

std::string quote(const std::string& s) {
    return "'" + s + "'";
}

std::string kindOf(const YamlNode& node) {
    if (node.isNull())
        return "nothing";
    if (node.isSequence())
        return "a list";
    if (node.isMap())
        return "a map";
    if (node.isQuoted())
        return "the quoted text \"" + node.scalar() + "\"";
    return quote(node.scalar());
}

YAML::Mark markOf(const YamlNode& value, const YAML::Mark& fallback) {
    if (value.isNull() || value.mark().line < 0)
        return fallback;
    return value.mark();
}

Fields::Fields(const YamlNode& map, const std::string& context,
               const std::vector<std::string>& allowed, Reporter& reporter) {
    for (std::size_t i = 0; i < map.size(); ++i) {
        const YamlNode key = map.key(i);
        if (!key.isScalar()) {
            reporter.error(key.mark(),
                           "a field name must be a plain word, got " + kindOf(key) + " " + context);
            continue;
        }
        const std::string& name = key.scalar();
        if (std::find(allowed.begin(), allowed.end(), name) == allowed.end()) {
            std::string message = "unknown field " + quote(name) + " " + context;
            const std::string suggestion = closestMatch(name, allowed);
            if (!suggestion.empty()) {
                message += "; did you mean " + quote(suggestion) + "?";
                suggested_.push_back(suggestion);
            }
            message += " (allowed: " + joinNames(allowed) + ")";
            reporter.error(key.mark(), message);
            continue;
        }
        if (const Field* first = find(name)) {
            reporter.error(key.mark(), "duplicate field " + quote(name) + " " + context +
                                           " (first given at line " +
                                           std::to_string(first->keyMark().line + 1) + ")");
            continue;
        }
        fields_.push_back({name, key, map.value(i)});
    }
}

const Field* Fields::find(const std::string& name) const {
    for (const Field& f : fields_) {
        if (f.name == name)
            return &f;
    }
    return nullptr;
}

namespace {

bool isNonFiniteSpelling(std::string text) {
    for (char& c : text)
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (!text.empty() && (text[0] == '+' || text[0] == '-'))
        text.erase(0, 1);
    return text == ".inf" || text == ".nan" || text == "inf" || text == "nan" || text == "infinity";
}

}  // namespace

std::optional<double> readNumber(const YamlNode& node, const YAML::Mark& mark,
                                 const std::string& what, Reporter& r) {
    if (node.isNull()) {
        r.error(mark, what + " has no value; expected a number");
        return std::nullopt;
    }
    if (!node.isScalar() || node.isQuoted()) {
        r.error(mark, what + " must be a number, got " + kindOf(node));
        return std::nullopt;
    }
    const std::string& text = node.scalar();
    if (isNonFiniteSpelling(text)) {
        r.error(mark, what + " must be a finite number, got " + text);
        return std::nullopt;
    }
    char* end = nullptr;
    const double value = std::strtod(text.c_str(), &end);
    if (text.empty() || end != text.c_str() + text.size()) {
        r.error(mark, what + " must be a number, got " + quote(text));
        return std::nullopt;
    }
    if (!std::isfinite(value)) {
        r.error(mark, what + " must be a finite number, got " + text + " (out of range)");
        return std::nullopt;
    }
    return value;
}

std::optional<std::vector<double>> readNumbers(const YamlNode& node, const YAML::Mark& mark,
                                               const std::string& what,
                                               const std::vector<std::string>& names,
                                               const std::string& shape, Reporter& r) {
    if (node.isNull()) {
        r.error(mark, what + " has no value; expected " + shape);
        return std::nullopt;
    }
    if (!node.isSequence()) {
        r.error(mark, what + " must be " + shape + ", got " + kindOf(node));
        return std::nullopt;
    }
    if (node.size() != names.size()) {
        r.error(mark, what + " must be " + shape + ", got " + std::to_string(node.size()) +
                          (node.size() == 1 ? " value" : " values"));
        return std::nullopt;
    }
    std::vector<double> values;
    bool ok = true;
    for (std::size_t i = 0; i < names.size(); ++i) {
        const YamlNode element = node[i];
        const std::optional<double> v =
            readNumber(element, markOf(element, mark), names[i] + " of " + what, r);
        ok = ok && v.has_value();
        values.push_back(v.value_or(0.0));
    }
    if (!ok)
        return std::nullopt;
    return values;
}

std::optional<Vec3> readVec3(const Field& f, const std::string& what, Reporter& r) {
    const auto v = readNumbers(f.value, f.valueMark(), what, {"x", "y", "z"}, "[x, y, z]", r);
    if (!v)
        return std::nullopt;
    return Vec3((*v)[0], (*v)[1], (*v)[2]);
}

std::optional<std::string> readText(const Field& f, const std::string& what, Reporter& r) {
    if (f.value.isNull()) {
        r.error(f.keyMark(), what + " has no value");
        return std::nullopt;
    }
    if (!f.value.isScalar()) {
        r.error(f.valueMark(), what + " must be a single word or name, got " + kindOf(f.value));
        return std::nullopt;
    }
    return f.value.scalar();
}

bool expectMap(const Field& f, const std::string& what, const std::string& contents, Reporter& r) {
    if (f.value.isMap())
        return true;
    r.error(f.valueMark(), what + " must be a map {" + contents + "}, got " + kindOf(f.value));
    return false;
}

std::optional<std::vector<const Field*>> requireFields(const Fields& fields,
                                                       const std::string& owner,
                                                       const YAML::Mark& mark,
                                                       const std::vector<RequiredField>& required,
                                                       Reporter& r) {
    std::vector<const Field*> found;
    bool complete = true;
    for (const RequiredField& field : required) {
        found.push_back(fields.find(field.name));
        if (!found.back()) {
            r.error(mark, owner + " has no " + quote(field.name) + field.hint);
            complete = false;
        }
    }
    if (!complete)
        return std::nullopt;
    return found;
}

}  // namespace flypath
