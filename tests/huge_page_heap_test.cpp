#include <optional>
#include <string>

#include <catch2/catch.hpp>

#include "core/huge_page_heap.h"

using namespace flypath;

TEST_CASE("the heap is advised for huge pages only where the kernel leaves it to the program",
          "[core]") {
    const std::string madvise = "always [madvise] never\n";
    CHECK(hugePageTunables(nullptr, madvise) ==
          std::optional<std::string>("glibc.malloc.hugetlb=1"));
    CHECK(hugePageTunables("", madvise) == std::optional<std::string>("glibc.malloc.hugetlb=1"));
    CHECK(hugePageTunables("glibc.malloc.arena_max=2", madvise) ==
          std::optional<std::string>("glibc.malloc.arena_max=2:glibc.malloc.hugetlb=1"));
    // The user's own choice stands, whatever it is.
    CHECK_FALSE(hugePageTunables("glibc.malloc.hugetlb=0", madvise));
    // `always` needs no advice, `never` takes none, and no file says nothing.
    CHECK_FALSE(hugePageTunables(nullptr, "[always] madvise never\n"));
    CHECK_FALSE(hugePageTunables(nullptr, "always madvise [never]\n"));
    CHECK_FALSE(hugePageTunables(nullptr, ""));

    CHECK(readsManifests("render"));
    CHECK(readsManifests("status"));
    CHECK(readsManifests("compare"));
    CHECK_FALSE(readsManifests("sample"));
    CHECK_FALSE(readsManifests("--version"));
}
