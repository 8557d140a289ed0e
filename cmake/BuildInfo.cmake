# Records the compiler and the exact flags of this build so every report can
# state them (the `build` object of wtcheck-report/1).
string(TOUPPER "${CMAKE_BUILD_TYPE}" _wtcheck_bt)
list(JOIN WTCHECK_FP_FLAGS " " WTCHECK_FP_FLAGS_STR)
get_directory_property(_wtcheck_opts COMPILE_OPTIONS)
list(JOIN _wtcheck_opts " " _wtcheck_opts_str)
set(WTCHECK_BUILD_COMPILER "${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}")
set(WTCHECK_BUILD_FLAGS "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_wtcheck_bt}} ${_wtcheck_opts_str}")
string(STRIP "${WTCHECK_BUILD_FLAGS}" WTCHECK_BUILD_FLAGS)
set(WTCHECK_BUILD_TYPE "${CMAKE_BUILD_TYPE}")
configure_file(${CMAKE_CURRENT_LIST_DIR}/build_info.h.in ${CMAKE_BINARY_DIR}/generated/wtcheck/build_info.h @ONLY)
