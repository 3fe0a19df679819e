#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>

#include <nlohmann/json.hpp>

#include "render/manifest_entries_pvt.h"

namespace flypath::manifest_entries {

namespace {

using Json = nlohmann::ordered_json;

constexpr std::string_view kEntryOpen = "\n    \"";
constexpr std::string_view kHashField = "\": {\n      \"hash\": ";
constexpr std::string_view kCpuField = ",\n      \"cpu_seconds\": ";
constexpr std::string_view kStatField = ",\n      \"stat\": \"";
constexpr std::string_view kEntryClose = "\n    }";
constexpr std::string_view kFramesEnd = "\n  }\n}\n";
/// Below this many milliseconds (100,000 s) seconds are written by appendMillis;
/// tests/manifest_test.cpp compares it with nlohmann's dump over that range.
constexpr long long kFastMillis = 100'000'000;

bool isHexDigit(char c) {
    return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f');
}

bool isDigit(char c) {
    return c >= '0' && c <= '9';
}

/// `millis` / 1000 as nlohmann's dump writes that double: the shortest decimal that
/// reads back, in fixed notation, and at least one digit after the point ("0.0",
/// "0.05", "12.345"). With at most 11 digits the decimal itself is the shortest.
void appendMillis(std::string& text, long long millis) {
    char digits[24];
    const auto end = std::to_chars(digits, digits + sizeof digits, millis / 1000).ptr;
    text.append(digits, end);
    text += '.';
    long long fraction = millis % 1000;
    if (fraction == 0) {
        text += '0';
        return;
    }
    char three[3] = {char('0' + fraction / 100), char('0' + fraction / 10 % 10),
                     char('0' + fraction % 10)};
    std::size_t length = 3;
    while (three[length - 1] == '0')
        --length;
    text.append(three, length);
}

void appendSeconds(std::string& text, double cpuSeconds) {
    // Milliseconds are plenty, and keep the file short.
    const double rounded = std::round(cpuSeconds * 1e3) / 1e3;
    if (rounded >= 0.0 && rounded < static_cast<double>(kFastMillis) / 1e3) {
        const long long millis = std::llround(rounded * 1e3);
        if (static_cast<double>(millis) / 1e3 == rounded) {
            appendMillis(text, millis);
            return;
        }
    }
    text += Json(rounded).dump();
}

/// Reads one piece of the layout at `at`, moving past it.
class Cursor {
  public:
    explicit Cursor(std::string_view text, std::size_t at) : text_(text), at_(at) {}

    bool literal(std::string_view piece) {
        if (text_.compare(at_, piece.size(), piece) != 0)
            return false;
        at_ += piece.size();
        return true;
    }
    /// A frame number as std::to_string writes it: no sign, no leading zero.
    std::optional<int> frame() {
        const std::size_t start = at_;
        while (at_ < text_.size() && isDigit(text_[at_]))
            ++at_;
        if (at_ == start || (text_[start] == '0' && at_ - start > 1))
            return std::nullopt;
        int value = 0;
        const auto [end, ec] = std::from_chars(text_.data() + start, text_.data() + at_, value);
        if (ec != std::errc() || end != text_.data() + at_)
            return std::nullopt;
        return value;
    }
    /// `"` 16 lowercase hex digits `"`.
    std::optional<std::string> hash() {
        constexpr std::size_t kLength = 16;
        if (text_.size() - at_ < kLength + 2 || text_[at_] != '"' ||
            text_[at_ + kLength + 1] != '"')
            return std::nullopt;
        for (std::size_t i = 1; i <= kLength; ++i) {
            if (!isHexDigit(text_[at_ + i]))
                return std::nullopt;
        }
        std::string hash(text_.substr(at_ + 1, kLength));
        at_ += kLength + 2;
        return hash;
    }
    /// A JSON number without sign or exponent and with at most 15 digits, which
    /// from_chars and nlohmann's reading (strtod, or an integer made double) agree on.
    std::optional<double> seconds() {
        const std::size_t start = at_;
        std::size_t digits = 0;
        while (at_ < text_.size() && isDigit(text_[at_]))
            ++at_, ++digits;
        if (digits == 0 || (text_[start] == '0' && digits > 1))
            return std::nullopt;
        if (at_ < text_.size() && text_[at_] == '.') {
            const std::size_t point = ++at_;
            while (at_ < text_.size() && isDigit(text_[at_]))
                ++at_, ++digits;
            if (at_ == point)
                return std::nullopt;
        }
        if (digits > 15)
            return std::nullopt;
        double value = 0.0;
        const auto [end, ec] = std::from_chars(text_.data() + start, text_.data() + at_, value);
        if (ec != std::errc() || end != text_.data() + at_)
            return std::nullopt;
        return value;
    }
    /// The rest of a `"stat": "` field: a stamp as appendFileStampText writes it, and
    /// its closing quote.
    std::optional<FileStamp> stamp() {
        const std::size_t close = text_.find('"', at_);
        if (close == std::string_view::npos)
            return std::nullopt;
        std::optional<FileStamp> stamp = parseFileStamp(text_.substr(at_, close - at_));
        if (stamp)
            at_ = close + 1;
        return stamp;
    }
    bool atEnd() const { return at_ == text_.size(); }

  private:
    std::string_view text_;
    std::size_t at_;
};

/// ContentHash::hex(): 16 lowercase hex digits.
bool isContentHash(const std::string& text) {
    return text.size() == 16 && text.find_first_not_of("0123456789abcdef") == std::string::npos;
}

/// A short quotation of a JSON value for a message.
std::string quoted(const nlohmann::json& value) {
    const std::string text =
        value.is_string() ? value.get<std::string>()
                          : value.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
    return "'" + text.substr(0, 40) + "'";
}

}  // namespace

std::optional<ManifestEntry> readEntry(const nlohmann::json& value, std::string& problem) {
    if (!value.is_object()) {
        problem = "not an object";
        return std::nullopt;
    }
    const auto hash = value.find("hash");
    if (hash == value.end() || !hash->is_string()) {
        problem = "no hash";
        return std::nullopt;
    }
    if (!isContentHash(hash->get<std::string>())) {
        problem = "hash " + quoted(*hash) + " is not 16 hex digits";
        return std::nullopt;
    }
    ManifestEntry entry;
    entry.hash = hash->get<std::string>();
    if (const auto cpu = value.find("cpu_seconds"); cpu != value.end()) {
        const double seconds = cpu->is_number() ? cpu->get<double>() : -1.0;
        if (!std::isfinite(seconds) || seconds < 0.0) {
            problem = "cpu_seconds is not a number >= 0";
            return std::nullopt;
        }
        entry.cpuSeconds = seconds;
    }
    // A stamp that does not read only costs the frame a full check: the entry stays.
    if (const auto stat = value.find("stat"); stat != value.end() && stat->is_string())
        entry.stamp = parseFileStamp(stat->get<std::string>());
    return entry;
}

void appendEntries(std::string& text, const std::map<int, ManifestEntry>& frames) {
    text.reserve(text.size() + frames.size() * 160);  // an entry with a stamp: about 135
    bool first = true;
    char number[16];
    for (const auto& [frame, entry] : frames) {
        if (!first)
            text += ',';
        first = false;
        text += kEntryOpen;
        text.append(number, std::to_chars(number, number + sizeof number, frame).ptr);
        text += kHashField;
        const bool plain = entry.hash.size() == 16 &&
                           std::all_of(entry.hash.begin(), entry.hash.end(), isHexDigit);
        if (plain) {
            text += '"';
            text += entry.hash;
            text += '"';
        } else {
            text += Json(jsonText(entry.hash))
                        .dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
        }
        text += kCpuField;
        appendSeconds(text, entry.cpuSeconds);
        if (entry.stamp) {
            text += kStatField;
            appendFileStampText(text, *entry.stamp);
            text += '"';
        }
        text += kEntryClose;
    }
}

void appendJournalLines(std::string& text, const std::map<int, ManifestEntry>& frames) {
    char number[16];
    for (const auto& [frame, entry] : frames) {
        text += "{\"frame\": ";
        text.append(number, std::to_chars(number, number + sizeof number, frame).ptr);
        text += ", \"hash\": ";
        text += Json(jsonText(entry.hash)).dump(-1, ' ', false, Json::error_handler_t::replace);
        text += ", \"cpu_seconds\": ";
        appendSeconds(text, entry.cpuSeconds);
        if (entry.stamp) {
            text += ", \"stat\": \"";
            appendFileStampText(text, *entry.stamp);
            text += '"';
        }
        text += "}\n";
    }
}

std::optional<std::string> headAsWritten(std::string_view text, std::size_t* entriesAt) {
    const std::size_t open = text.find(kFramesOpen);
    // One "frames" in the head: the one nlohmann would see.
    if (open == std::string_view::npos || text.find("\"frames\"") != open + 3)
        return std::nullopt;
    const std::size_t entries = open + kFramesOpen.size();
    if (entriesAt)
        *entriesAt = entries;
    std::string head;
    head.reserve(entries + 3);
    head.append(text.substr(0, entries));
    return head += "}\n}";
}

std::optional<SplitText> splitAsWritten(const std::string& text) {
    std::size_t entriesAt = 0;
    std::optional<std::string> head = headAsWritten(text, &entriesAt);
    if (!head)
        return std::nullopt;
    Cursor cursor(text, entriesAt);
    SplitText split;
    do {
        if (!cursor.literal(kEntryOpen))
            return std::nullopt;
        const std::optional<int> frame = cursor.frame();
        if (!frame || !cursor.literal(kHashField))
            return std::nullopt;
        std::optional<std::string> hash = cursor.hash();
        if (!hash || !cursor.literal(kCpuField))
            return std::nullopt;
        const std::optional<double> seconds = cursor.seconds();
        if (!seconds)
            return std::nullopt;
        std::optional<FileStamp> stamp;
        if (cursor.literal(kStatField) && !(stamp = cursor.stamp()))
            return std::nullopt;
        if (!cursor.literal(kEntryClose))
            return std::nullopt;
        // A frame named twice: the later entry wins, as in nlohmann's DOM.
        split.frames.insert_or_assign(split.frames.end(), *frame,
                                      ManifestEntry{std::move(*hash), *seconds, stamp});
    } while (cursor.literal(","));
    if (!cursor.literal(kFramesEnd) || !cursor.atEnd())
        return std::nullopt;
    split.head = std::move(*head);
    return split;
}

}  // namespace flypath::manifest_entries
