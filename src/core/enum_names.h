#pragma once
/// The names of an enum's values, written once: a table of {value, name} that
/// converts both ways and lists the names for messages and --help.

#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace flypath {

template <class Value>
struct EnumName {
    Value value;
    std::string_view name;
};

/// A table of {value, name}, in the order messages list them.
template <class Value>
class EnumNames {
  public:
    EnumNames(std::initializer_list<EnumName<Value>> entries) : entries_(entries) {}

    /// The name of `value`; empty when the table does not hold it.
    std::string_view nameOf(const Value& value) const {
        for (const EnumName<Value>& e : entries_) {
            if (e.value == value)
                return e.name;
        }
        return {};
    }

    /// The value named `name` (exact spelling), if any.
    std::optional<Value> parse(std::string_view name) const {
        for (const EnumName<Value>& e : entries_) {
            if (e.name == name)
                return e.value;
        }
        return std::nullopt;
    }

    /// Every name, in table order.
    std::vector<std::string> names() const {
        std::vector<std::string> names;
        for (const EnumName<Value>& e : entries_)
            names.emplace_back(e.name);
        return names;
    }

    /// Every value, in table order.
    std::vector<Value> values() const {
        std::vector<Value> values;
        for (const EnumName<Value>& e : entries_)
            values.push_back(e.value);
        return values;
    }

    const std::vector<EnumName<Value>>& entries() const { return entries_; }

  private:
    std::vector<EnumName<Value>> entries_;
};

}  // namespace flypath
