#include "render/content_hash.h"

#include <cstdio>
#include <fstream>
#include <vector>

namespace flypath {

void ContentHash::addBytes(std::string_view bytes) {
    for (const char c : bytes) {
        state_ ^= static_cast<unsigned char>(c);
        state_ *= 0x100000001b3ull;
    }
}

void ContentHash::addField(std::string_view field) {
    addBytes(std::to_string(field.size()));
    addBytes(":");
    addBytes(field);
}

std::string ContentHash::hex() const {
    char buffer[17];
    std::snprintf(buffer, sizeof buffer, "%016llx", static_cast<unsigned long long>(state_));
    return buffer;
}

std::optional<std::string> fileContentHash(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in)
        return std::nullopt;
    ContentHash hash;
    std::vector<char> buffer(1 << 20);
    while (in) {
        in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
        hash.addBytes(std::string_view(buffer.data(), static_cast<std::size_t>(in.gcount())));
    }
    if (in.bad())
        return std::nullopt;
    return hash.hex();
}

}  // namespace flypath
