add_executable(wtcheck main.cpp options.cpp cmd_list.cpp cmd_campaign.cpp cmd_replay.cpp cmd_shrink.cpp cmd_scene.cpp cmd_paper_table.cpp cmd_report.cpp cmd_verify.cpp cmd_bench.cpp plugins.cpp cmd_merge.cpp cmd_peers.cpp scene_rebuild.cpp interrupt.cpp campaign_resume.cpp)
target_include_directories(wtcheck PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR})
target_link_libraries(wtcheck PRIVATE wtcheck::campaign wtcheck::scene wtcheck::adapters wtcheck::oracle wtcheck::reports wtcheck::verify_claims wtcheck::verify_exhaustive wtcheck::bench CLI11::CLI11 fmt::fmt ${CMAKE_DL_LIBS})
