// The option syntax every subcommand shares: "--opt value", "--opt=value" and "-jN", as make
// and ctest users type them, plus the value parsers more than one command needs.
#pragma once

#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

#include "harness/cli/cli.h"
#include "harness/isolation/isolated_render.h"

namespace glc {

struct OptionToken {
  bool positional = false;
  std::string name;   // "--out", "-j"; empty for a positional argument
  std::string value;  // the option's value, or the positional argument itself
};

// Splits `args` in order. Options named in `flags` take no value. Throws std::invalid_argument
// ("--out needs a value") when an option's value is missing.
std::vector<OptionToken> tokenize_options(const Args& args,
                                          std::initializer_list<std::string_view> flags = {});

// "a,b,,c" -> {a, b, c}.
std::vector<std::string> split_commas(const std::string& text);

// A whole number >= 1, else std::invalid_argument naming the option and the text.
int parse_positive_int(const std::string& option, const std::string& text);

struct ShardOption {
  int index = 1;  // 1-based, as CI matrices count
  int count = 1;
};

// "I/N" with 1 <= I <= N (`--shard 2/4`), else std::invalid_argument naming `option`.
ShardOption parse_shard(const std::string& option, const std::string& text);

// Seconds in (0, kMaxTimeoutSeconds], else std::invalid_argument naming the option: NaN, an
// infinity or 1e308 would turn the time limit off.
double parse_timeout(const std::string& option, const std::string& text);

}  // namespace glc
