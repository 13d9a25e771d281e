#include "calibration/audit/audit_json.hpp"

namespace ricecal::calibration {

nlohmann::ordered_json audit_json(const FileAudit& audit) {
  using Json = nlohmann::ordered_json;
  Json blocks = Json::array();
  for (const auto& b : audit.blocks) {
    Json cells = Json::array();
    for (const auto& c : b.cells)
      cells.push_back({{"row", c.row},
                       {"column", c.column},
                       {"printed", c.printed.text},
                       {"computed", c.computed ? Json(*c.computed) : Json(nullptr)},
                       {"agrees", c.agrees},
                       {"explanation", c.explained_by >= 0 ? Json(c.explained_by + 1) : Json(nullptr)}});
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
