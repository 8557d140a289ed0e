add_library(wtcheck_generators STATIC
  registry.cpp random.cpp edge_aimed.cpp needles.cpp tiny_far.cpp fans.cpp shared_edges.cpp
  grazing.cpp huge_near.cpp large_offset.cpp subnormal.cpp vertex_exact.cpp axis_ties.cpp
  closed_small.cpp)
add_library(wtcheck::generators ALIAS wtcheck_generators)
target_include_directories(wtcheck_generators PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(wtcheck_generators PUBLIC wtcheck::geometry)
