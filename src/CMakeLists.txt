# Shared geometry types (header-only): everything else depends on these.
add_library(wtcheck_geometry INTERFACE)
add_library(wtcheck::geometry ALIAS wtcheck_geometry)
target_include_directories(wtcheck_geometry INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_features(wtcheck_geometry INTERFACE cxx_std_20)

# The compiler-flag matrix: the built-in kernels compiled again, in their own translation
# units, with the flags the paper's argument does not allow (kernels/flag_variant.cpp).
# Each object library replaces the directory's pinned options instead of adding to them:
# GCC applies -fno-fast-math after -Ofast whatever their order, which would undo it.
set(WTCHECK_FMA_FLAGS -O3 -march=native -ffp-contract=fast)
set(WTCHECK_FASTMATH_FLAGS -Ofast -march=native)
foreach(variant fma fastmath)
  string(TOUPPER ${variant} _v)
  add_library(wtcheck_kernels_${variant} OBJECT kernels/flag_variant.cpp)
  set_target_properties(wtcheck_kernels_${variant} PROPERTIES COMPILE_OPTIONS "-Wall;-Wextra;${WTCHECK_${_v}_FLAGS};${WTCHECK_SANITIZE_FLAGS}"
    POSITION_INDEPENDENT_CODE ON)
  if(WTCHECK_WERROR)
    target_compile_options(wtcheck_kernels_${variant} PRIVATE -Werror)
  endif()
  target_compile_definitions(wtcheck_kernels_${variant} PRIVATE WTCHECK_VARIANT_TAG=${variant})
  target_include_directories(wtcheck_kernels_${variant} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  list(JOIN WTCHECK_${_v}_FLAGS " " WTCHECK_${_v}_FLAGS_STR)
endforeach()

# Reference kernels and their registry (built-ins, flag variants, plugins).
add_library(wtcheck_kernels STATIC kernels/registry.cpp kernels/hit_point.cpp kernels/plugin_kernel.cpp kernels/command_kernel.cpp
  $<TARGET_OBJECTS:wtcheck_kernels_fma> $<TARGET_OBJECTS:wtcheck_kernels_fastmath>)
add_library(wtcheck::kernels ALIAS wtcheck_kernels)
target_link_libraries(wtcheck_kernels PUBLIC wtcheck::geometry PRIVATE wtcheck_io)
target_include_directories(wtcheck_kernels PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
target_compile_definitions(wtcheck_kernels PRIVATE WTCHECK_FMA_FLAGS="${WTCHECK_FMA_FLAGS_STR}"
  WTCHECK_FASTMATH_FLAGS="${WTCHECK_FASTMATH_FLAGS_STR}")

# The BVH and its traversals (kernels are called through their prepared-ray interface).
add_library(wtcheck_bvh STATIC bvh/bvh_build.cpp bvh/traversal.cpp)
add_library(wtcheck::bvh ALIAS wtcheck_bvh)
target_link_libraries(wtcheck_bvh PUBLIC wtcheck::geometry wtcheck::kernels)

# Mesh files (OBJ, OFF, PLY) read with CGAL's readers and checked (closed, oriented).
add_library(wtcheck_mesh_files STATIC mesh_files/mesh_files.cpp mesh_files/mesh_file_checks.cpp mesh_files/mesh_file_checks_off.cpp)
add_library(wtcheck::mesh_files ALIAS wtcheck_mesh_files)
target_link_libraries(wtcheck_mesh_files PUBLIC wtcheck::geometry PRIVATE CGAL::CGAL)
target_include_directories(wtcheck_mesh_files PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

# Scenes: procedural meshes and the effects they declare.
add_library(wtcheck_scene STATIC scene/meshes.cpp scene/effects.cpp scene/parity_effect.cpp scene/ray_oracle.cpp scene/scene_cases.cpp scene/scene_file.cpp scene/bvh_tracer.cpp
  scene/embree_tracer.cpp scene/abi_tracer.cpp scene/command_tracer.cpp scene/scene_merge.cpp scene/spawn.cpp scene/secondary_effect.cpp scene/secondary_run.cpp)
add_library(wtcheck::scene ALIAS wtcheck_scene)
target_link_libraries(wtcheck_scene PUBLIC wtcheck::bvh wtcheck::results wtcheck::generators wtcheck::oracle wtcheck::mesh_files wtcheck::io fmt::fmt Threads::Threads
  PRIVATE embree)

# Adapters for ray casters people ship (docs/peers.md): each a scene tracer, compiled when its
# package is found. CGAL is always there (the oracle needs it).
add_library(wtcheck_adapters STATIC adapters/adapters.cpp adapters/cgal_aabb.cpp)
add_library(wtcheck::adapters ALIAS wtcheck_adapters)
target_link_libraries(wtcheck_adapters PUBLIC wtcheck::scene PRIVATE CGAL::CGAL)
# Bullet Physics (libbullet-dev, single precision; scripts/setup.sh installs it).
find_package(PkgConfig REQUIRED)
pkg_check_modules(WTCHECK_BULLET IMPORTED_TARGET bullet)
if(WTCHECK_BULLET_FOUND)
  target_sources(wtcheck_adapters PRIVATE adapters/bullet.cpp)
  target_link_libraries(wtcheck_adapters PRIVATE PkgConfig::WTCHECK_BULLET)
  target_compile_definitions(wtcheck_adapters PRIVATE WTCHECK_HAVE_BULLET=1)
else()
  message(STATUS "wtcheck: Bullet not found (libbullet-dev): the bullet adapter is left out")
endif()
# OpenSceneGraph (libopenscenegraph-dev; scripts/setup.sh installs it).
pkg_check_modules(WTCHECK_OSG IMPORTED_TARGET openscenegraph-osg openscenegraph-osgUtil)
if(WTCHECK_OSG_FOUND)
  target_sources(wtcheck_adapters PRIVATE adapters/osg.cpp)
  target_link_libraries(wtcheck_adapters PRIVATE PkgConfig::WTCHECK_OSG)
  target_compile_definitions(wtcheck_adapters PRIVATE WTCHECK_HAVE_OSG=1)
else()
  message(STATUS "wtcheck: OpenSceneGraph not found (libopenscenegraph-dev): the osg adapters are left out")
endif()
# three.js through the process protocol: Node.js and peers/threejs/node_modules (npm ci from
# the lockfile, run by scripts/setup.sh; nothing is downloaded at build time).
find_program(WTCHECK_NODE node)
if(WTCHECK_NODE AND EXISTS ${PROJECT_SOURCE_DIR}/peers/threejs/node_modules/three/package.json AND
   EXISTS ${PROJECT_SOURCE_DIR}/peers/threejs/node_modules/three-mesh-bvh/package.json)
  target_sources(wtcheck_adapters PRIVATE adapters/threejs.cpp)
  target_compile_definitions(wtcheck_adapters PRIVATE WTCHECK_HAVE_THREEJS=1
    WTCHECK_THREEJS_COMMAND="'${WTCHECK_NODE}' '${PROJECT_SOURCE_DIR}/peers/threejs/peer.mjs'")
  target_compile_definitions(wtcheck_adapters PUBLIC WTCHECK_HAVE_THREEJS_ADAPTER=1)
else()
  message(STATUS "wtcheck: Node.js or peers/threejs/node_modules not found (scripts/setup.sh): the threejs adapters are left out")
endif()

# Case files and atomic writes.
add_library(wtcheck_io STATIC io/case_io.cpp io/atomic_file.cpp io/json_file.cpp io/peer_process.cpp io/shared_object.cpp
  io/build_meta.cpp)
add_library(wtcheck::io ALIAS wtcheck_io)
target_include_directories(wtcheck_io PRIVATE ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(wtcheck_io PUBLIC wtcheck::geometry nlohmann_json::nlohmann_json PRIVATE ${CMAKE_DL_LIBS})

# Campaign results: plain data, the only thing report writers see.
add_library(wtcheck_results INTERFACE)
add_library(wtcheck::results ALIAS wtcheck_results)
target_include_directories(wtcheck_results INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})

# The judge: one kernel on one case against the oracle (verdicts, patch topology,
# metamorphic relations, the sign checks of claims 1-3 in exact integer arithmetic).
add_library(wtcheck_judge STATIC judge/judge.cpp judge/verdicts.cpp judge/patch_topology.cpp judge/metamorphic.cpp
  judge/failure_kinds.cpp judge/sign_checks.cpp)
add_library(wtcheck::judge ALIAS wtcheck_judge)
target_link_libraries(wtcheck_judge PUBLIC wtcheck::kernels wtcheck::oracle)
target_include_directories(wtcheck_judge PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

# The campaign engine: a scheduler over generators' cases, the judge, an accumulator.
add_library(wtcheck_campaign STATIC campaign/campaign.cpp campaign/shrink.cpp campaign/merge.cpp campaign/kernel_gate.cpp)
add_library(wtcheck::campaign ALIAS wtcheck_campaign)
target_include_directories(wtcheck_campaign PUBLIC ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(wtcheck_campaign PUBLIC
  wtcheck::results wtcheck::judge wtcheck::generators wtcheck::io Threads::Threads)

# `wtcheck bench`: Google Benchmark over the kernels, the oracle (against a CGAL baseline in
# oracle/) and the traversals, and cost.md from its JSON and a campaign on the same cases.
find_package(benchmark REQUIRED)
add_library(wtcheck_bench STATIC bench/bench_setup.cpp bench/bench_run.cpp bench/tee_reporter.cpp bench/cost_report.cpp)
add_library(wtcheck::bench ALIAS wtcheck_bench)
target_link_libraries(wtcheck_bench PUBLIC wtcheck::campaign wtcheck::scene wtcheck::adapters wtcheck::oracle nlohmann_json::nlohmann_json
  PRIVATE benchmark::benchmark fmt::fmt)

# `wtcheck verify`: the claims ledger (generators, scenes, exact rationals, Gappa).
add_library(wtcheck_verify_claims STATIC verify/pair_claims.cpp verify/exact_shear.cpp verify/rounding_claims.cpp verify/scene_claims.cpp
  verify/gappa_runner.cpp verify/user_kernel_claims.cpp verify/ledger_notes.cpp verify/single_hit_claims.cpp
  verify/hit_point_claims.cpp verify/filter_claims.cpp)
add_library(wtcheck::verify_claims ALIAS wtcheck_verify_claims)
target_link_libraries(wtcheck_verify_claims PUBLIC wtcheck::judge wtcheck::campaign wtcheck::verify_exhaustive wtcheck::scene wtcheck::generators wtcheck::io
  wtcheck::oracle nlohmann_json::nlohmann_json fmt::fmt Boost::headers gmp Threads::Threads)
target_include_directories(wtcheck_verify_claims PRIVATE ${CMAKE_BINARY_DIR}/generated)

# Bounded exhaustive verification at reduced precision: the watertight kernel instantiated
# with 6-, 8- and 11-bit Boost.Multiprecision binary floats on a grid, judged exactly.
add_library(wtcheck_verify_exhaustive STATIC verify/exhaustive.cpp verify/exhaustive_lattice.cpp verify/exhaustive_report.cpp)
add_library(wtcheck::verify_exhaustive ALIAS wtcheck_verify_exhaustive)
target_link_libraries(wtcheck_verify_exhaustive PUBLIC wtcheck::geometry Boost::headers PRIVATE gmp Threads::Threads)

# The Gappa scripts, embedded so that `wtcheck verify` runs the very proofs in the repo.
file(GLOB WTCHECK_GAPPA_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/verify/gappa/*.g)
list(SORT WTCHECK_GAPPA_SOURCES)
find_program(WTCHECK_GAPPA_PROGRAM gappa)
if(NOT WTCHECK_GAPPA_PROGRAM)
  set(WTCHECK_GAPPA_PROGRAM "")
endif()
set(WTCHECK_GAPPA_HEADER "// Generated from src/verify/gappa/*.g by src/CMakeLists.txt.\n#pragma once\n#include <utility>\n")
string(APPEND WTCHECK_GAPPA_HEADER "namespace wtcheck {\ninline constexpr const char* kGappaProgram = \"${WTCHECK_GAPPA_PROGRAM}\";\n")
string(APPEND WTCHECK_GAPPA_HEADER "inline constexpr std::pair<const char*, const char*> kGappaScripts[] = {\n")
foreach(script ${WTCHECK_GAPPA_SOURCES})
  get_filename_component(name ${script} NAME)
  file(READ ${script} text)
  string(APPEND WTCHECK_GAPPA_HEADER "  {\"${name}\", R\"gappa(${text})gappa\"},\n")
endforeach()
if(NOT WTCHECK_GAPPA_SOURCES)
  string(APPEND WTCHECK_GAPPA_HEADER "  {\"\", \"\"},\n")
endif()
string(APPEND WTCHECK_GAPPA_HEADER "};\n}  // namespace wtcheck\n")
# Written through a copy so that an unchanged script set does not trigger a rebuild.
file(WRITE ${CMAKE_BINARY_DIR}/generated/gappa_scripts.h.tmp "${WTCHECK_GAPPA_HEADER}")
configure_file(${CMAKE_BINARY_DIR}/generated/gappa_scripts.h.tmp ${CMAKE_BINARY_DIR}/generated/wtcheck/gappa_scripts.h COPYONLY)

# The installed library (include/wtcheck/cxx/gate.h): run_gate for users' own test suites.
# Everything it needs is linked in privately; only the plugin ABI and gate headers show.
add_library(wtcheck_gate SHARED gate/gate.cpp)
add_library(wtcheck::wtcheck ALIAS wtcheck_gate)
set_target_properties(wtcheck_gate PROPERTIES OUTPUT_NAME wtcheck EXPORT_NAME wtcheck
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
target_include_directories(wtcheck_gate PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(wtcheck_gate PRIVATE wtcheck::campaign fmt::fmt)
target_link_options(wtcheck_gate PRIVATE -Wl,--exclude-libs,ALL)
