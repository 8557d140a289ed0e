// The inputs of report.md, report.html and junit.xml: the JSON reports (campaign and scene
// reports, paper-table.json, claims.json, peers.json), each read by its format's one strict
// reader into the typed result its writer took, so that the renderers read fields, never
// JSON keys.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "campaign/results.h"
#include "reports/claims_report.h"
#include "reports/paper_table.h"
#include "reports/peers_report.h"
#include "scene/scene_results.h"

namespace wtcheck {

// One input: what it holds and the file it came from, as given (names it in messages and pages).
template <class T>
struct ReportDoc {
  std::string source;
  T data;
};

struct ReportInputs {
  std::vector<ReportDoc<CampaignResult>> campaigns;  // "wtcheck-report/1"
  std::vector<ReportDoc<SceneResult>> scenes;        // "wtcheck-scene-report/1"
  std::vector<ReportDoc<PaperTable>> paper_tables;   // "wtcheck-paper-table/1"
  std::vector<ReportDoc<Ledger>> claims;             // "wtcheck-claims/1"
  std::vector<ReportDoc<PeersResult>> peers;         // "wtcheck-peers/1"

  bool empty() const {
    return campaigns.empty() && scenes.empty() && paper_tables.empty() && claims.empty() && peers.empty();
  }
  void append(ReportInputs&& other);
};

// A report.json: a campaign or a scene report, told apart by its "format". Throws
// InputError naming `source` and the first missing or mistyped field.
void add_report_json(ReportInputs& in, const nlohmann::json& j, const std::string& source);

// The inputs found in DIR: report.json, paper-table.json, claims.json and peers.json, each optional
// but at least one required. Throws InputError (missing folder, no input, bad file).
ReportInputs load_report_dir(const std::filesystem::path& dir);

}  // namespace wtcheck
