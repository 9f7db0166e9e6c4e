#include "fdcmac/io/yaml_reader.hpp"

#include <catch2/catch.hpp>

using namespace fdcmac;
using Catch::Matchers::Contains;

namespace {

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "<no error>";
}

}  // namespace

TEST_CASE("yaml reader: typed getters return file values and defaults", "[config]") {
  const auto doc = YamlDocument::from_string("a: 1.5\nb: 7\nc: true\nd: hello\ne: [1, 2]\n", "t.yaml");
  MapReader r(doc, doc.root(), "");
  CHECK(r.number("a", 0.0) == 1.5);
  CHECK(r.integer("b", 0, 0, 10) == 7);
  CHECK(r.boolean("c", false));
  CHECK(r.text("d", "") == "hello");
  CHECK(r.numbers("e", {}, 2) == std::vector<double>{1.0, 2.0});
  CHECK(r.number("missing", 4.25) == 4.25);
  CHECK_NOTHROW(r.finish());
}

TEST_CASE("yaml reader: errors name file, line, column, key and expectation", "[config]") {
  const auto doc = YamlDocument::from_string("top:\n  gain: -1\n  name: x\n", "cfg.yaml");
  MapReader top(doc, doc.root(), "");
  MapReader sub = top.child("top");
  CHECK_THAT(error_of([&] { sub.number("gain", 1.0, NumberRange::positive()); }),
             Contains("cfg.yaml:2:9: top.gain: expected a number > 0, got '-1'"));
  CHECK_THAT(error_of([&] { sub.integer("name", 1, 0, 5); }), Contains("cfg.yaml:3:9: top.name: expected a whole number"));
}

TEST_CASE("yaml reader: unknown key suggests the nearest known key", "[config]") {
  const auto doc = YamlDocument::from_string("gian: 5\n", "cfg.yaml");
  MapReader r(doc, doc.root(), "controller");
  r.number("gain", 1.0);
  r.text("type", "");
  CHECK_THAT(error_of([&] { r.finish(); }), Contains("cfg.yaml:1:1: controller.gian: unknown key; did you mean 'gain'?"));
}

TEST_CASE("yaml reader: duplicate keys are rejected at any depth", "[config]") {
  CHECK_THAT(error_of([] { YamlDocument::from_string("a: 1\nb: 2\na: 3\n", "d.yaml"); }),
             Contains("d.yaml:3:1: a: duplicate key (first given at line 1)"));
  CHECK_THAT(error_of([] { YamlDocument::from_string("arm:\n  m1: 1\n  m1: 2\n", "d.yaml"); }),
             Contains("d.yaml:3:3: arm.m1: duplicate key"));
}

TEST_CASE("yaml reader: malformed YAML reports its position", "[config]") {
  CHECK_THAT(error_of([] { YamlDocument::from_string("a: [1, 2\nb: 3\n", "m.yaml"); }), Contains("m.yaml:"));
  CHECK_THAT(error_of([] { YamlDocument::from_string("a: [1, 2\nb: 3\n", "m.yaml"); }), Contains("malformed YAML"));
  CHECK_THAT(error_of([] { YamlDocument::from_string("- 1\n- 2\n", "l.yaml"); }), Contains("expected a mapping"));
  CHECK_THAT(error_of([] { YamlDocument::from_file("/nonexistent/x.yaml"); }), Contains("/nonexistent/x.yaml: cannot open"));
}

TEST_CASE("yaml reader: overrides replace, create and are named in errors", "[config]") {
  auto doc = YamlDocument::from_string("arm:\n  m1: 1\n", "o.yaml");
  doc.apply_override("arm.m1=2.5");
  doc.apply_override("task.center=[0.1, 1.0]");
  MapReader top(doc, doc.root(), "");
  MapReader arm = top.child("arm");
  CHECK(arm.number("m1", 0.0) == 2.5);
  MapReader task = top.child("task");
  CHECK(task.numbers("center", {}, 2) == std::vector<double>{0.1, 1.0});

  auto bad = YamlDocument::from_string("arm:\n  m1: 1\n", "o.yaml");
  bad.apply_override("arm.m1=heavy");
  MapReader top2(bad, bad.root(), "");
  MapReader arm2 = top2.child("arm");
  CHECK_THAT(error_of([&] { arm2.number("m1", 0.0, NumberRange::positive()); }),
             Contains("--set arm.m1=heavy: arm.m1: expected a number > 0, got 'heavy'"));
  CHECK_THAT(error_of([&] { bad.apply_override("nokey"); }), Contains("expected key.path=value"));
  CHECK_THAT(error_of([&] { bad.apply_override("arm.m1.x=1"); }), Contains("arm.m1 is not a mapping"));
}

TEST_CASE("yaml reader: edit distance and suggestions", "[config]") {
  CHECK(edit_distance("kitten", "sitting") == 3);
  CHECK(edit_distance("", "abc") == 3);
  CHECK(did_you_mean("itrations", {"iterations", "name"}) == "; did you mean 'iterations'?");
  CHECK(did_you_mean("zzzzzz", {"iterations", "name"}).empty());
}
