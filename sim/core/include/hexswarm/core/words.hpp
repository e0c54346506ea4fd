#pragma once
// Words for messages: the nearest valid name to a wrong one, and lists.
#include <string>
#include <vector>

namespace hexswarm {

// The closest of `candidates` to `word` by edit distance, or "" when none is reasonably close.
std::string nearest_word(const std::string& word, const std::vector<std::string>& candidates);
// For an error about an unknown `word`: "; did you mean 'NEAREST'?", or `otherwise` when none is close.
std::string suggestion(const std::string& word, const std::vector<std::string>& candidates,
                       const std::string& otherwise = "");
// The words with `separator` between them ("a, b, c").
std::string join(const std::vector<std::string>& words, const std::string& separator = ", ");

}  // namespace hexswarm
