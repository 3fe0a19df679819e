#pragma once
/// Finding and running Blender (`import`, and Blender renders).

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "core/child_process.h"

namespace flypath::blender {

inline constexpr const char* kBlenderInstallHint = "apt-get install blender";

/// Where `program` is (a path, or a name on PATH); throws Error(ToolMissing), exit 4, with
/// the install command when it is not there.
std::filesystem::path findBlender(const std::string& program);

/// The first line of `BLENDER --version` that names Blender ("Blender 3.4.1"), or "Blender
/// version unknown" when it prints none or cannot run. Its output goes to `scratch`, removed
/// afterwards. Costs 1.3-2.4 s (Blender loads all its libraries even for --version).
std::string blenderVersionLine(const std::filesystem::path& blender,
                               const std::filesystem::path& scratch);

/// `BLENDER -b --factory-startup -Y ARGS...`: how flypath always starts Blender (no user
/// preferences, no Python embedded in a .blend).
std::vector<std::string> blenderCommand(const std::filesystem::path& blender,
                                        const std::vector<std::string>& args);

/// Runs `BLENDER -b --factory-startup -Y ARGS...` (no user preferences, no Python embedded in
/// a .blend) to the end, stdout and stderr into `log`. Blender prints EGL errors on stderr when
/// headless and then works: only the exit status counts.
/// `interrupted`, when given, is asked every 100 ms: once it says yes, Blender is stopped
/// (SIGTERM, then SIGKILL after 2 s) and Error(Interrupted) thrown.
ExitStatus runBlender(const std::filesystem::path& blender, const std::vector<std::string>& args,
                      const std::filesystem::path& log,
                      const std::function<bool()>& interrupted = {});

}  // namespace flypath::blender
