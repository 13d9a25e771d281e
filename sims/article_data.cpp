#include "sims/article_data.hpp"

#include "article_defaults_json.hpp"  // generated: kArticleDefaultsJson

namespace ricecal::sims {

const nlohmann::json& article_data() {
  static const nlohmann::json data = nlohmann::json::parse(detail::kArticleDefaultsJson);
  return data;
}

}  // namespace ricecal::sims
