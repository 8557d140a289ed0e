# The exact oracle: the only module that includes CGAL, kept in one translation
# unit because CGAL is slow to compile.
add_library(wtcheck_oracle STATIC oracle.cpp band.cpp mesh_files.cpp)
add_library(wtcheck::oracle ALIAS wtcheck_oracle)
target_include_directories(wtcheck_oracle PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(wtcheck_oracle PUBLIC wtcheck::geometry PRIVATE CGAL::CGAL)
