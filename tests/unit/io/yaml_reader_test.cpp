#include "fdcmac/io/yaml_reader.hpp"

#include <chrono>

#include <catch2/catch.hpp>

#include "test_util.hpp"

using namespace fdcmac;
using Catch::Matchers::Contains;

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
  CHECK_THAT(test::config_error_of([&] { sub.number("gain", 1.0, NumberRange::positive()); }),
             Contains("cfg.yaml:2:9: top.gain: expected a number > 0, got '-1'"));
  CHECK_THAT(test::config_error_of([&] { sub.integer("name", 1, 0, 5); }), Contains("cfg.yaml:3:9: top.name: expected a whole number"));
}

TEST_CASE("yaml reader: unknown key suggests the nearest known key", "[config]") {
  const auto doc = YamlDocument::from_string("gian: 5\n", "cfg.yaml");
  MapReader r(doc, doc.root(), "controller");
  r.number("gain", 1.0);
  r.text("type", "");
  CHECK_THAT(test::config_error_of([&] { r.finish(); }), Contains("cfg.yaml:1:1: controller.gian: unknown key; did you mean 'gain'?"));
}

TEST_CASE("yaml reader: duplicate keys are rejected at any depth", "[config]") {
  CHECK_THAT(test::config_error_of([] { YamlDocument::from_string("a: 1\nb: 2\na: 3\n", "d.yaml"); }),
             Contains("d.yaml:3:1: a: duplicate key (first given at line 1)"));
  CHECK_THAT(test::config_error_of([] { YamlDocument::from_string("arm:\n  m1: 1\n  m1: 2\n", "d.yaml"); }),
             Contains("d.yaml:3:3: arm.m1: duplicate key"));
}

TEST_CASE("yaml reader: malformed YAML reports its position", "[config]") {
  CHECK_THAT(test::config_error_of([] { YamlDocument::from_string("a: [1, 2\nb: 3\n", "m.yaml"); }), Contains("m.yaml:"));
  CHECK_THAT(test::config_error_of([] { YamlDocument::from_string("a: [1, 2\nb: 3\n", "m.yaml"); }), Contains("malformed YAML"));
  CHECK_THAT(test::config_error_of([] { YamlDocument::from_string("- 1\n- 2\n", "l.yaml"); }), Contains("expected a mapping"));
  CHECK_THAT(test::config_error_of([] { YamlDocument::from_file("/nonexistent/x.yaml"); }), Contains("/nonexistent/x.yaml: cannot open"));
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
  CHECK_THAT(test::config_error_of([&] { arm2.number("m1", 0.0, NumberRange::positive()); }),
             Contains("--set arm.m1=heavy: arm.m1: expected a number > 0, got 'heavy'"));
  CHECK_THAT(test::config_error_of([&] { bad.apply_override("nokey"); }), Contains("expected key.path=value"));
  CHECK_THAT(test::config_error_of([&] { bad.apply_override("arm.m1.x=1"); }), Contains("arm.m1 is not a mapping"));
  CHECK_THAT(test::config_error_of([&] { bad.apply_override("arm..m1=1"); }), Contains("empty component in key path 'arm..m1'"));
}

TEST_CASE("yaml reader: a copy without positions is deep, keeps the overrides and changes apart", "[config]") {
  auto doc = YamlDocument::from_string("arm:\n  m1: 1\n  m2: 2\n", "c.yaml");
  doc.apply_override("arm.m1=2.5");
  YamlDocument copy = doc.copy_without_positions();
  copy.apply_override("arm.m2=7", "sweep");
  copy.apply_override("task.side=0.3", "sweep");
  // The copy has the original's values and its own; the original is as it was.
  MapReader copy_arm = MapReader(copy, copy.root(), "").child("arm");
  CHECK(copy_arm.number("m1", 0.0) == 2.5);
  CHECK(copy_arm.number("m2", 0.0) == 7.0);
  MapReader arm = MapReader(doc, doc.root(), "").child("arm");
  CHECK(arm.number("m2", 0.0) == 2.0);
  CHECK_FALSE(doc.root()["task"].IsDefined());
  // The original's override is still named where its value is blamed.
  CHECK_THAT(test::config_error_of([&] { copy_arm.fail("m1", "x"); }), Contains("--set arm.m1=2.5: arm.m1: x"));
  CHECK(copy.source_name() == "c.yaml");
}

TEST_CASE("yaml reader: a key path splits at every dot and keeps empty components", "[config]") {
  using V = std::vector<std::string>;
  CHECK(split_key_path("controller.gain") == V{"controller", "gain"});
  CHECK(split_key_path("iterations") == V{"iterations"});
  CHECK(split_key_path("a..b.") == V{"a", "", "b", ""});
  CHECK(split_key_path("") == V{""});
}

TEST_CASE("yaml reader: edit distance and suggestions", "[config]") {
  CHECK(edit_distance("kitten", "sitting") == 3);
  CHECK(edit_distance("", "abc") == 3);
  CHECK(did_you_mean("itrations", {"iterations", "name"}) == "; did you mean 'iterations'?");
  CHECK(did_you_mean("zzzzzz", {"iterations", "name"}).empty());
}

namespace {

// Nine levels of ten aliases: 1 KB of text whose expansion has 10^9 leaves.
std::string alias_bomb() {
  std::string text = "a0: &a0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int level = 1; level <= 9; ++level) {
    text += "a" + std::to_string(level) + ": &a" + std::to_string(level) + " [";
    for (int i = 0; i < 10; ++i) text += std::string(i ? ", " : "") + "*a" + std::to_string(level - 1);
    text += "]\n";
  }
  return text;
}

}  // namespace

TEST_CASE("reliability: a YAML alias bomb is refused at its first anchor, at once", "[reliability][config]") {
  const std::string bomb = alias_bomb();
  CHECK(bomb.size() < 1100);
  const auto start = std::chrono::steady_clock::now();
  CHECK_THAT(test::config_error_of([&] { YamlDocument::from_string(bomb, "bomb.yaml"); }),
             Contains("bomb.yaml:1:5: an anchor (&a0) is not accepted in a config"));
  CHECK(std::chrono::steady_clock::now() - start < std::chrono::seconds(1));
  // An alias alone, a merge key, and one in a --set value (a sweep value goes the same way).
  CHECK_THAT(test::config_error_of([] { YamlDocument::from_string("a: 1\nb: *a\n", "alias.yaml"); }), Contains("alias.yaml:2:4: "));
  CHECK_THAT(test::config_error_of([] { YamlDocument::from_string("base: &b {m1: 1}\narm:\n  <<: *b\n", "merge.yaml"); }),
             Contains("merge.yaml:1:7: an anchor (&b)"));
  auto doc = YamlDocument::from_string("arm: {m1: 1}\n", "o.yaml");
  CHECK_THAT(test::config_error_of([&] { doc.apply_override("arm={m1: &x 2, m2: *x}"); }), Contains("--set arm={m1: &x 2, m2: *x}:1:6: an anchor (&x)"));
  // '&' and '*' inside quoted text or comments are plain characters.
  CHECK_NOTHROW(YamlDocument::from_string("name: \"a&b*c\"  # & and * in a comment\n", "q.yaml"));
}

TEST_CASE("reliability: a second YAML document is an error, not dropped", "[reliability][config]") {
  CHECK_THAT(test::config_error_of([] { YamlDocument::from_string("iterations: 1\n---\niterations: 2\n", "two.yaml"); }),
             Contains("two.yaml:2:1: a second YAML document ('---') is not accepted"));
  CHECK_THAT(test::config_error_of([] { YamlDocument::from_string("iterations: 1\n...\n---\nname: x\n", "end.yaml"); }),
             Contains("end.yaml:3:1: a second YAML document"));
  // One document, with its markers, is fine.
  const auto one = YamlDocument::from_string("---\niterations: 1\n...\n", "one.yaml");
  CHECK(one.root()["iterations"].as<int>() == 1);
}
