#include "render/content_hash.h"

#include <charconv>

#include "core/error.h"
#include "core/input_file.h"

namespace flypath {

void ContentHash::addBytes(std::string_view bytes) {
    for (const char c : bytes) {
        state_ ^= static_cast<unsigned char>(c);
        state_ *= 0x100000001b3ull;
    }
}

void ContentHash::addField(std::string_view field) {
    char digits[24];  // the length's digits, as std::to_string writes them, in no string
    const char* end = std::to_chars(digits, digits + sizeof digits, field.size()).ptr;
    addBytes(std::string_view(digits, static_cast<std::size_t>(end - digits)));
    addBytes(":");
    addBytes(field);
}

std::string ContentHash::hex() const {
    // printf's %016llx, without printf: status writes a million of these.
    constexpr const char* kDigits = "0123456789abcdef";
    std::string text(16, '0');
    std::uint64_t state = state_;
    for (std::size_t i = text.size(); i-- > 0; state >>= 4)
        text[i] = kDigits[state & 0xf];
    return text;
}

void ContentHash::addFileField(const std::filesystem::path& file) {
    FileProblem problem;
    const bool read = readRegularFileInPieces(
        file,
        [this](std::uintmax_t size) {
            addBytes(std::to_string(size));
            addBytes(":");
        },
        [this](std::string_view piece) { addBytes(piece); }, problem);
    if (!read)
        throw Error(ExitCode::IoError, "'" + file.string() + "' " + problem.reason);
}

std::optional<std::string> fileContentHash(const std::filesystem::path& file) {
    ContentHash hash;
    FileProblem problem;
    if (!readRegularFileInPieces(
            file, nullptr, [&hash](std::string_view piece) { hash.addBytes(piece); }, problem))
        return std::nullopt;
    return hash.hex();
}

}  // namespace flypath
