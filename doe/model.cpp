#include "doe/model.hpp"

#include "doe/error.hpp"

namespace ricecal::doe {

namespace {
Term intercept(std::size_t k) { return Term{std::vector<int>(k, 0)}; }
}  // namespace

Model Model::linear(std::size_t k) {
  Model m{k, {intercept(k)}};
  for (std::size_t i = 0; i < k; ++i) m.terms.push_back(product_term(k, {i}));
  return m;
}

Model Model::two_factor_interaction(std::size_t k) {
  Model m = linear(k);
  for (std::size_t i = 0; i < k; ++i)
    for (std::size_t j = i + 1; j < k; ++j) m.terms.push_back(product_term(k, {i, j}));
  return m;
}

Model Model::quadratic(std::size_t k) {
  Model m = two_factor_interaction(k);
  for (std::size_t i = 0; i < k; ++i) m.terms.push_back(product_term(k, {i, i}));
  return m;
}

Model Model::from_terms(std::size_t k, std::vector<Term> terms) {
  Model m{k, {intercept(k)}};
  for (auto& t : terms) {
    if (t.powers.size() != k) {
      throw Error("doe.model.122", "term " + t.label(),
                  "term refers to " + std::to_string(t.powers.size()) + " factors, model has " + std::to_string(k));
    }
    if (t.is_intercept()) continue;
    if (m.index_of(t) != m.size()) throw Error("doe.model.123", "term " + t.label(), "term listed twice");
    m.terms.push_back(std::move(t));
  }
  return m;
}

Model Model::parse(const std::vector<std::string>& texts, const std::vector<std::string>& names) {
  std::vector<Term> terms;
  for (const auto& s : texts) {
    Term t = parse_term(s, names);
    for (const auto& u : terms)
      if (u == t && !t.is_intercept())
        throw Error("doe.model.123", "term '" + s + "'", "term " + t.label(names) + " is listed twice");
    terms.push_back(std::move(t));
  }
  return from_terms(names.size(), std::move(terms));
}

std::size_t Model::index_of(const Term& t) const {
  for (std::size_t i = 0; i < terms.size(); ++i)
    if (terms[i] == t) return i;
  return terms.size();
}

Model Model::without(std::size_t index) const {
  Model m = *this;
  if (index > 0 && index < m.terms.size()) m.terms.erase(m.terms.begin() + static_cast<std::ptrdiff_t>(index));
  return m;
}

std::vector<std::string> Model::labels() const {
  std::vector<std::string> out;
  for (const auto& t : terms) out.push_back(t.label());
  return out;
}

std::vector<std::string> Model::labels(const std::vector<std::string>& names) const {
  std::vector<std::string> out;
  for (const auto& t : terms) out.push_back(t.label(names));
  return out;
}

Eigen::MatrixXd Model::matrix(const Eigen::MatrixXd& coded) const {
  if (static_cast<std::size_t>(coded.cols()) != factors) {
    throw Error(
        "doe.fit.204", "coded settings",
        std::to_string(coded.cols()) + " factor columns, but the model has " + std::to_string(factors) + " factors");
  }
  Eigen::MatrixXd x(coded.rows(), static_cast<Eigen::Index>(terms.size()));
  for (Eigen::Index i = 0; i < coded.rows(); ++i) x.row(i) = row(coded.row(i).transpose()).transpose();
  return x;
}

Eigen::VectorXd Model::row(const Eigen::VectorXd& p) const {
  if (static_cast<std::size_t>(p.size()) != factors) {
    throw Error("doe.fit.204", "point",
                std::to_string(p.size()) + " coordinates, but the model has " + std::to_string(factors) + " factors");
  }
  Eigen::VectorXd r(static_cast<Eigen::Index>(terms.size()));
  for (std::size_t j = 0; j < terms.size(); ++j) r(static_cast<Eigen::Index>(j)) = terms[j].evaluate(p);
  return r;
}

bool Model::hierarchical() const {
  for (const auto& t : terms) {
    // every term obtained by lowering one power by one must be present
    for (std::size_t i = 0; i < factors; ++i) {
      if (t.powers[i] == 0) continue;
      Term parent = t;
      parent.powers[i] -= 1;
      if (index_of(parent) == size()) return false;
    }
  }
  return true;
}

}  // namespace ricecal::doe
