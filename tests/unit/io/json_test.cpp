#include "fdcmac/io/json.hpp"

#include <filesystem>
#include <limits>
#include <string>

#include <catch2/catch.hpp>

#include "fdcmac/io/file_reader.hpp"
#include "test_paths.hpp"

using namespace fdcmac;
using Catch::Matchers::Contains;

namespace {

std::string json_error_of(const std::string& text) {
  try {
    parse_json(text, "x.json");
  } catch (const JsonError& e) {
    return e.what();
  }
  return "<no error>";
}

}  // namespace

TEST_CASE("json: the writer's layout, number and string forms", "[io][json]") {
  Json v;
  v["name"] = "a \"quoted\"\tname";
  v["whole"] = 50.0;           // a whole double prints without a fraction, as fmt "{}" does
  v["small"] = 1e-7;           // shortest round-trip: exponent with two digits
  v["long"] = 96.57900000000001;
  v["nan"] = std::numeric_limits<double>::quiet_NaN();  // JSON has none: null
  v["count"] = std::size_t{3};
  v["neg"] = -4;
  v["none"] = nullptr;
  v["empty"] = Json::object();
  v["inline"] = Json{{"iteration", 9}, {"reason", "|tau| > 10 N·m"}};
  v["nested"] = Json{{"a", 0.5}, {"b", true}};
  v["list"] = Json::array({1, 2});
  CHECK(to_json_text(v, {"inline"}) ==
        "{\n"
        "  \"name\": \"a \\\"quoted\\\"\\tname\",\n"
        "  \"whole\": 50,\n"
        "  \"small\": 1e-07,\n"
        "  \"long\": 96.57900000000001,\n"
        "  \"nan\": null,\n"
        "  \"count\": 3,\n"
        "  \"neg\": -4,\n"
        "  \"none\": null,\n"
        "  \"empty\": {},\n"
        "  \"inline\": {\"iteration\": 9, \"reason\": \"|tau| > 10 N·m\"},\n"
        "  \"nested\": {\n"
        "    \"a\": 0.5,\n"
        "    \"b\": true\n"
        "  },\n"
        "  \"list\": [\n"
        "    1,\n"
        "    2\n"
        "  ]\n"
        "}\n");
  CHECK(json_value_text(v["nested"]) == "{\"a\": 0.5, \"b\": true}");
}

TEST_CASE("json: what the writer writes, the reader reads back with the same values and key order", "[io][json]") {
  Json v;
  v["z"] = 0.1;
  v["a"] = Json{{"y", -2.5e-300}, {"b", "text"}};
  const Json back = parse_json(to_json_text(v), "x.json");
  CHECK(back == v);
  CHECK(back.begin().key() == "z");  // insertion order kept, not sorted
}

TEST_CASE("json: malformed text, a repeated key and deep nesting are refused, naming the source", "[io][json]") {
  CHECK_THAT(json_error_of("{\"a\": [1, 2\n"), Contains("x.json: malformed JSON: ") && Contains("line 2"));
  CHECK_THAT(json_error_of("{\"a\": nan}"), Contains("x.json: malformed JSON: "));
  CHECK_THAT(json_error_of("{\"a\": 1, \"b\": {\"a\": 2}, \"a\": 3}"), Contains("x.json: key \"a\" appears twice in one object"));
  CHECK(json_error_of("{\"a\": 1, \"b\": {\"a\": 2}}") == "<no error>");  // the same key in another object is fine
  const std::string deep = std::string(kMaxJsonDepth + 1, '[') + std::string(kMaxJsonDepth + 1, ']');
  CHECK_THAT(json_error_of(deep), Contains("x.json: nested deeper than"));
  const std::string ok = std::string(kMaxJsonDepth, '[') + std::string(kMaxJsonDepth, ']');
  CHECK(json_error_of(ok) == "<no error>");
  // A YAML alias bomb is not JSON: refused at once instead of expanded (issue 12.4).
  CHECK_THAT(json_error_of("a: &a [1, 1]\nb: &b [*a, *a]\nc: [*b, *b]\n"), Contains("x.json: malformed JSON: "));
}

TEST_CASE("json: every stored summary.json re-written through the writer gives its bytes back", "[io][json][regression]") {
  // The files were written by the hand-made writer this one replaced: same layout, same numbers.
  namespace fs = std::filesystem;
  std::size_t files = 0;
  for (const char* tree : {"results/thesis", "results/beyond"}) {
    for (const auto& e : fs::recursive_directory_iterator(fs::path(fdcmac::test::source_path()) / tree)) {
      if (e.path().filename() != "summary.json") continue;
      const std::string text = read_file(e.path().string());
      CAPTURE(e.path().string());
      CHECK(to_json_text(parse_json(text, e.path().string()), {"divergence", "failure"}) == text);
      ++files;
    }
  }
  CHECK(files > 300);
}
