#include "harness/case/case_writer.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

namespace glc {
namespace {

// A scalar that YAML reads as itself without quotes: numbers, booleans, enumeration words.
bool plain_safe(std::string_view text) {
  if (text.empty()) return false;
  for (const char c : text) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '.' || c == '-' || c == '+';
    if (!ok) return false;
  }
  return text.front() != '-' || text.size() == 1 || text[1] != '-';
}

std::string quote(std::string_view text) {
  std::string out = "\"";
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else if (u < 0x20 || u == 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02X", u);
      out += buf;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

std::string scalar_text(const CaseNode& n) {
  return n.quoted || !plain_safe(n.text) ? quote(n.text) : n.text;
}

bool inline_value(const CaseNode& n) {
  return n.is_scalar() || n.flow || (n.is_sequence() && n.items.empty()) ||
         (n.is_mapping() && n.entries.empty());
}

std::string flow_text(const CaseNode& n) {
  if (n.is_scalar()) return scalar_text(n);
  std::string out = n.is_sequence() ? "[" : "{";
  bool first = true;
  if (n.is_sequence())
    for (const CaseNode& item : n.items) {
      out += (first ? "" : ", ") + flow_text(item);
      first = false;
    }
  else
    for (const auto& [key, value] : n.entries) {
      out += (first ? "" : ", ") + key + ": " + flow_text(value);
      first = false;
    }
  return out + (n.is_sequence() ? "]" : "}");
}

void write_block(std::string& out, const CaseNode& n, int indent, bool continues_line);

// One mapping entry or sequence item's value after "key:" or "-".
void write_value(std::string& out, const CaseNode& value, int indent) {
  if (inline_value(value)) {
    out += " " + flow_text(value) + "\n";
  } else {
    out += "\n";
    write_block(out, value, indent, false);
  }
}

// A block mapping or sequence at `indent`; continues_line: the first line's indentation is
// already written (a mapping that is a sequence item, after "- ").
void write_block(std::string& out, const CaseNode& n, int indent, bool continues_line) {
  const std::string pad(static_cast<std::size_t>(indent), ' ');
  bool first = true;
  if (n.is_mapping()) {
    for (const auto& [key, value] : n.entries) {
      out += (first && continues_line ? "" : pad) + key + ":";
      write_value(out, value, indent + 2);
      first = false;
    }
    return;
  }
  for (const CaseNode& item : n.items) {
    out += (first && continues_line ? "" : pad) + "-";
    if (item.is_mapping() && !inline_value(item)) {
      out += " ";
      write_block(out, item, indent + 2, true);
    } else {
      write_value(out, item, indent + 2);
    }
    first = false;
  }
}

CaseNode from_yaml(const YAML::Node& y) {
  CaseNode n;
  n.flow = y.Style() == YAML::EmitterStyle::Flow;
  if (y.IsSequence()) {
    n.type = CaseNode::Type::sequence;
    for (const YAML::Node& item : y) n.items.push_back(from_yaml(item));
  } else if (y.IsMap()) {
    n.type = CaseNode::Type::mapping;
    for (const auto& kv : y) n.entries.emplace_back(kv.first.Scalar(), from_yaml(kv.second));
  } else if (y.IsScalar()) {
    n.text = y.Scalar();
    n.quoted = y.Tag() == "!";
  } else {
    n.text = "~";
  }
  return n;
}

}  // namespace

CaseNode CaseNode::number(double value) {
  CaseNode n;
  n.text = format_case_number(value);
  return n;
}
CaseNode CaseNode::integer(long value) {
  CaseNode n;
  n.text = std::to_string(value);
  return n;
}
CaseNode CaseNode::boolean(bool value) {
  return word(value ? "true" : "false");
}
CaseNode CaseNode::word(std::string_view value) {
  CaseNode n;
  n.text = std::string(value);
  return n;
}
CaseNode CaseNode::string(std::string_view value) {
  CaseNode n = word(value);
  n.quoted = true;
  return n;
}
CaseNode CaseNode::numbers(const std::vector<double>& values) {
  CaseNode n = sequence(true);
  for (const double v : values) n.items.push_back(number(v));
  return n;
}
CaseNode CaseNode::sequence(bool flow) {
  CaseNode n;
  n.type = Type::sequence;
  n.flow = flow;
  return n;
}
CaseNode CaseNode::mapping(bool flow) {
  CaseNode n;
  n.type = Type::mapping;
  n.flow = flow;
  return n;
}

CaseNode* CaseNode::find(std::string_view key) {
  for (auto& [k, v] : entries)
    if (k == key) return &v;
  return nullptr;
}
const CaseNode* CaseNode::find(std::string_view key) const {
  for (const auto& [k, v] : entries)
    if (k == key) return &v;
  return nullptr;
}
CaseNode& CaseNode::set(std::string_view key, CaseNode value) {
  if (CaseNode* existing = find(key)) return *existing = std::move(value);
  entries.emplace_back(std::string(key), std::move(value));
  return entries.back().second;
}
bool CaseNode::erase(std::string_view key) {
  for (auto it = entries.begin(); it != entries.end(); ++it)
    if (it->first == key) {
      entries.erase(it);
      return true;
    }
  return false;
}
CaseNode& CaseNode::push(CaseNode value) {
  items.push_back(std::move(value));
  return items.back();
}

std::string format_case_number(double value) {
  if (!std::isfinite(value)) throw std::invalid_argument("a case number must be finite");
  if (value == 0) return "0";  // also -0: GL treats both alike, and "-0" reads oddly
  char buf[64];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, value);
  if (ec != std::errc()) throw std::runtime_error("number not formatted");
  return std::string(buf, end);
}

std::string write_case_yaml(const CaseNode& root, std::string_view header) {
  std::string out;
  std::size_t start = 0;
  while (start < header.size()) {
    std::size_t end = header.find('\n', start);
    if (end == std::string_view::npos) end = header.size();
    const std::string_view line = header.substr(start, end - start);
    out += line.empty() ? "#\n" : "# " + std::string(line) + "\n";
    start = end + 1;
  }
  if (!root.is_mapping()) throw std::invalid_argument("a case is a mapping");
  write_block(out, root, 0, false);
  return out;
}

CaseNode read_case_tree(const std::string& yaml_text) {
  try {
    return from_yaml(YAML::Load(yaml_text));
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(std::string("YAML syntax error: ") + e.what());
  }
}

}  // namespace glc
