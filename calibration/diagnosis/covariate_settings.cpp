// Checks measurement covariates' "setting" pointers against a simulator's default settings.
#include <string>
#include <vector>

#include "calibration/diagnosis/measurements.hpp"
#include "calibration/error.hpp"

namespace ricecal::calibration {

using nlohmann::json;

namespace {
std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const std::string& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}
}  // namespace

void check_covariate_settings(const Measurements& m, const json& settings, const std::string& simulator) {
  for (std::size_t k = 0; k < m.covariates.size(); ++k) {
    const MeasuredCovariate& c = m.covariates[k];
    if (!c.setting) continue;
    const std::string where = c.location + (c.location.rfind('/', 0) == 0 ? "/setting" : " (setting)");
    json::json_pointer p;
    try {
      p = json::json_pointer(*c.setting);
    } catch (const json::exception&) {  // only for Measurements built in code: the readers check this
      throw Error("measurements.schema.113", where, "\"" + *c.setting + "\" is not a JSON pointer");
    }
    if (settings.contains(p)) {
      if (!settings.at(p).is_number())
        throw Error("measurements.schema.114", where,
                    "\"" + *c.setting + "\" names " +
                        (settings.at(p).is_object() || settings.at(p).is_array() ? "an " : "a ") +
                        settings.at(p).type_name() + " in the settings of \"" + simulator +
                        "\", not a number; point at the numeric setting the covariate sets");
      continue;
    }
    // Name the deepest part that exists and what it holds, so a typo is easy to see.
    json::json_pointer parent = p;
    while (!parent.empty() && !settings.contains(parent)) parent = parent.parent_pointer();
    const json& there = parent.empty() ? settings : settings.at(parent);
    std::string have;
    if (there.is_object()) {
      std::vector<std::string> keys;
      for (auto it = there.begin(); it != there.end(); ++it) keys.push_back(it.key());
      have = "; under " + (parent.empty() ? std::string("/") : parent.to_string()) + " there are: " + join(keys);
    }
    throw Error("measurements.schema.114", where,
                "\"" + *c.setting + "\" names no setting of the simulator \"" + simulator + "\"" + have);
  }
}

}  // namespace ricecal::calibration
