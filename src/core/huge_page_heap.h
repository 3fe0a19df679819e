#pragma once
/// Backs flypath's heap with transparent huge pages where the kernel leaves that to
/// the program (`madvise` mode, Debian's default). Reading a manifest of a million
/// frames touches about 400 MB of fresh heap in small allocations; in 4 KiB pages
/// that is 100,000 page faults, and on the virtual machines flypath was measured on a
/// fault costs microseconds: a 6-frame re-render into a 1,000,000-frame OUTDIR took
/// 2.3-2.6 s with 4 KiB pages and 1.5-1.8 s with huge pages, its status 3.6 and
/// 2.7-3.0 s (bench/manifest_scale.sh's OUTDIR, docs/benchmarks.md).
///
/// glibc's malloc madvises its heap for huge pages only when its tunable
/// `glibc.malloc.hugetlb=1` is set, and it reads tunables once, as a program starts.
/// So a command that reads manifests restarts itself once, at the top of main, with
/// the tunable added to GLIBC_TUNABLES, and the restarted process puts the variable
/// back as it was: the programs flypath runs (povray, blender) see the environment
/// flypath was given.

#include <optional>
#include <string>
#include <string_view>

namespace flypath {

/// The commands worth the restart (it costs about 4 ms: a `status` of a missing OUTDIR
/// took 13 ms against 9 ms without it, 50 runs each): those that read an OUTDIR's
/// manifest.
bool readsManifests(std::string_view command);

/// The GLIBC_TUNABLES a restart sets, given the current value (null: unset) and the
/// text of /sys/kernel/mm/transparent_hugepage/enabled (e.g. "always [madvise]
/// never"): nothing when the kernel's mode is not `madvise` (`always` needs no
/// advice, `never` takes none) or `current` already sets glibc.malloc.hugetlb (the
/// user's choice stands).
std::optional<std::string> hugePageTunables(const char* current, std::string_view thpMode);

/// At the top of main: for a command that readsManifests(argv[1]), restarts this
/// program (/proc/self/exe, same arguments) with hugePageTunables set, when there are
/// any; in the restarted process, restores GLIBC_TUNABLES as it was and returns.
/// Returns too when the restart is not needed or fails (then nothing changed).
void restartWithHugePageHeap(int argc, char** argv);

}  // namespace flypath
