#include "doe/equation.hpp"

#include <algorithm>
#include <map>

#include "doe/error.hpp"
#include "doe/fit.hpp"

namespace ricecal::doe {

double Polynomial::evaluate(const Eigen::VectorXd& x) const {
  long double sum = 0.0L;
  for (std::size_t i = 0; i < terms.size(); ++i) {
    long double v = coefficients[i];
    for (std::size_t j = 0; j < terms[i].powers.size(); ++j)
      for (int p = 0; p < terms[i].powers[j]; ++p) v *= static_cast<long double>(x(static_cast<Eigen::Index>(j)));
    sum += v;
  }
  return static_cast<double>(sum);
}

double Polynomial::coefficient(const Term& t) const {
  for (std::size_t i = 0; i < terms.size(); ++i)
    if (terms[i] == t) return coefficients[i];
  return 0.0;
}

Polynomial coded_equation(const Fit& fit) {
  Polynomial p;
  p.terms = fit.model.terms;
  p.coefficients.assign(fit.beta.data(), fit.beta.data() + fit.beta.size());
  return p;
}

Polynomial actual_equation(const Fit& fit) { return to_actual_units(coded_equation(fit), fit.coding); }

namespace {
long double binomial(int n, int k) {
  long double b = 1.0L;
  for (int i = 1; i <= k; ++i) b = b * static_cast<long double>(n - k + i) / static_cast<long double>(i);
  return b;
}
}  // namespace

Polynomial to_actual_units(const Polynomial& coded, const std::vector<Coding>& coding) {
  const std::size_t k = coding.size();
  std::vector<Term> order;
  std::map<std::vector<int>, long double> acc;
  for (const auto& t : coded.terms) {
    if (t.powers.size() != k)
      throw Error("doe.design.117", "coding",
                  std::to_string(k) + " codings for a polynomial in " + std::to_string(t.powers.size()) + " factors");
    if (!acc.count(t.powers)) {
      acc[t.powers] = 0.0L;
      order.push_back(t);
    }
  }
  for (std::size_t i = 0; i < coded.terms.size(); ++i) {
    const Term& t = coded.terms[i];
    // x_j^p = h_j^{-p} Σ_m C(p,m) z_j^m (−c_j)^{p−m}: enumerate the choice of m per factor.
    std::vector<int> m(k, 0);
    while (true) {
      long double v = coded.coefficients[i];
      for (std::size_t j = 0; j < k; ++j) {
        const int p = t.powers[j];
        if (p == 0) continue;
        const long double c = coding[j].centre, h = coding[j].half_range;
        v *= binomial(p, m[j]);
        for (int q = 0; q < p - m[j]; ++q) v *= -c;
        for (int q = 0; q < p; ++q) v /= h;
      }
      if (!acc.count(m)) {
        acc[m] = 0.0L;
        order.push_back(Term{m});
      }
      acc[m] += v;
      std::size_t j = 0;  // next combination (odometer over m_j = 0..p_j)
      while (j < k && m[j] == t.powers[j]) m[j++] = 0;
      if (j == k) break;
      ++m[j];
    }
  }
  // Original terms first (in their order), new monomials after, by degree.
  const std::size_t original = coded.terms.size();
  std::stable_sort(order.begin() + static_cast<std::ptrdiff_t>(std::min(original, order.size())), order.end(),
                   [](const Term& a, const Term& b) { return a.degree() < b.degree(); });
  Polynomial out;
  for (const auto& t : order) {
    out.terms.push_back(t);
    out.coefficients.push_back(static_cast<double>(acc[t.powers]));
  }
  return out;
}

}  // namespace ricecal::doe
