#include "render/content_hash.h"

#include <cstdio>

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

}  // namespace flypath
