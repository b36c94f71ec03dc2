#pragma once
namespace ff {

// The version `--version` prints and campaign manifests record (CMake's PROJECT_VERSION).
inline constexpr const char* kFormflightVersion = "0.1.0";

}  // namespace ff
