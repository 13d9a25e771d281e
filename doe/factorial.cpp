#include "doe/factorial.hpp"

#include "doe/detail/assemble.hpp"
#include "doe/error.hpp"
#include "doe/term.hpp"

namespace ricecal::doe {

namespace {
void check_count(std::size_t k, std::size_t max) {
  if (k < 1 || k > max) {
    throw Error("doe.design.114", "factors",
                "a two-level factorial needs 1.." + std::to_string(max) + " factors, got " + std::to_string(k));
  }
}

std::string trim(std::string s) {
  const auto b = s.find_first_not_of(" \t");
  const auto e = s.find_last_not_of(" \t");
  return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}
}  // namespace

Design full_factorial(std::vector<Coding> factors, std::size_t centre_points) {
  check_count(factors.size(), 20);
  // The matrix before the move: argument evaluation order is unspecified (clang
  // moves `factors` first, which left a matrix of 0 columns).
  const Eigen::MatrixXd points = detail::yates_full_factorial(factors.size());
  return detail::assemble("full_factorial", std::move(factors), points, centre_points);
}

Design fractional_factorial(std::vector<Coding> factors, const std::vector<std::string>& generators,
                            std::size_t centre_points) {
  const std::size_t k = factors.size();
  const std::size_t p = generators.size();
  check_count(k, 30);
  if (p >= k) {
    throw Error(
        "doe.design.113", "generators",
        std::to_string(p) + " generators for " + std::to_string(k) + " factors; need fewer generators than factors");
  }
  const std::size_t base = k - p;
  if (base > 20) throw Error("doe.design.114", "generators", "more than 20 base factors (2^20 runs)");
  std::vector<std::string> names;
  for (const auto& c : factors) names.push_back(c.name);

  const Eigen::MatrixXd core = detail::yates_full_factorial(base);
  Eigen::MatrixXd m(core.rows(), static_cast<Eigen::Index>(k));
  m.leftCols(static_cast<Eigen::Index>(base)) = core;
  std::vector<std::string> notes;
  for (std::size_t g = 0; g < p; ++g) {
    const std::string where = "generators/" + std::to_string(g);
    const std::string& text = generators[g];
    const auto eq = text.find('=');
    if (eq == std::string::npos) {
      throw Error("doe.design.113", where, "'" + text + "' has no '='; write e.g. \"D=ABC\" or \"x4=x1*x2*x3\"");
    }
    const std::size_t target = base + g;
    const std::string lhs = trim(text.substr(0, eq));
    std::string rhs = trim(text.substr(eq + 1));
    if (lhs != names[target] && lhs != factor_letter(target)) {
      throw Error("doe.design.113", where,
                  "'" + text + "' defines '" + lhs + "' but generator " + std::to_string(g + 1) +
                      " must define factor " + names[target] + " (" + factor_letter(target) +
                      "); generators define the last factors in order");
    }
    double sign = 1.0;
    if (!rhs.empty() && (rhs[0] == '-' || rhs[0] == '+')) {
      sign = rhs[0] == '-' ? -1.0 : 1.0;
      rhs = trim(rhs.substr(1));
    }
    Term word;
    try {
      word = parse_term(rhs, names);
    } catch (const Error& e) {
      throw Error("doe.design.113", where, "'" + text + "': " + e.message());
    }
    Eigen::VectorXd col = Eigen::VectorXd::Constant(m.rows(), sign);
    for (std::size_t j = 0; j < k; ++j) {
      if (word.powers[j] == 0) continue;
      if (word.powers[j] != 1 || j >= target) {
        throw Error(
            "doe.design.113", where,
            "'" + text + "': the right side must be a product of distinct factors listed before " + names[target]);
      }
      col = col.cwiseProduct(m.col(static_cast<Eigen::Index>(j)));
    }
    if (word.degree() < 1) throw Error("doe.design.113", where, "'" + text + "': empty right side");
    // D = A makes two main effects one column (resolution II): neither is estimable.
    if (word.degree() < 2)
      throw Error("doe.design.113", where,
                  "'" + text + "' makes " + names[target] +
                      " the same column as a factor before it (resolution II: "
                      "the two main effects cannot be told apart); give a product of two or more factors, e.g. \"" +
                      factor_letter(target) + "=AB\"");
    m.col(static_cast<Eigen::Index>(target)) = col;
    notes.push_back("generator " + text);
  }
  return detail::assemble("fractional_factorial", std::move(factors), m, centre_points, std::move(notes));
}

}  // namespace ricecal::doe
