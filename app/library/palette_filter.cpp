#include "palette_filter.hpp"

#include <algorithm>
#include <cctype>
#include <string>

namespace app {

namespace {

std::string lower(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return out;
}

}  // namespace

bool palette_matches(const ComponentSummary& component, std::string_view query) {
  const std::string haystack = lower(component.name) + "\n" + lower(component.model_name);
  const std::string q = lower(query);
  for (std::size_t at = 0; at < q.size();) {
    const std::size_t start = q.find_first_not_of(" \t", at);
    if (start == std::string::npos) break;
    const std::size_t end = std::min(q.find_first_of(" \t", start), q.size());
    if (haystack.find(q.substr(start, end - start)) == std::string::npos) return false;
    at = end;
  }
  return true;
}

}  // namespace app
