# The DART comparator of cmake/benchmark_inverse_dynamics.sh: built only where DART 6 and its
# URDF loader are installed (libdart-dev, libdart-utils-urdf-dev); CI has neither.
find_package(DART 6 CONFIG COMPONENTS utils-urdf QUIET)
if(DART_FOUND AND TARGET dart-utils-urdf)
  add_executable(dart_inverse_dynamics dart_inverse_dynamics.cpp MotionText.cpp)
  target_link_libraries(dart_inverse_dynamics PRIVATE dart dart-utils-urdf)
  emusim_set_warnings(dart_inverse_dynamics)
else()
  message(STATUS "DART 6 with utils-urdf not found: dart_inverse_dynamics (benchmark comparator) not built")
endif()
