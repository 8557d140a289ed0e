# The exact oracle: the only module that includes CGAL, in as few translation units as
# possible because CGAL is slow to compile (cgal_baseline.cpp: what `wtcheck bench` times
# the oracle against).
add_library(wtcheck_oracle STATIC oracle.cpp band.cpp premise.cpp mesh_files.cpp mesh_file_checks.cpp mesh_file_checks_off.cpp
  cgal_baseline.cpp)
add_library(wtcheck::oracle ALIAS wtcheck_oracle)
target_include_directories(wtcheck_oracle PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(wtcheck_oracle PUBLIC wtcheck::geometry PRIVATE CGAL::CGAL)
