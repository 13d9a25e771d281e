#include "calibration/audit/audit_json.hpp"

#include <cmath>

namespace ricecal::calibration {

nlohmann::ordered_json audit_json(const FileAudit& audit) {
  using Json = nlohmann::ordered_json;
  Json blocks = Json::array();
  for (const auto& b : audit.blocks) {
    Json cells = Json::array();
    for (const auto& c : b.cells) {
      // computed is null when nothing corresponds, or when the statistic is undefined for
      // this fit (NaN inside doe; the analysis gives the reason, the text shows N/A).
      const bool undefined = c.computed && !std::isfinite(*c.computed);
      Json cell = {{"row", c.row},
                   {"column", c.column},
                   {"printed", c.printed.text},
                   {"computed", c.computed && !undefined ? Json(*c.computed) : Json(nullptr)},
                   {"agrees", c.agrees},
                   {"explanation", c.explained_by >= 0 ? Json(c.explained_by + 1) : Json(nullptr)}};
      if (undefined) cell["undefined"] = "the computed statistic is undefined for this fit (see the file's analysis)";
      cells.push_back(cell);
    }
    blocks.push_back({{"title", b.title}, {"agree", b.agreeing()}, {"cells", cells}, {"notes", b.notes}});
  }
  Json explanations = Json::array();
  for (std::size_t i = 0; i < audit.explanations.size(); ++i) {
    const auto& e = audit.explanations[i];
    explanations.push_back({{"id", i + 1}, {"kind", e.kind}, {"block", e.block}, {"text", e.text}, {"cells", e.cells}});
  }
  return {{"file", audit.file},        {"title", audit.title},
          {"agree", audit.agreeing()}, {"disagree", audit.disagreeing()},
          {"blocks", blocks},          {"explanations", explanations}};
}

}  // namespace ricecal::calibration
