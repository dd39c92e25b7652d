#pragma once
// The ABI version changes whenever a type, a virtual table or a struct that crosses the plugin boundary changes.
#define CELLMAP_VERSION "0.1.0"
#define CELLMAP_ABI_VERSION 7u  // 2: ScanSet keeps one cloud with a range per scan; 3: editor roles in NodeSpec;
                                // 4: live runs (NodeSpec::liveness, FrameNode, Context::emit);
                                // 5: NodeSpec::live_origin (a recording replayed live);
                                // 6: the robot's foot (RobotLink::on_base, RobotModel::foot);
                                // 7: RobotLink::surface and RobotLink::moved_by

#define CELLMAP_STR2_(x) #x
#define CELLMAP_STR_(x) CELLMAP_STR2_(x)

#if defined(__clang__)
#define CELLMAP_COMPILER_ "clang " __clang_version__
#elif defined(__GNUC__)
#define CELLMAP_COMPILER_ "gcc " __VERSION__
#else
#define CELLMAP_COMPILER_ "unknown-compiler"
#endif

#if defined(_GLIBCXX_RELEASE)
#define CELLMAP_STDLIB_ "libstdc++ " CELLMAP_STR_(_GLIBCXX_RELEASE) "." CELLMAP_STR_(__GLIBCXX__)
#elif defined(_LIBCPP_VERSION)
#define CELLMAP_STDLIB_ "libc++ " CELLMAP_STR_(_LIBCPP_VERSION)
#else
#define CELLMAP_STDLIB_ "unknown-stdlib"
#endif

#if defined(NDEBUG)
#define CELLMAP_BUILD_KIND_ "release"
#else
#define CELLMAP_BUILD_KIND_ "debug"
#endif

// Evaluated where it is expanded: in a plugin it describes the plugin's build, in the engine the runner's.
#define CELLMAP_BUILD_FINGERPRINT \
  CELLMAP_COMPILER_ "; " CELLMAP_STDLIB_ "; cellmap " CELLMAP_VERSION "; " CELLMAP_BUILD_KIND_
