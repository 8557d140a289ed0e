# Report writers depend on campaign results only.
add_library(wtcheck_reports STATIC report_json.cpp report_markdown.cpp scene_report.cpp claims_report.cpp)
add_library(wtcheck::reports ALIAS wtcheck_reports)
target_include_directories(wtcheck_reports PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(wtcheck_reports PUBLIC wtcheck::results nlohmann_json::nlohmann_json PRIVATE fmt::fmt)
