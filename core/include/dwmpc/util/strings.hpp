#pragma once
#include <string>
#include <vector>

namespace dwmpc {

/// Edit distance, for "did you mean" suggestions.
std::size_t editDistance(const std::string& a, const std::string& b);

/// Up to `count` candidates closest to `name`, formatted as "'a', 'b'".
std::string closestNames(const std::string& name, const std::vector<std::string>& candidates,
                         std::size_t count = 3);

/// The index of the longest of `prefixes` that `name` starts with (a full name is its own
/// prefix); -1 when none does.
int longestPrefixMatch(const std::vector<std::string>& prefixes, const std::string& name);

/// A CSV field: as it is, or quoted (quotes doubled) when it holds a comma, a quote or a
/// line break, as RFC 4180 and Python's csv module read it.
std::string csvField(const std::string& text);

}  // namespace dwmpc
