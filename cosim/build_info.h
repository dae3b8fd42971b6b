#pragma once
/// @file
/// What build this is, fixed when it was built (the source is generated at every build by
/// cmake/build_info.cmake, and rewritten only when a value changed).

namespace aerocosim::build_info {

extern const char* const kVersion;    ///< the project's version, e.g. "0.1.0"
extern const char* const kRevision;   ///< git revision (12 hex digits), "unknown" outside a git tree
extern const bool kDirty;             ///< tracked files differed from that revision
extern const char* const kBuildType;  ///< CMAKE_BUILD_TYPE, e.g. "Release"
extern const char* const kBuildDate;  ///< UTC day of the build, YYYY-MM-DD

}  // namespace aerocosim::build_info
