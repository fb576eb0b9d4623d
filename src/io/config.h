#pragma once
// Schema-driven YAML config loading: every key a config may hold is declared once (dotted
// path, type, range or choices, the fields it fills), so unknown keys, wrong types and
// out-of-range values are rejected with "file:line:col: message (hint)".
#include <stdexcept>
#include <string>
#include <vector>

namespace mtc::io {

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ConfigField {
  // kText: any one-line string (a path); empty by default.
  enum class Type { kDouble, kInt, kBool, kChoice, kDoubleRange, kIntRange, kText };
  std::string key;  // dotted path, e.g. "network.length_m"
  Type type = Type::kDouble;
  void* target =
      nullptr;  // double*, int*, bool*, std::string* (choice, text); ranges: two-element arrays
  double min = -1e300, max = 1e300;
  std::vector<std::string> choices;  // kChoice
  std::string help;
};

// Reads `path` and assigns every key found. Keys not in the schema, values of the wrong
// type and values out of range throw ConfigError naming file, line, column and a hint.
// Returns the keys that were set.
std::vector<std::string> load_yaml(const std::string& path, const std::vector<ConfigField>& schema);

// The same from a YAML string (for tests and --set overrides); `name` stands for the file.
std::vector<std::string> load_yaml_string(const std::string& text, const std::string& name,
                                          const std::vector<ConfigField>& schema);

// Refuses a "dotted.key=value" that is not one: no '=', a control character anywhere (a
// newline would smuggle in more YAML), a key that is not dotted words. Run before anything
// quotes the argument in a message, so every refusal stays one line.
void check_key_value(const std::string& key_value, const std::string& source = "--set");

// `text` with control characters shown as \xNN, for quoting user input in a one-line error.
std::string escape_control(const std::string& text);

// Applies one "dotted.key=value" (the CLI's --set) through the schema, with the same checks
// and hints as a file. `source` names where the override came from in error messages
// (the CLI's "--set", the Python API's "overrides").
void apply_key_value(const std::string& key_value, const std::vector<ConfigField>& schema,
                     const std::string& source = "--set");

// Every field's current value as a YAML document (the resolved config saved with runs).
std::string dump_yaml(const std::vector<ConfigField>& schema, const std::string& header);

// A config file's text as the loader sees it: a UTF-8 byte-order mark dropped and CRLF / CR
// line ends made LF (files saved on Windows). Throws ConfigError when it cannot be read.
std::string read_config_text(const std::string& path);

// The top-level scalar `key` of the YAML document `text` ("" when absent), whatever its
// quoting ("env": "ring"). Throws ConfigError with name:line:col on a syntax error.
std::string top_level_scalar(const std::string& text, const std::string& name,
                             const std::string& key);

// The first dotted key whose value differs between two YAML documents (keys only one of
// them has are skipped: configs written before a key existed still compare), ignoring the
// keys in `skip`. key is "" when they agree.
struct YamlDifference {
  std::string key, a, b;
};
YamlDifference first_yaml_difference(const std::string& a, const std::string& b,
                                     const std::vector<std::string>& skip);

// The first dotted key that a YAML document sets twice (yaml-cpp keeps both), or "". A
// stored run config with one is damaged: which value counts would be ambiguous.
std::string first_duplicate_yaml_key(const std::string& text);

// The schema key closest to `key` within two edits, or "".
std::string closest_key(const std::string& key, const std::vector<ConfigField>& schema);

}  // namespace mtc::io
