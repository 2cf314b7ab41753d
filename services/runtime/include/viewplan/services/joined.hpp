// Words joined into one line of text, for messages and command lines.
#pragma once

#include <string>
#include <vector>

namespace viewplan::services {

/// {"a", "b"} -> "a, b" (or with another separator: "a,b").
inline std::string Joined(const std::vector<std::string>& words,
                          const std::string& separator = ", ") {
  std::string text;
  for (const std::string& word : words) text += (text.empty() ? "" : separator) + word;
  return text;
}

}  // namespace viewplan::services
