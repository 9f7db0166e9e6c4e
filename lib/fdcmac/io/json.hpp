// JSON through nlohmann-json: the one reader and the one writer of every JSON file fdcmac writes
// (summary.json) or reads (`fdcmac compare`, resume, merge). JSON is never read with the YAML
// parser: YAML's aliases let a 1 KB file expand without bound (issue 12.4), JSON has none.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace fdcmac {

// Objects keep their keys in the order written (summary.json's order is part of its format).
using Json = nlohmann::ordered_json;

class JsonError : public std::runtime_error {
 public:
  explicit JsonError(const std::string& message) : std::runtime_error(message) {}
};

// More levels of nesting are refused: readers of a JSON tree recurse, and fdcmac's files nest two levels.
inline constexpr int kMaxJsonDepth = 64;

// Parses a whole JSON text (RFC 8259; no comments, no NaN). Throws JsonError "SOURCE: ..." for
// malformed text (with nlohmann's line and column), a key repeated in one object, or nesting
// deeper than kMaxJsonDepth.
Json parse_json(const std::string& text, const std::string& source);

// The text of `value` as fdcmac writes JSON files: objects and arrays one member per line,
// indented by two spaces per level, "key": value, and a final line break; the values of keys
// named in `one_line_keys` on one line ({"a": 1, "b": "x"}). Numbers in shortest round-trip form
// (fmt "{}": 0.001, 1e-07, 96.57900000000001, a whole double as 50), non-finite ones as null;
// strings escaped by nlohmann (invalid UTF-8 replaced by U+FFFD).
std::string to_json_text(const Json& value, const std::vector<std::string>& one_line_keys = {});

// The text of one value as it appears in a file, for messages: scalars as written above,
// objects and arrays on one line.
std::string json_value_text(const Json& value);

}  // namespace fdcmac
