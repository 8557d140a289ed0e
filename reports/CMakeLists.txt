# Each report format's writer and its one strict reader; the files people read are rendered
# from what the readers return (typed results, never JSON keys).
add_library(wtcheck_reports STATIC report_json.cpp peers_report.cpp report_markdown.cpp scene_report.cpp claims_report.cpp
  paper_table.cpp report_parse.cpp scene_report_parse.cpp peers_parse.cpp claims_parse.cpp
  # The files people read (report.md, report.html, junit.xml).
  report_inputs.cpp report_summary.cpp report_files.cpp report_brief.cpp report_junit.cpp report_html.cpp
  html_campaign_section.cpp html_tables_section.cpp html_peers_section.cpp html_secondary_section.cpp svg_charts.cpp svg_axis.cpp text_format.cpp)
add_library(wtcheck::reports ALIAS wtcheck_reports)
target_include_directories(wtcheck_reports PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(wtcheck_reports PUBLIC wtcheck::results nlohmann_json::nlohmann_json PRIVATE wtcheck::io fmt::fmt)
