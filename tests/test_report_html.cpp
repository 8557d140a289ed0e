// report.html in a real browser: real inputs from the wtcheck binary (a small campaign in
// which moller_trumbore fails, Table 2 with 2000 rays per cell, a scene report on the
// Sphere40k cell, a small claims ledger), combined by `wtcheck report`, rendered by
// headless Chromium. Every chart
// must be in the rendered DOM with one mark per value, every section must show its input
// (or say which is missing), and a screenshot must come out.
#include <gtest/gtest.h>

#include <cstdlib>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_fixture.h"
#include "xml_tree.h"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using wtcheck::testing::read_file;
using wtcheck::testing::shell_quote;
using wtcheck::testing::XmlNode;

bool contains(const std::string& hay, const std::string& needle) { return hay.find(needle) != std::string::npos; }

class ReportHtml : public wtcheck::testing::CliFixture {
 protected:
  void must_run(const std::vector<std::string>& args, int expected = 0) {
    const wtcheck::testing::RunResult r = run(args);
    ASSERT_EQ(r.code, expected) << args.at(0) << "\n" << r.out << r.err;
  }
  // Runs Chromium headless on the page with `flags`; returns its exit code.
  int chromium(const fs::path& page, const std::string& flags, const fs::path& stdout_file) {
    std::string cmd = "timeout 180 ";
    cmd.append(shell_quote(WTCHECK_CHROMIUM))
        .append(" --headless --no-sandbox --disable-gpu --disable-dev-shm-usage --no-first-run --hide-scrollbars")
        .append(" --user-data-dir=")
        .append(shell_quote((dir() / "chromium-profile").string()))
        .append(" ")
        .append(flags)
        .append(" ")
        .append(shell_quote("file://" + fs::absolute(page).string()))
        .append(" >")
        .append(shell_quote(stdout_file.string()))
        .append(" 2>")
        .append(shell_quote((dir() / "chromium.err").string()));
    const int status = std::system(cmd.c_str());
    return status != -1 && WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
};

// The <svg> element with this id, parsed from the rendered DOM.
XmlNode svg_by_id(const std::string& dom, const std::string& id) {
  const auto at = dom.find("id=\"" + id + "\"");
  if (at == std::string::npos) throw std::runtime_error("no element with id " + id);
  const auto begin = dom.rfind("<svg", at);
  const auto end = dom.find("</svg>", at);
  if (begin == std::string::npos || end == std::string::npos) throw std::runtime_error("no <svg> around " + id);
  return wtcheck::testing::parse_xml(dom.substr(begin, end + 6 - begin));
}

// Elements whose class list contains `cls`.
std::size_t count_class(const XmlNode& n, const std::string& cls) {
  std::size_t c = 0;
  if (auto it = n.attrs.find("class"); it != n.attrs.end()) {
    const std::string list = " " + it->second + " ";
    c += list.find(" " + cls + " ") != std::string::npos;
  }
  for (const XmlNode& k : n.children) c += count_class(k, cls);
  return c;
}

TEST_F(ReportHtml, RendersEveryChartAndSectionInHeadlessChromium) {
  const std::vector<std::string> kernels = {"watertight", "moller_trumbore", "plucker"};
  const std::vector<std::string> generators = {"fans", "edge_aimed", "grazing"};
  must_run({"campaign", "--kernels", "watertight,moller_trumbore,plucker", "--generators", "fans,edge_aimed,grazing",
            "--cases", "300", "--threads", "2", "--gate", "watertight", "--out", "A"});
  must_run({"scene", "--mesh", "sphere:40000", "--rays", "2000", "--kernels", "watertight,moller_trumbore",
            "--traversals", "standard,conservative", "--threads", "2", "--gate", "watertight+conservative", "--out", "S"});
  must_run({"paper-table", "--rays", "2000", "--threads", "2", "--out", "T"});
  must_run({"verify", "--cases", "50", "--rays", "200", "--leak-rays", "2000", "--threads", "2", "--out", "C"});
  must_run({"peers", "--rays", "500", "--threads", "2", "--out", "P"});
  must_run({"report", "A", "S", "T", "C", "P", "--out", "D"});
  const fs::path page = dir() / "D" / "report.html";
  const std::string html = read_file(page);

  // Self-contained: no scripts, nothing fetched from elsewhere.
  for (const char* banned : {"<script", "src=", "href=", "@import", "url(", "<link", "<img"})
    EXPECT_FALSE(contains(html, banned)) << banned;

  ASSERT_EQ(chromium(page, "--dump-dom", dir() / "dom.html"), 0) << read_file(dir() / "chromium.err");
  const std::string dom = read_file(dir() / "dom.html");
  ASSERT_TRUE(contains(dom, "</html>")) << dom.substr(0, 500);

  // (1) one mark per kernel x generator; bars exactly where false negatives + cracks > 0.
  const json report = json::parse(read_file(dir() / "A" / "report.json"));
  std::size_t failing = 0;
  for (const json& row : report.at("results"))
    failing += row.at("false_negatives").get<std::uint64_t>() + row.at("cracks").get<std::uint64_t>() > 0;
  ASSERT_EQ(report.at("results").size(), kernels.size() * generators.size());
  const XmlNode failures = svg_by_id(dom, "failures-chart-0");
  EXPECT_EQ(count_class(failures, "mark"), kernels.size() * generators.size());
  EXPECT_EQ(failures.all("rect").size(), failing);
  EXPECT_GT(failing, 0u);  // moller_trumbore cracks on fans and edge_aimed
  EXPECT_EQ(count_class(failures, "zero"), kernels.size() * generators.size() - failing);
  EXPECT_EQ(count_class(failures, "panel"), generators.size());
  // (2) one point per kernel.
  const XmlNode cost = svg_by_id(dom, "cost-chart-0");
  EXPECT_EQ(count_class(cost, "mark"), kernels.size());
  EXPECT_EQ(cost.all("circle").size() - kernels.size(), kernels.size());  // the marks and the legend's swatches
  // (3) Table 2: every cell and configuration of paper-table.json, the published counts
  // beside ours, then the scene report; no notice of a missing input anywhere.
  const json table = json::parse(read_file(dir() / "T" / "paper-table.json"));
  const std::string t2 = dom.substr(dom.find("id=\"table2\""), dom.find("id=\"peers\"") - dom.find("id=\"table2\""));
  for (const json& cell : table.at("cells")) {
    EXPECT_TRUE(contains(t2, cell.at("cell").get<std::string>())) << cell.at("cell");
    for (const json& row : cell.at("rows"))
      EXPECT_TRUE(contains(t2, "<code>" + row.at("kernel").get<std::string>() + "+" + row.at("traversal").get<std::string>() +
                                   "</code>"));
  }
  EXPECT_TRUE(contains(t2, "[41]"));  // the paper's Moller-Trumbore count on Sphere40k
  EXPECT_TRUE(contains(t2, "Scene reports"));
  EXPECT_FALSE(contains(dom, "class=\"missing\""));
  // (4) the peer table: every ray caster of peers.json.
  const json peers = json::parse(read_file(dir() / "P" / "peers.json"));
  const std::string ps = dom.substr(dom.find("id=\"peers\""), dom.find("id=\"claims\"") - dom.find("id=\"peers\""));
  for (const json& row : peers.at("results"))
    EXPECT_TRUE(contains(ps, "<code>" + row.at("kernel").get<std::string>() + "+" + row.at("traversal").get<std::string>() +
                                 "</code>"))
        << row.at("kernel");
  // (5) every claim of the ledger.
  const json claims = json::parse(read_file(dir() / "C" / "claims.json"));
  for (const json& c : claims.at("claims"))
    EXPECT_TRUE(contains(dom, "<code>" + c.at("id").get<std::string>() + "</code>")) << c.at("id");
  // (6) the build of every input.
  for (const char* source : {"A/report.json", "S/report.json", "T/paper-table.json", "C/claims.json", "P/peers.json"})
    EXPECT_TRUE(contains(dom.substr(dom.find("id=\"build\"")), source)) << source;
  EXPECT_TRUE(contains(dom, report.at("build").at("flags").get<std::string>()));

  // A screenshot renders.
  const fs::path png = dir() / "report.png";
  ASSERT_EQ(chromium(page, "--window-size=1320,4000 --screenshot=" + shell_quote(png.string()), dir() / "shot.out"), 0)
      << read_file(dir() / "chromium.err");
  const std::string bytes = read_file(png);
  ASSERT_GT(bytes.size(), 20000u);
  EXPECT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
}

}  // namespace
