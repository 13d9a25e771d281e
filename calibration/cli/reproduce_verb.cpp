// `ricecal reproduce DIR`: every analyze-file in DIR is recomputed; each printed value
// is shown beside the computed one with a verdict, then the audit's explanations.
// Exit 0 when everything ran (disagreements are findings, not failures); with
// --strict, exit 1 when some disagreement stays unexplained.
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <map>

#include "calibration/analysis/analysis.hpp"
#include "calibration/analysis/atomic_write.hpp"
#include "calibration/analysis/text_report.hpp"
#include "calibration/audit/audit.hpp"
#include "calibration/audit/audit_json.hpp"
#include "calibration/cli/verb.hpp"
#include "calibration/error.hpp"

namespace ricecal::cli {

void add_reproduce_verb(CLI::App& app, int& exit_code) {
  auto* sub = app.add_subcommand("reproduce",
                                 "Recompute every analyze-file in DIR, print printed vs computed values with verdicts, "
                                 "and audit the disagreements");
  struct Args {
    std::string dir;
    bool strict = false;
    bool analyses = false;
    bool brief = false;
    std::string json;
  };
  auto args = std::make_shared<Args>();
  sub->add_option("DIR", args->dir, "folder of analyze-files (*.json), e.g. studies/paper")->required();
  sub->add_flag("--strict", args->strict, "exit 1 when a disagreement stays unexplained");
  sub->add_option("--json", args->json, "also write the audit as JSON (ricecal-reproduce/1) to this file (atomically)");
  sub->add_flag("--brief", args->brief, "list only the printed values that disagree (with the block counts)");
  sub->add_flag("--analyses", args->analyses, "also print each file's full analysis (ANOVA pages, equations, optimum)");
  sub->callback([args, &exit_code] {
    namespace fs = std::filesystem;
    if (!fs::is_directory(args->dir))
      throw calibration::Error("analyze.io.100", args->dir, "not a folder of analyze-files");
    std::vector<fs::path> paths;
    for (const auto& e : fs::directory_iterator(args->dir))
      if (e.is_regular_file() && e.path().extension() == ".json") paths.push_back(e.path());
    std::sort(paths.begin(), paths.end());
    if (paths.empty()) throw calibration::Error("analyze.io.100", args->dir, "no *.json analyze-files in this folder");
    std::vector<calibration::AnalyzeFile> files;
    std::vector<calibration::LevelSource> levels;
    for (const auto& p : paths) {
      try {
        files.push_back(calibration::read_analyze_file(p));
      } catch (const ricecal::Error& e) {
        if (e.location().rfind(p.string(), 0) == 0) throw;
        throw calibration::Error(e.id(), p.string() + " " + e.location(), e.message());
      }
      files.back().name = p.filename().string();
      auto l = calibration::collect_levels(files.back());
      levels.insert(levels.end(), l.begin(), l.end());
    }
    std::size_t agree = 0, disagree = 0, unexplained = 0;
    nlohmann::ordered_json json_files = nlohmann::ordered_json::array();
    std::vector<std::string> summary;
    for (const auto& f : files) {
      const auto analysis = calibration::analyze(f);
      if (args->analyses) std::cout << calibration::text_report(f, analysis) << "\n";
      const auto audit = calibration::audit_file(f, analysis, levels);
      std::cout << calibration::audit_text(audit, args->brief) << "\n";
      if (!args->json.empty()) json_files.push_back(calibration::audit_json(audit));
      agree += audit.agreeing();
      disagree += audit.disagreeing();
      for (const auto& b : audit.blocks)
        for (const auto& c : b.cells)
          if (!c.agrees && (c.explained_by < 0 ||
                            audit.explanations[static_cast<std::size_t>(c.explained_by)].kind == "unexplained"))
            ++unexplained;
      for (const auto& e : audit.explanations) summary.push_back(f.name + ": " + e.kind + ": " + e.block);
    }
    std::map<std::string, std::size_t> kinds;
    for (const auto& line : summary)
      ++kinds[line.substr(line.find(": ") + 2, line.find(": ", line.find(": ") + 2) - line.find(": ") - 2)];
    std::cout << "== explanations by kind:";
    for (const auto& [k, n] : kinds) std::cout << " " << k << " " << n << ";";
    std::cout << "\n";
    std::cout << "== reproduce " << args->dir << ": " << files.size() << " files, " << agree
              << " printed values agree, " << disagree << " disagree (" << (disagree - unexplained) << " explained, "
              << unexplained << " unexplained)\n";
    if (!args->json.empty()) {
      nlohmann::ordered_json j = {{"format", "ricecal-reproduce/1"},
                                  {"dir", args->dir},
                                  {"files", json_files},
                                  {"summary",
                                   {{"agree", agree},
                                    {"disagree", disagree},
                                    {"explained", disagree - unexplained},
                                    {"unexplained", unexplained},
                                    {"kinds", kinds}}}};
      calibration::write_json_atomically(args->json, j);
    }
    exit_code = args->strict && unexplained > 0 ? kDifference : kOk;
  });
}

}  // namespace ricecal::cli
