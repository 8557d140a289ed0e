#include "reports/report_inputs.h"

#include "io/input_error.h"
#include "io/json_file.h"
#include "reports/claims_parse.h"
#include "reports/peers_parse.h"
#include "reports/report_json.h"
#include "reports/report_parse.h"
#include "reports/scene_report.h"
#include "reports/scene_report_parse.h"

namespace wtcheck {

using nlohmann::json;

namespace {

template <class T>
void move_all(std::vector<T>& to, std::vector<T>& from) {
  for (T& d : from) to.push_back(std::move(d));
}

}  // namespace

void ReportInputs::append(ReportInputs&& other) {
  move_all(campaigns, other.campaigns);
  move_all(scenes, other.scenes);
  move_all(paper_tables, other.paper_tables);
  move_all(claims, other.claims);
  move_all(peers, other.peers);
}

void add_report_json(ReportInputs& in, const json& j, const std::string& source) {
  if (!j.is_object()) throw InputError(source, "", "expected a JSON object");
  const auto f = j.find("format");
  if (f == j.end()) throw InputError(source, "format", "missing");
  if (*f == kReportFormat) {
    in.campaigns.push_back({source, report_from_json(j, source)});
  } else if (*f == kSceneReportFormat) {
    in.scenes.push_back({source, scene_report_from_json(j, source)});
  } else {
    throw InputError(source, "format",
                     "expected \"" + std::string(kReportFormat) + "\" or \"" + kSceneReportFormat + "\", got " + json_brief(*f));
  }
}

ReportInputs load_report_dir(const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  if (!fs::exists(dir)) throw InputError(dir.string(), "", "no such folder");
  if (!fs::is_directory(dir)) throw InputError(dir.string(), "", "not a folder");
  ReportInputs in;
  bool any = false;
  if (const fs::path p = dir / "report.json"; fs::exists(p)) {
    add_report_json(in, read_json_file(p), p.string());
    any = true;
  }
  if (const fs::path p = dir / "paper-table.json"; fs::exists(p)) {
    in.paper_tables.push_back({p.string(), paper_table_from_json(read_json_file(p), p.string())});
    any = true;
  }
  if (const fs::path p = dir / "claims.json"; fs::exists(p)) {
    in.claims.push_back({p.string(), ledger_from_json(read_json_file(p), p.string())});
    any = true;
  }
  if (const fs::path p = dir / "peers.json"; fs::exists(p)) {
    in.peers.push_back({p.string(), peers_from_json(read_json_file(p), p.string())});
    any = true;
  }
  if (!any)
    throw InputError(dir.string(), "",
                     "holds none of report.json (wtcheck campaign or scene), paper-table.json (wtcheck paper-table), "
                     "claims.json (wtcheck verify) or peers.json (wtcheck peers)");
  return in;
}

}  // namespace wtcheck
