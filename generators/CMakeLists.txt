add_library(wtcheck_generators STATIC registry.cpp random.cpp edge_aimed.cpp)
add_library(wtcheck::generators ALIAS wtcheck_generators)
target_include_directories(wtcheck_generators PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(wtcheck_generators PUBLIC wtcheck::geometry)
