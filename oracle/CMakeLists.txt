# The exact oracle. CGAL is slow to compile: it is included in as few translation units as
# possible (here oracle.cpp, secondary.cpp (exact rationals only) and cgal_baseline.cpp, what `wtcheck bench` times the oracle
# against; elsewhere only the mesh-file reader and the cgal_aabb adapter: docs/architecture.md).
add_library(wtcheck_oracle STATIC oracle.cpp secondary.cpp classify_each.cpp band.cpp premise.cpp t_enclosure.cpp
            cgal_baseline.cpp)
add_library(wtcheck::oracle ALIAS wtcheck_oracle)
target_include_directories(wtcheck_oracle PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(wtcheck_oracle PUBLIC wtcheck::geometry PRIVATE CGAL::CGAL)
# The four-double lanes of band_lanes.h (AVX2 only) pass between always-inline functions
# inside one AVX2 function and never cross a call: the ABI note GCC gives for them on the
# baseline target does not apply.
target_compile_options(wtcheck_oracle PRIVATE -Wno-psabi)
