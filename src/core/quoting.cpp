#include "core/quoting.h"

#include <utility>

#include "core/error.h"

namespace flypath {

std::string shellQuote(const std::string& word) {
    const bool plain = !word.empty() && word.find_first_not_of(
                                            "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                            "0123456789+-_./=:,") == std::string::npos;
    if (plain)
        return word;
    std::string quoted = "'";
    for (const char c : word) {
        if (c == '\'') {
            quoted += "'\\''";
        } else {
            quoted += c;
        }
    }
    return quoted + "'";
}

namespace {

const char* kHex = "0123456789abcdef";

// The code point of the UTF-8 sequence at text[i] and its length, or length 0 when the
// bytes there are not one (as Python's decoder judges: no overlong forms, no surrogates,
// nothing above U+10FFFF).
std::pair<char32_t, std::size_t> utf8At(const std::string& text, std::size_t i) {
    const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
    const unsigned char b0 = byte(i);
    std::size_t length = 0;
    char32_t code = 0;
    unsigned char low = 0x80, high = 0xbf;  // the second byte's range
    if (b0 >= 0xc2 && b0 <= 0xdf) {
        length = 2;
        code = b0 & 0x1f;
    } else if (b0 >= 0xe0 && b0 <= 0xef) {
        length = 3;
        code = b0 & 0x0f;
        low = b0 == 0xe0 ? 0xa0 : 0x80;
        high = b0 == 0xed ? 0x9f : 0xbf;
    } else if (b0 >= 0xf0 && b0 <= 0xf4) {
        length = 4;
        code = b0 & 0x07;
        low = b0 == 0xf0 ? 0x90 : 0x80;
        high = b0 == 0xf4 ? 0x8f : 0xbf;
    } else {
        return {0, 0};
    }
    if (i + length > text.size())
        return {0, 0};
    for (std::size_t k = 1; k < length; ++k) {
        const unsigned char b = byte(i + k);
        if (b < (k == 1 ? low : 0x80) || b > (k == 1 ? high : 0xbf))
            return {0, 0};
        code = (code << 6) | (b & 0x3f);
    }
    return {code, length};
}

std::string hexEscape(char prefix, char32_t value, int digits) {
    std::string out = "\\";
    out += prefix;
    for (int shift = 4 * (digits - 1); shift >= 0; shift -= 4)
        out += kHex[(value >> shift) & 0xf];
    return out;
}

}  // namespace

std::string pythonString(const std::string& bytes) {
    std::string out = "\"";
    for (std::size_t i = 0; i < bytes.size();) {
        const unsigned char c = static_cast<unsigned char>(bytes[i]);
        if (c >= 0x20 && c < 0x7f) {
            if (c == '\\' || c == '"')
                out += '\\';
            out += static_cast<char>(c);
            ++i;
            continue;
        }
        if (c < 0x80) {  // control characters and DEL
            out += hexEscape('x', c, 2);
            ++i;
            continue;
        }
        const auto [code, length] = utf8At(bytes, i);
        if (length == 0) {  // os.fsdecode's surrogateescape: byte b is U+DC00 + b
            out += hexEscape('u', 0xdc00 + c, 4);
            ++i;
        } else {
            out += code > 0xffff ? hexEscape('U', code, 8) : hexEscape('u', code, 4);
            i += length;
        }
    }
    return out + "\"";
}

std::string htmlEscaped(const std::string& text) {
    const char* replacement = "\xef\xbf\xbd";  // U+FFFD
    std::string out;
    for (std::size_t i = 0; i < text.size();) {
        const char c = text[i];
        const auto u = static_cast<unsigned char>(c);
        if (u >= 0x80) {
            const std::size_t length = utf8At(text, i).second;
            if (length == 0) {
                out += replacement;
                ++i;
            } else {
                out.append(text, i, length);
                i += length;
            }
            continue;
        }
        ++i;
        switch (c) {
            case '&':
                out += "&amp;";
                break;
            case '<':
                out += "&lt;";
                break;
            case '>':
                out += "&gt;";
                break;
            case '"':
                out += "&quot;";
                break;
            default:
                if ((u < 0x20 && c != '\t' && c != '\n') || u == 0x7f)
                    out += replacement;
                else
                    out += c;
        }
    }
    return out;
}

bool isUtf8(const std::string& bytes) {
    for (std::size_t i = 0; i < bytes.size();) {
        if (static_cast<unsigned char>(bytes[i]) < 0x80) {
            ++i;
            continue;
        }
        const std::size_t length = utf8At(bytes, i).second;
        if (length == 0)
            return false;
        i += length;
    }
    return true;
}

std::string commentName(const std::string& name) {
    for (const char c : name) {
        const auto u = static_cast<unsigned char>(c);
        if (u < 0x20 || u >= 0x7f)
            return pythonString(name);
    }
    return name;
}

std::string ffmpegConcatQuoted(const std::string& name) {
    if (name.find_first_of("\n\r") != std::string::npos) {
        throw Error(ExitCode::BadInput, "ffmpeg's concat list cannot name the file " +
                                            pythonString(name) + ": it holds a line break");
    }
    std::string quoted = "'";
    for (const char c : name)
        quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return quoted + "'";
}

}  // namespace flypath
