# Example plugins (include/wtcheck/plugin.h), built as loadable modules and run by
# tests/test_plugin.cpp: `wtcheck campaign --plugin $<TARGET_FILE:...>`.
function(wtcheck_example_plugin target)
  add_library(${target} MODULE ${ARGN})
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/include)
  set_target_properties(${target} PROPERTIES PREFIX "")
endfunction()

wtcheck_example_plugin(moller_trumbore_plugin plugin_moller_trumbore/moller_trumbore_plugin.c)
wtcheck_example_plugin(watertight_plugin plugin_watertight/watertight_plugin.c)
target_link_libraries(watertight_plugin PRIVATE m)

# Example tracers (include/wtcheck/tracer.h), run by tests/test_tracer.cpp:
# `wtcheck scene --tracer $<TARGET_FILE:...> --kernels tracer:NAME`.
wtcheck_example_plugin(bruteforce_tracer tracer_bruteforce/tracer_bruteforce.c)
target_link_libraries(bruteforce_tracer PRIVATE m)
wtcheck_example_plugin(embree_tracer tracer_embree/tracer_embree.c)
target_link_libraries(embree_tracer PRIVATE embree)

# An example peer program (docs/tracer_protocol.md), in C: `--tracer-cmd` and `--kernel-cmd`.
add_executable(peer_watertight peer_watertight/peer_watertight.c)
target_include_directories(peer_watertight PRIVATE ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(peer_watertight PRIVATE m)
