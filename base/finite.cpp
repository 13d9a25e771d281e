#include "base/finite.hpp"

#include <cmath>
#include <vector>

#include "base/detail/source_text.hpp"

namespace ricecal {

namespace {

bool non_finite(double d) { return !std::isfinite(d); }

template <class BasicJson>
std::optional<NonFiniteNumber> find_first(const BasicJson& doc) {
  if (doc.is_number_float() && non_finite(doc.template get<double>()))
    return NonFiniteNumber{"/", doc.template get<double>()};
  if (!doc.is_structured()) return std::nullopt;
  // Depth-first in document order with an explicit stack; each frame's
  // iterator stays on the child being looked at, so the frames spell the path.
  struct Frame {
    const BasicJson* value;
    typename BasicJson::const_iterator it;
    std::size_t index;
  };
  std::vector<Frame> stack;
  stack.push_back(Frame{&doc, doc.cbegin(), 0});
  while (!stack.empty()) {
    Frame& f = stack.back();
    if (f.it == f.value->cend()) {
      stack.pop_back();
      if (!stack.empty()) {
        ++stack.back().it;
        ++stack.back().index;
      }
      continue;
    }
    const BasicJson& child = *f.it;
    if (child.is_number_float() && non_finite(child.template get<double>())) {
      std::vector<detail::PointerStep> path;
      for (const Frame& g : stack)
        path.push_back(g.value->is_array() ? detail::PointerStep{true, g.index, {}}
                                           : detail::PointerStep{false, 0, g.it.key()});
      return NonFiniteNumber{detail::pointer_text(path), child.template get<double>()};
    }
    if (child.is_structured()) {
      stack.push_back(Frame{&child, child.cbegin(), 0});  // f is not used after this
    } else {
      ++f.it;
      ++f.index;
    }
  }
  return std::nullopt;
}

template <class BasicJson>
void require(const BasicJson& doc, const std::string& what, const std::string& error_id) {
  if (const auto bad = find_non_finite(doc))
    throw Error(error_id, bad->pointer,
                what + " would hold " + bad->text() +
                    " here; JSON has no NaN or infinity (the library would write null), so it is not written");
}

}  // namespace

std::string NonFiniteNumber::text() const { return std::isnan(value) ? "NaN" : value > 0 ? "Infinity" : "-Infinity"; }

std::optional<NonFiniteNumber> find_non_finite(const nlohmann::json& doc) { return find_first(doc); }
std::optional<NonFiniteNumber> find_non_finite(const nlohmann::ordered_json& doc) { return find_first(doc); }

void require_finite(const nlohmann::json& doc, const std::string& what, const std::string& error_id) {
  require(doc, what, error_id);
}
void require_finite(const nlohmann::ordered_json& doc, const std::string& what, const std::string& error_id) {
  require(doc, what, error_id);
}

std::string finite_json_text(const nlohmann::json& doc, int indent, const std::string& what,
                             const std::string& error_id) {
  require(doc, what, error_id);
  return doc.dump(indent) + "\n";
}
std::string finite_json_text(const nlohmann::ordered_json& doc, int indent, const std::string& what,
                             const std::string& error_id) {
  require(doc, what, error_id);
  return doc.dump(indent) + "\n";
}

}  // namespace ricecal
