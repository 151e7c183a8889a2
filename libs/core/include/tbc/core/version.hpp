// Version and provenance written into every output file.
#pragma once
#include <string>

namespace tbc {
/// Project version, e.g. "0.1.0".
const char* version();
/// Compiler and build type, e.g. "GNU 12.2.0 Release".
const char* build_info();
}  // namespace tbc
