#include "sims/error.hpp"

#include <sstream>

namespace ricecal::sims {

void throw_if_any(const std::vector<Problem>& problems) {
  if (problems.empty()) return;
  const Problem& p = problems.front();
  std::ostringstream msg;  // (a stream: GCC 12 warns falsely on chained string + here)
  msg << p.message;
  if (problems.size() > 1) {
    msg << " (and " << problems.size() - 1 << " more:";
    for (std::size_t i = 1; i < problems.size(); ++i)
      msg << " " << problems[i].text() << (i + 1 < problems.size() ? ";" : "");
    msg << ")";
  }
  throw Error(p.id, p.path, msg.str());
}

}  // namespace ricecal::sims
