#pragma once
/// The content hash the render manifest records per frame.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace flypath {

/// FNV-1a, 64 bits (offset basis 0xcbf29ce484222325, prime 0x100000001b3).
/// Not cryptographic: it detects edits, it does not resist forgery, which is
/// all a render cache needs. `addField` length-prefixes its input so that
/// ("ab", "c") and ("a", "bc") hash differently.
class ContentHash {
  public:
    void addBytes(std::string_view bytes);
    void addField(std::string_view field);
    /// addField of `file`'s whole content, read in pieces (core/input_file.h: a
    /// regular file, every read checked): a scene's 6 GB cache costs no memory.
    /// Throws Error(IoError) "'FILE' REASON" when it cannot be read whole.
    void addFileField(const std::filesystem::path& file);
    std::uint64_t value() const { return state_; }
    /// 16 lower-case hex digits.
    std::string hex() const;

  private:
    std::uint64_t state_ = 0xcbf29ce484222325ull;
};

/// ContentHash::addBytes of a whole file, read in pieces (a renderer's executable is
/// 90 MB), as hex; nullopt when it cannot be read whole (core/input_file.h).
std::optional<std::string> fileContentHash(const std::filesystem::path& file);

}  // namespace flypath
