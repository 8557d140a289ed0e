# Fuzz targets (docs/fuzzing.md): each is one LLVMFuzzerTestOneInput in fuzz_<name>.cpp.
# Every build makes fuzz_<name>_replay (replay_main.cpp: feeds files and folders to the
# target; tests/CMakeLists.txt runs it on the seed corpus corpus/<name>/). WTCHECK_FUZZ=ON
# also links each target to the fuzzing engine as fuzz_<name> (libFuzzer, AFL++'s driver,
# or $LIB_FUZZING_ENGINE on OSS-Fuzz), and builds fuzz_differential_planted, the
# differential target against a kernel with a planted bug (planted_bug_kernel.h).
set(WTCHECK_FUZZ_TARGETS differential case_file scene_file report_file mesh_file)
set(WTCHECK_FUZZ_TARGETS ${WTCHECK_FUZZ_TARGETS} PARENT_SCOPE)

# LLVM's FuzzedDataProvider: clang has it; for other compilers it is used by absolute path
# when a clang resource directory has it (never on the include path: clang's own headers
# would shadow the compiler's), else byte_provider.h stands in with the same decoding.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang" AND NOT DEFINED WTCHECK_FDP_HEADER)
  file(GLOB _fdp_candidates /usr/lib/llvm-*/lib/clang/*/include/fuzzer/FuzzedDataProvider.h)
  list(SORT _fdp_candidates)
  set(_fdp "")
  if(_fdp_candidates)
    list(GET _fdp_candidates -1 _fdp)
  endif()
  set(WTCHECK_FDP_HEADER "${_fdp}" CACHE FILEPATH "LLVM's FuzzedDataProvider.h for non-clang builds (empty: our own)")
endif()

add_library(wtcheck_fuzz_support STATIC case_decoder.cpp case_encoder.cpp fuzz_contract.cpp fuzz_finding.cpp)
target_include_directories(wtcheck_fuzz_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR})
target_link_libraries(wtcheck_fuzz_support PUBLIC wtcheck::io)
if(WTCHECK_FDP_HEADER)
  target_compile_definitions(wtcheck_fuzz_support PUBLIC WTCHECK_FDP_HEADER="${WTCHECK_FDP_HEADER}")
endif()

set(_fuzz_sources_differential fuzz_differential.cpp fuzz_kernels.cpp)
set(_fuzz_libs_differential wtcheck::campaign wtcheck::judge)
set(_fuzz_libs_case_file wtcheck::io)
set(_fuzz_libs_scene_file wtcheck::scene)
set(_fuzz_libs_report_file wtcheck::reports wtcheck::io)
set(_fuzz_libs_mesh_file wtcheck::mesh_files)

function(wtcheck_fuzz_executable exe name)
  set(sources ${_fuzz_sources_${name}})
  if(NOT sources)
    set(sources fuzz_${name}.cpp)
  endif()
  add_executable(${exe} ${sources} ${ARGN})
  target_link_libraries(${exe} PRIVATE wtcheck_fuzz_support ${_fuzz_libs_${name}})
endfunction()

foreach(name ${WTCHECK_FUZZ_TARGETS})
  wtcheck_fuzz_executable(fuzz_${name}_replay ${name} replay_main.cpp)
  if(WTCHECK_FUZZ)
    wtcheck_fuzz_executable(fuzz_${name} ${name})
    separate_arguments(_engine NATIVE_COMMAND "${WTCHECK_FUZZ_ENGINE}")
    target_link_options(fuzz_${name} PRIVATE ${_engine})
  endif()
endforeach()

if(WTCHECK_FUZZ)
  wtcheck_fuzz_executable(fuzz_differential_planted differential)
  target_compile_definitions(fuzz_differential_planted PRIVATE WTCHECK_FUZZ_PLANTED_BUG)
  target_link_options(fuzz_differential_planted PRIVATE ${_engine})
endif()

# Writes the differential target's seeds (generator cases and the regression corpus,
# encoded by case_encoder.cpp) into a folder: fuzz_make_seeds tests/fuzz/corpus/differential
add_executable(fuzz_make_seeds EXCLUDE_FROM_ALL make_seeds.cpp)
target_link_libraries(fuzz_make_seeds PRIVATE wtcheck_fuzz_support wtcheck::generators)
target_compile_definitions(fuzz_make_seeds PRIVATE WTCHECK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
