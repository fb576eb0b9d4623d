#include "io/config.h"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <fstream>
#include <sstream>

namespace mtc::io {
namespace {

size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      cur[j] =
          std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
    }
    prev.swap(cur);
  }
  return prev[b.size()];
}

std::string where(const std::string& name, const YAML::Node& n) {
  const YAML::Mark m = n.Mark();
  return fmt::format("{}:{}:{}", name, m.line + 1, m.column + 1);
}

const char* type_name(ConfigField::Type t) {
  switch (t) {
    case ConfigField::Type::kDouble:
      return "a number";
    case ConfigField::Type::kInt:
      return "an integer";
    case ConfigField::Type::kBool:
      return "true or false";
    case ConfigField::Type::kChoice:
      return "one of the listed words";
    case ConfigField::Type::kDoubleRange:
      return "a pair [low, high] of numbers";
    case ConfigField::Type::kIntRange:
      return "a pair [low, high] of integers";
    case ConfigField::Type::kText:
      return "a text";
  }
  return "?";
}

double as_number(const YAML::Node& n, const std::string& name, const ConfigField& f, bool integer) {
  if (!n.IsScalar()) {
    throw ConfigError(fmt::format("{}: '{}' must be {}", where(name, n), f.key, type_name(f.type)));
  }
  double v = 0.0;
  try {
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    throw ConfigError(fmt::format("{}: '{}' must be {}, not '{}'", where(name, n), f.key,
                                  type_name(f.type), escape_control(n.Scalar())));
  }
  if (integer && v != std::floor(v)) {
    throw ConfigError(fmt::format("{}: '{}' must be an integer, not {}", where(name, n), f.key,
                                  escape_control(n.Scalar())));
  }
  if (!(v >= f.min && v <= f.max)) {
    throw ConfigError(fmt::format("{}: '{}' = {} is out of range [{}, {}]{}", where(name, n), f.key,
                                  escape_control(n.Scalar()), f.min, f.max,
                                  f.help.empty() ? "" : " (" + f.help + ")"));
  }
  return v;
}

void assign(const YAML::Node& n, const std::string& name, const ConfigField& f) {
  using T = ConfigField::Type;
  switch (f.type) {
    case T::kDouble:
      *static_cast<double*>(f.target) = as_number(n, name, f, false);
      return;
    case T::kInt:
      *static_cast<int*>(f.target) = static_cast<int>(as_number(n, name, f, true));
      return;
    case T::kBool: {
      bool b = false;
      if (!n.IsScalar() || !YAML::convert<bool>::decode(n, b)) {
        throw ConfigError(fmt::format("{}: '{}' must be true or false", where(name, n), f.key));
      }
      *static_cast<bool*>(f.target) = b;
      return;
    }
    case T::kChoice: {
      const std::string v = n.IsScalar() ? n.Scalar() : "";
      if (std::find(f.choices.begin(), f.choices.end(), v) == f.choices.end()) {
        std::string all;
        for (const auto& c : f.choices) all += (all.empty() ? "" : ", ") + c;
        throw ConfigError(
            fmt::format("{}: '{}' must be one of {}, not '{}'", where(name, n), f.key, all,
                        escape_control(v)));  // a folded YAML scalar can hold line breaks
      }
      *static_cast<std::string*>(f.target) = v;
      return;
    }
    case T::kText: {
      // A null value (`key:`) is the empty text; a mapping or a list is not a text.
      if (!n.IsNull() && !n.IsScalar()) {
        throw ConfigError(fmt::format("{}: '{}' must be a text", where(name, n), f.key));
      }
      const std::string v = n.IsNull() ? "" : n.Scalar();
      for (const char c : v) {
        if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
          throw ConfigError(fmt::format("{}: '{}' must be one line, not '{}'", where(name, n),
                                        f.key, escape_control(v)));
        }
      }
      *static_cast<std::string*>(f.target) = v;
      return;
    }
    case T::kDoubleRange:
    case T::kIntRange: {
      if (!n.IsSequence() || n.size() != 2) {
        throw ConfigError(
            fmt::format("{}: '{}' must be {}", where(name, n), f.key, type_name(f.type)));
      }
      const bool integer = f.type == T::kIntRange;
      const double lo = as_number(n[0], name, f, integer), hi = as_number(n[1], name, f, integer);
      if (lo > hi) throw ConfigError(fmt::format("{}: '{}' has low > high", where(name, n), f.key));
      if (integer) {
        static_cast<int*>(f.target)[0] = static_cast<int>(lo);
        static_cast<int*>(f.target)[1] = static_cast<int>(hi);
      } else {
        static_cast<double*>(f.target)[0] = lo;
        static_cast<double*>(f.target)[1] = hi;
      }
      return;
    }
  }
}

void walk(const YAML::Node& node, const std::string& prefix, const std::string& name,
          const std::vector<ConfigField>& schema, std::vector<std::string>& set) {
  for (auto it = node.begin(); it != node.end(); ++it) {
    const std::string key = prefix.empty() ? it->first.Scalar() : prefix + "." + it->first.Scalar();
    const auto f = std::find_if(schema.begin(), schema.end(),
                                [&](const ConfigField& c) { return c.key == key; });
    if (f != schema.end()) {
      assign(it->second, name, *f);
      if (std::find(set.begin(), set.end(), key) != set.end()) {
        throw ConfigError(fmt::format("{}: '{}' is given twice", where(name, it->first), key));
      }
      set.push_back(key);
      continue;
    }
    const bool is_section = std::any_of(schema.begin(), schema.end(), [&](const ConfigField& c) {
      return c.key.rfind(key + ".", 0) == 0;
    });
    if (is_section && it->second.IsMap()) {
      walk(it->second, key, name, schema, set);
      continue;
    }
    const std::string hint = closest_key(key, schema);
    // A key can span lines (a multi-line plain scalar in a damaged file; found by
    // tests/fuzz/config_fuzz): shown escaped, the refusal stays one line.
    throw ConfigError(fmt::format("{}: unknown key '{}'{}", where(name, it->first),
                                  escape_control(key),
                                  hint.empty() ? "" : " (did you mean '" + hint + "'?)"));
  }
}

// A field's value as YAML scalar text: one, or a range's two; numbers as fmt's shortest
// round-trip text.
std::vector<std::string> value_texts(const ConfigField& f) {
  using T = ConfigField::Type;
  switch (f.type) {
    case T::kDouble:
      return {fmt::format("{}", *static_cast<const double*>(f.target))};
    case T::kInt:
      return {fmt::format("{}", *static_cast<const int*>(f.target))};
    case T::kBool:
      return {*static_cast<const bool*>(f.target) ? "true" : "false"};
    case T::kChoice:
    case T::kText:
      return {*static_cast<const std::string*>(f.target)};
    case T::kDoubleRange: {
      const auto* p = static_cast<const double*>(f.target);
      return {fmt::format("{}", p[0]), fmt::format("{}", p[1])};
    }
    case T::kIntRange: {
      const auto* p = static_cast<const int*>(f.target);
      return {fmt::format("{}", p[0]), fmt::format("{}", p[1])};
    }
  }
  return {};
}

}  // namespace

std::string closest_key(const std::string& key, const std::vector<ConfigField>& schema) {
  std::string best;
  size_t best_d = 3;
  for (const ConfigField& f : schema) {
    const size_t d = edit_distance(key, f.key);
    // Also match the last component alone (a key put under the wrong section).
    const auto dot = f.key.rfind('.');
    const auto kdot = key.rfind('.');
    const size_t d2 = dot != std::string::npos
                          ? edit_distance(kdot == std::string::npos ? key : key.substr(kdot + 1),
                                          f.key.substr(dot + 1))
                          : 99;
    size_t dm = std::min(d, d2);
    // A truncated key ("sim.horizon" for "sim.horizon_steps") is a near miss too.
    if (f.key.size() > key.size() && f.key.compare(0, key.size(), key) == 0)
      dm = std::min<size_t>(dm, 1);
    if (dm < best_d) {
      best_d = dm;
      best = f.key;
    }
  }
  return best;
}

std::vector<std::string> load_yaml_string(const std::string& text, const std::string& name,
                                          const std::vector<ConfigField>& schema) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw ConfigError(fmt::format("{}:{}:{}: {}", name, e.mark.line + 1, e.mark.column + 1, e.msg));
  }
  std::vector<std::string> set;
  if (root.IsNull()) return set;
  if (!root.IsMap()) throw ConfigError(name + ": the config must be a mapping of keys to values");
  walk(root, "", name, schema, set);
  return set;
}

std::vector<std::string> load_yaml(const std::string& path,
                                   const std::vector<ConfigField>& schema) {
  return load_yaml_string(read_config_text(path), path, schema);
}

std::string read_config_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError("cannot read config file '" + path + "'");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  if (text.rfind("\xEF\xBB\xBF", 0) == 0) text.erase(0, 3);
  std::string out;
  out.reserve(text.size());
  for (size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '\r') {
      out += text[i];
    } else if (i + 1 == text.size() || text[i + 1] != '\n') {
      out += '\n';  // a lone CR (old Mac line end)
    }
  }
  return out;
}

namespace {

YAML::Node parse(const std::string& text, const std::string& name) {
  try {
    return YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw ConfigError(fmt::format("{}:{}:{}: {}", name, e.mark.line + 1, e.mark.column + 1, e.msg));
  }
}

void flatten(const YAML::Node& n, const std::string& prefix,
             std::vector<std::pair<std::string, std::string>>& out) {
  if (n.IsMap()) {
    for (auto it = n.begin(); it != n.end(); ++it) {
      flatten(it->second, prefix.empty() ? it->first.Scalar() : prefix + "." + it->first.Scalar(),
              out);
    }
  } else if (n.IsSequence()) {
    std::string v = "[";
    for (size_t i = 0; i < n.size(); ++i) v += (i ? ", " : "") + n[i].Scalar();
    out.emplace_back(prefix, v + "]");
  } else {
    out.emplace_back(prefix, n.IsScalar() ? n.Scalar() : "");
  }
}

}  // namespace

std::string top_level_scalar(const std::string& text, const std::string& name,
                             const std::string& key) {
  const YAML::Node root = parse(text, name);
  if (!root.IsMap()) return "";
  const YAML::Node v = root[key];
  return v && v.IsScalar() ? v.Scalar() : "";
}

YamlDifference first_yaml_difference(const std::string& a, const std::string& b,
                                     const std::vector<std::string>& skip) {
  std::vector<std::pair<std::string, std::string>> fa, fb;
  flatten(parse(a, "config"), "", fa);
  flatten(parse(b, "config"), "", fb);
  for (const auto& [key, va] : fa) {
    if (std::find(skip.begin(), skip.end(), key) != skip.end()) continue;
    for (const auto& [kb, vb] : fb) {
      if (kb == key && vb != va) return {key, va, vb};
    }
  }
  return {};
}

std::string escape_control(const std::string& text) {
  std::string out;
  for (const char ch : text) {
    const auto u = static_cast<unsigned char>(ch);
    if (u >= 0x20 && u != 0x7f) {
      out += ch;
      continue;
    }
    out += fmt::format("\\x{:02x}", u);
  }
  return out;
}

std::string first_duplicate_yaml_key(const std::string& text) {
  std::vector<std::pair<std::string, std::string>> flat;
  flatten(parse(text, "config"), "", flat);
  for (size_t i = 0; i < flat.size(); ++i) {
    for (size_t j = i + 1; j < flat.size(); ++j) {
      if (flat[i].first == flat[j].first) return flat[i].first;
    }
  }
  return "";
}

namespace {

std::vector<std::string> key_parts(const std::string& key) {
  std::vector<std::string> parts;
  size_t start = 0;
  for (;;) {
    const auto dot = key.find('.', start);
    parts.push_back(key.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
    if (dot == std::string::npos) return parts;
    start = dot + 1;
  }
}

// A field's value: a scalar, or a range as a flow sequence [low, high].
void emit_value(YAML::Emitter& out, const ConfigField& f) {
  const std::vector<std::string> v = value_texts(f);
  if (v.size() == 1) {
    out << v[0];
    return;
  }
  out << YAML::Flow << YAML::BeginSeq;
  for (const std::string& x : v) out << x;
  out << YAML::EndSeq;
}

}  // namespace

std::string dump_yaml(const std::vector<ConfigField>& schema, const std::string& header) {
  // yaml-cpp's emitter: nested mappings from the dotted keys (fields sharing a prefix must be
  // contiguous), each key's help as its comment.
  YAML::Emitter out;
  out << YAML::BeginMap;
  std::vector<std::string> open;  // the sections currently open
  for (const ConfigField& f : schema) {
    const std::vector<std::string> parts = key_parts(f.key);
    size_t common = 0;
    while (common < open.size() && common + 1 < parts.size() && open[common] == parts[common])
      ++common;
    for (; open.size() > common; open.pop_back()) out << YAML::EndMap;
    for (size_t d = common; d + 1 < parts.size(); ++d) {
      out << YAML::Key << parts[d] << YAML::Value << YAML::BeginMap;
      open.push_back(parts[d]);
    }
    out << YAML::Key << parts.back() << YAML::Value;
    emit_value(out, f);
    if (!f.help.empty()) out << YAML::Comment(f.help);
  }
  for (; !open.empty(); open.pop_back()) out << YAML::EndMap;
  out << YAML::EndMap;
  if (!out.good()) throw ConfigError("cannot write the config as YAML: " + out.GetLastError());
  return header + out.c_str() + "\n";
}

void check_key_value(const std::string& kv, const std::string& source) {
  const auto eq = kv.find('=');
  // One key, one value: a newline (or any control character) would let the value smuggle
  // in further YAML keys. Checked first, so no message below quotes one (a refusal is one
  // line; tests/fuzz/config_fuzz.cpp found "--set" without '=' quoting a newline).
  for (size_t i = 0; i < kv.size(); ++i) {
    const auto c = static_cast<unsigned char>(kv[i]);
    if (c >= 0x20 && c != 0x7f) continue;
    throw ConfigError(i < eq ? source + ": a key contains a control character"
                             : source + " '" + kv.substr(0, eq) +
                                   "=...': the value contains a control character");
  }
  if (eq == std::string::npos) throw ConfigError(source + " '" + kv + "': expected key=value");
  for (const unsigned char c : kv.substr(0, eq)) {
    if (!std::isalnum(c) && c != '_' && c != '.') {
      throw ConfigError(source + " '" + kv.substr(0, eq) +
                        "': a key is dotted words (letters, digits, _)");
    }
  }
}

void apply_key_value(const std::string& kv, const std::vector<ConfigField>& schema,
                     const std::string& source) {
  check_key_value(kv, source);
  const auto eq = kv.find('=');
  const std::string key = kv.substr(0, eq);
  std::string value = kv.substr(eq + 1);
  // A text value (a path) is taken as written: ": " or " #" in it would otherwise make YAML
  // read a mapping or a comment. Quoted already, it is YAML's to unquote as in a file.
  const auto field = std::find_if(schema.begin(), schema.end(),
                                  [&](const ConfigField& f) { return f.key == key; });
  if (field != schema.end() && field->type == ConfigField::Type::kText &&
      (value.empty() || (value[0] != '"' && value[0] != '\''))) {
    std::string quoted = "\"";
    for (const char c : value)
      quoted += c == '"' || c == '\\' ? std::string{'\\', c} : std::string{c};
    value = quoted + "\"";
  }
  // Build a nested YAML mapping for the dotted key, so the file loader checks it.
  std::string yaml, indent;
  size_t start = 0;
  for (;;) {
    const auto dot = key.find('.', start);
    if (dot == std::string::npos) {
      yaml += indent + key.substr(start) + ": " + value + "\n";
      break;
    }
    yaml += indent + key.substr(start, dot - start) + ":\n";
    indent += "  ";
    start = dot + 1;
  }
  load_yaml_string(yaml, source + " " + kv, schema);
}

}  // namespace mtc::io
