# What the top-level project and the standalone plugin project (Plugin/) both set up the same
# way: the default build type, C++17 without extensions, and VG_SANITIZE (AddressSanitizer and
# UBSan on the project's own targets only; VTK and ParaView stay uninstrumented, so a sanitized
# plugin is only loadable by an instrumented ParaView). Included right after project().

if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
  set_property(CACHE CMAKE_BUILD_TYPE PROPERTY STRINGS Debug Release RelWithDebInfo MinSizeRel)
endif ()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

option(VG_SANITIZE "Build the project's own code with AddressSanitizer and UBSan" OFF)
if (VG_SANITIZE)
  set(VG_SANITIZER_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_compile_options(${VG_SANITIZER_FLAGS})
  add_link_options(${VG_SANITIZER_FLAGS})
endif ()
