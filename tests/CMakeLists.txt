include(GoogleTest)

# The independent exact classifier (Boost.Multiprecision rationals over GMP),
# used only to cross-check the CGAL oracle.
add_library(wtcheck_boost_oracle STATIC boost_oracle.cpp)
target_include_directories(wtcheck_boost_oracle PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(wtcheck_boost_oracle PUBLIC wtcheck::geometry Boost::headers gmp)

function(wtcheck_test name)
  add_executable(${name} ${ARGN})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE wtcheck::campaign wtcheck::scene wtcheck::reports wtcheck_boost_oracle
                        GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    WTCHECK_BIN="$<TARGET_FILE:wtcheck>"
    WTCHECK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(${name} wtcheck)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

wtcheck_test(test_oracle test_oracle.cpp)
wtcheck_test(test_oracle_frames test_oracle_frames.cpp)
# Its lanes test instantiates the band in four-double lanes: see oracle/CMakeLists.txt.
target_compile_options(test_oracle_frames PRIVATE -Wno-psabi)
wtcheck_test(test_patch_lanes test_patch_lanes.cpp)
target_compile_options(test_patch_lanes PRIVATE -Wno-psabi)
wtcheck_test(test_exact_det test_exact_det.cpp)
wtcheck_test(test_premise test_premise.cpp)
wtcheck_test(test_crosscheck test_crosscheck.cpp)
wtcheck_test(test_kernels test_kernels.cpp)
wtcheck_test(test_lane_screens test_lane_screens.cpp)
wtcheck_test(test_single_hit test_single_hit.cpp)
wtcheck_test(test_hit_point test_hit_point.cpp)
wtcheck_test(test_secondary test_secondary.cpp)
target_link_libraries(test_hit_point PRIVATE wtcheck::verify_claims)
wtcheck_test(test_campaign test_campaign.cpp)
wtcheck_test(test_case_io test_case_io.cpp)
wtcheck_test(test_case_rejections test_case_rejections.cpp)
wtcheck_test(test_cli test_cli.cpp)
wtcheck_test(test_corpus test_corpus.cpp)
wtcheck_test(test_generators test_generators.cpp)
wtcheck_test(test_patch_topology test_patch_topology.cpp)
wtcheck_test(test_shrink test_shrink.cpp)
wtcheck_test(test_stability test_stability.cpp)
wtcheck_test(test_bvh test_bvh.cpp)
wtcheck_test(test_scene test_scene.cpp)
wtcheck_test(test_scene_meshes test_scene_meshes.cpp)
wtcheck_test(test_scene_parity test_scene_parity.cpp)
wtcheck_test(test_ray_oracle test_ray_oracle.cpp)
wtcheck_test(test_scene_cli test_scene_cli.cpp)
wtcheck_test(test_scene_cases test_scene_cases.cpp)
wtcheck_test(test_verify_guarantee test_verify_guarantee.cpp)
target_link_libraries(test_verify_guarantee PRIVATE wtcheck::verify_claims)
wtcheck_test(test_filter_claim test_filter_claim.cpp)
target_link_libraries(test_filter_claim PRIVATE wtcheck::verify_claims)
wtcheck_test(test_verify test_verify.cpp)
wtcheck_test(test_bench test_bench.cpp)
target_link_libraries(test_bench PRIVATE wtcheck::adapters)
wtcheck_test(test_exhaustive test_exhaustive.cpp)
target_link_libraries(test_exhaustive PRIVATE wtcheck::verify_exhaustive)

# The Gappa proofs in src/verify/gappa/: each script is proved, too-strong variants are not.
find_program(WTCHECK_GAPPA gappa REQUIRED)
wtcheck_test(test_gappa test_gappa.cpp)
target_compile_definitions(test_gappa PRIVATE WTCHECK_GAPPA="${WTCHECK_GAPPA}")

# The files people read (report.md, report.html, junit.xml) and `wtcheck report`; the HTML
# is rendered in headless Chromium (Debian's chromium, from scripts/setup.sh).
wtcheck_test(test_report_writers test_report_writers.cpp)
wtcheck_test(test_report_cli test_report_cli.cpp)
# The browser binary itself, not Debian's /usr/bin/chromium launcher: the launcher sources
# /etc/chromium.d/* and exits 2 on machines whose image has no such directory.
find_program(WTCHECK_CHROMIUM NAMES chromium PATHS /usr/lib/chromium NO_DEFAULT_PATH)
find_program(WTCHECK_CHROMIUM NAMES chromium REQUIRED)
wtcheck_test(test_report_html test_report_html.cpp)
target_compile_definitions(test_report_html PRIVATE WTCHECK_CHROMIUM="${WTCHECK_CHROMIUM}")

# Users' kernels: the example plugins (examples/) and malformed ones (tests/plugins/).
foreach(kind 1 2 3 4 5)
  add_library(bad_plugin_${kind} MODULE plugins/bad_plugins.c)
  target_include_directories(bad_plugin_${kind} PRIVATE ${PROJECT_SOURCE_DIR}/include)
  target_compile_definitions(bad_plugin_${kind} PRIVATE WTCHECK_BAD_KIND=${kind})
  set_target_properties(bad_plugin_${kind} PROPERTIES PREFIX "")
endforeach()
# Users' ray casters: the example tracers (examples/) and misbehaving ones (tests/plugins/).
set(WTCHECK_TEST_TRACERS)
foreach(kind 1 2 3 4 5 6 7 8)
  add_library(test_tracer_${kind} MODULE plugins/test_tracers.c)
  target_include_directories(test_tracer_${kind} PRIVATE ${PROJECT_SOURCE_DIR}/include)
  target_compile_definitions(test_tracer_${kind} PRIVATE WTCHECK_TRACER_KIND=${kind} WTCHECK_TRACER_KIND_NAME="${kind}")
  target_link_libraries(test_tracer_${kind} PRIVATE m)
  set_target_properties(test_tracer_${kind} PROPERTIES PREFIX "")
  list(APPEND WTCHECK_TEST_TRACERS test_tracer_${kind})
endforeach()
wtcheck_test(test_tracer test_tracer.cpp)
add_dependencies(test_tracer bruteforce_tracer embree_tracer ${WTCHECK_TEST_TRACERS})
target_compile_definitions(test_tracer PRIVATE
  WTCHECK_BRUTEFORCE_TRACER="$<TARGET_FILE:bruteforce_tracer>"
  WTCHECK_EMBREE_TRACER="$<TARGET_FILE:embree_tracer>"
  WTCHECK_TEST_TRACER_DIR="$<TARGET_FILE_DIR:test_tracer_1>")

wtcheck_test(test_peer test_peer.cpp)
add_dependencies(test_peer peer_watertight bruteforce_tracer watertight_plugin)
target_compile_definitions(test_peer PRIVATE
  WTCHECK_PEER="$<TARGET_FILE:peer_watertight>"
  WTCHECK_BRUTEFORCE_TRACER="$<TARGET_FILE:bruteforce_tracer>"
  WTCHECK_WT_PLUGIN="$<TARGET_FILE:watertight_plugin>")

wtcheck_test(test_adapters test_adapters.cpp)
target_link_libraries(test_adapters PRIVATE wtcheck::adapters)
add_dependencies(test_adapters peer_watertight bruteforce_tracer embree_tracer)
target_compile_definitions(test_adapters PRIVATE
  WTCHECK_PEER="$<TARGET_FILE:peer_watertight>"
  WTCHECK_BRUTEFORCE_TRACER="$<TARGET_FILE:bruteforce_tracer>"
  WTCHECK_EMBREE_TRACER="$<TARGET_FILE:embree_tracer>")

wtcheck_test(test_peers_cli test_peers_cli.cpp)
target_link_libraries(test_peers_cli PRIVATE wtcheck::adapters)
add_dependencies(test_peers_cli embree_tracer)
target_compile_definitions(test_peers_cli PRIVATE WTCHECK_EMBREE_TRACER="$<TARGET_FILE:embree_tracer>")

wtcheck_test(test_plugin test_plugin.cpp)
wtcheck_test(test_merge test_merge.cpp)
wtcheck_test(test_resume test_resume.cpp)
# Bad input everywhere (docs/bad_input.md): exit 2, a message naming file and field, nothing written.
wtcheck_test(test_bad_input test_bad_input.cpp bad_input_rows.cpp bad_input_file_rows.cpp)
add_dependencies(test_plugin moller_trumbore_plugin watertight_plugin bad_plugin_1 bad_plugin_2 bad_plugin_3 bad_plugin_4
  bad_plugin_5)
target_compile_definitions(test_plugin PRIVATE
  WTCHECK_MT_PLUGIN="$<TARGET_FILE:moller_trumbore_plugin>"
  WTCHECK_WT_PLUGIN="$<TARGET_FILE:watertight_plugin>"
  WTCHECK_BAD_PLUGIN_DIR="$<TARGET_FILE_DIR:bad_plugin_1>")

# A user's project builds against the installed package (cmake --install, find_package).
# Not in a sanitizer build: the consumer would need the sanitizer runtimes in its own link.
if(NOT WTCHECK_SANITIZE)
add_test(NAME consumer_find_package
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer.cmake)
set_tests_properties(consumer_find_package PROPERTIES TIMEOUT 600)
endif()

# The fuzz targets (tests/fuzz/, docs/fuzzing.md), each replayed over its seed corpus by its
# replay driver (any compiler); their input decoding and data provider. The planted-bug
# check needs a fuzzing engine (WTCHECK_FUZZ=ON, clang): label fuzz_planted, about a minute.
# Inputs that once crashed a target (fuzz/regressions/<target>/) are replayed the same way.
foreach(t ${WTCHECK_FUZZ_TARGETS})
  add_test(NAME fuzz_corpus_${t} COMMAND fuzz_${t}_replay ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus/${t})
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/regressions/${t})
    add_test(NAME fuzz_regressions_${t} COMMAND fuzz_${t}_replay ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/regressions/${t})
  endif()
endforeach()
wtcheck_test(test_fuzz_codec fuzz/test_fuzz_codec.cpp)
target_link_libraries(test_fuzz_codec PRIVATE wtcheck_fuzz_support)
if(WTCHECK_FUZZ)
  add_test(NAME fuzz_planted_bug_found
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/find_planted_bug.sh $<TARGET_FILE:fuzz_differential_planted> 60
            ${CMAKE_CURRENT_BINARY_DIR}/fuzz_planted)
  set_tests_properties(fuzz_planted_bug_found PROPERTIES LABELS fuzz_planted TIMEOUT 300)
endif()

# The flag-variant kernels share no symbol with the pinned build.
add_test(NAME flag_variant_symbols
  COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM}
          "-DOBJECTS=$<JOIN:$<TARGET_OBJECTS:wtcheck_kernels_fma>;$<TARGET_OBJECTS:wtcheck_kernels_fastmath>,$<SEMICOLON>>"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_variant_symbols.cmake)

# The layering of docs/architecture.md, read from the includes of the whole tree; and the
# same check on a copy of the layer list with one planted upward include, which it must name.
add_test(NAME check_layers COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.cmake)
set(_planted ${CMAKE_CURRENT_BINARY_DIR}/layers_planted)
file(MAKE_DIRECTORY ${_planted}/docs ${_planted}/src/geometry ${_planted}/src/cli)
configure_file(${PROJECT_SOURCE_DIR}/docs/architecture.md ${_planted}/docs/architecture.md COPYONLY)
file(WRITE ${_planted}/src/cli/options.h "#pragma once\n#include \"geometry/vec3.h\"\n")
file(WRITE ${_planted}/src/geometry/vec3.h "#pragma once\n")
file(WRITE ${_planted}/src/geometry/planted.h "#pragma once\n#include \"geometry/vec3.h\"\n#include \"cli/options.h\"\n")
add_test(NAME check_layers_finds_a_planted_upward_include
  COMMAND ${CMAKE_COMMAND} -DROOT=${_planted} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.cmake)
set_tests_properties(check_layers_finds_a_planted_upward_include PROPERTIES
  PASS_REGULAR_EXPRESSION "layer violation: src/geometry/planted.h includes cli/ from module geometry: cli is above geometry")
