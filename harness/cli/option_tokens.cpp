#include "harness/cli/option_tokens.h"

#include <algorithm>
#include <stdexcept>

#include "harness/text/numbers.h"

namespace glc {

std::vector<OptionToken> tokenize_options(const Args& args,
                                          std::initializer_list<std::string_view> flags) {
  std::vector<OptionToken> tokens;
  for (std::size_t i = 0; i < args.size(); ++i) {
    OptionToken t;
    std::string a = args[i];
    if (!a.starts_with("-")) {
      t.positional = true;
      t.value = a;
    } else if (std::find(flags.begin(), flags.end(), a) != flags.end()) {
      t.name = a;
    } else if (const std::size_t eq = a.find('='); a.starts_with("--") && eq != a.npos) {
      t.name = a.substr(0, eq);
      t.value = a.substr(eq + 1);
    } else if (a.starts_with("-j") && a.size() > 2) {
      t.name = "-j";
      t.value = a.substr(2);
    } else if (i + 1 == args.size()) {
      throw std::invalid_argument(a + " needs a value");
    } else {
      t.name = a;
      t.value = args[++i];
    }
    tokens.push_back(std::move(t));
  }
  return tokens;
}

std::vector<std::string> split_commas(const std::string& text) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = text.find(',', start);
    const std::string item = text.substr(start, comma - start);
    if (!item.empty()) out.push_back(item);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

double parse_timeout(const std::string& option, const std::string& text) {
  const std::optional<double> seconds = finite_number(text);
  if (!seconds || *seconds <= 0 || *seconds > kMaxTimeoutSeconds)
    throw std::invalid_argument(option + " must be a number of seconds in (0, " +
                                format_number(kMaxTimeoutSeconds) + "], got '" + text + "'");
  return *seconds;
}

int parse_positive_int(const std::string& option, const std::string& text) {
  std::size_t used = 0;
  int value = 0;
  try {
    value = std::stoi(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || value < 1)
    throw std::invalid_argument(option + " must be a whole number >= 1, got '" + text + "'");
  return value;
}

ShardOption parse_shard(const std::string& option, const std::string& text) {
  const std::size_t slash = text.find('/');
  if (slash == std::string::npos)
    throw std::invalid_argument(option + " must be I/N (e.g. 2/4), got '" + text + "'");
  ShardOption s;
  s.index = parse_positive_int(option + " I", text.substr(0, slash));
  s.count = parse_positive_int(option + " N", text.substr(slash + 1));
  if (s.index > s.count)
    throw std::invalid_argument(option + " must be I/N with 1 <= I <= N, got " + text);
  return s;
}

}  // namespace glc
