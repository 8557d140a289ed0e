// The inputs of report.md, report.html and junit.xml: the JSON reports themselves
// (campaign and scene reports, paper-table.json, claims.json, peers.json), checked field by field so
// that the writers can rely on every key they read.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace wtcheck {

inline constexpr const char* kPaperTableFormat = "wtcheck-paper-table/1";

struct ReportDoc {
  std::string source;  // the file it came from, as given (names it in messages and pages)
  nlohmann::json json;
};

struct ReportInputs {
  std::vector<ReportDoc> campaigns;     // "wtcheck-report/1"
  std::vector<ReportDoc> scenes;        // "wtcheck-scene-report/1"
  std::vector<ReportDoc> paper_tables;  // "wtcheck-paper-table/1"
  std::vector<ReportDoc> claims;        // "wtcheck-claims/1"
  std::vector<ReportDoc> peers;         // "wtcheck-peers/1"

  bool empty() const {
    return campaigns.empty() && scenes.empty() && paper_tables.empty() && claims.empty() && peers.empty();
  }
  void append(ReportInputs&& other);
};

// A scene or peer row of the secondary_visibility effect: its "policy" is a string (null or
// absent in every other row, and in files written before the effect existed).
inline bool is_secondary_row(const nlohmann::json& row) {
  const auto it = row.find("policy");
  return it != row.end() && it->is_string();
}

// Each throws InputError naming `source` and the first missing or mistyped field.
void check_campaign_report(const nlohmann::json& j, const std::string& source);
void check_scene_report(const nlohmann::json& j, const std::string& source);
void check_paper_table(const nlohmann::json& j, const std::string& source);
void check_claims(const nlohmann::json& j, const std::string& source);
void check_peers(const nlohmann::json& j, const std::string& source);

// A report.json: a campaign or a scene report, told apart by its "format"; checked.
void add_report_json(ReportInputs& in, nlohmann::json j, const std::string& source);

// The inputs found in DIR: report.json, paper-table.json, claims.json and peers.json, each optional
// but at least one required. Throws InputError (missing folder, no input, bad file).
ReportInputs load_report_dir(const std::filesystem::path& dir);

}  // namespace wtcheck
