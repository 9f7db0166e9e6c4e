// io/config_schema.hpp: one declaration serves reading, writing and the docs row of a key.
#include "fdcmac/io/config_schema.hpp"

#include <catch2/catch.hpp>

#include "test_util.hpp"

using namespace fdcmac;
using Catch::Matchers::Contains;

namespace {

enum class Shape { round, square };

struct Widget {
  double size = 1.5;
  long long count = 3;
  bool on = true;
  Shape shape = Shape::round;
  Eigen::Vector2d pair = Eigen::Vector2d(1.0, 2.0);
  double extra = 0.0;  // written only when non-zero
};

ConfigSection<Widget> widget_section() {
  ConfigSection<Widget> s;
  s.number("size", &Widget::size, NumberRange::positive(), {"how big", "m"});
  s.integer("count", &Widget::count, 1, 9, {"how many"});
  s.boolean("on", &Widget::on, {"switched on"});
  s.choice("shape", &Widget::shape, {{"round", Shape::round}, {"square", Shape::square}}, {"its shape"})
      .then([](MapReader&, Widget& w) {
        if (w.shape == Shape::square) w.extra = 4.0;  // a default that follows from this key
      });
  s.pair("pair", &Widget::pair, NumberRange::non_negative(), {"per joint", "N"}, true);
  s.number("extra", &Widget::extra, NumberRange::any(), {"only when on"}).when([](const Widget& w) { return w.extra != 0.0; }).default_is("0 (off)");
  return s;
}

Widget read(const std::string& yaml) {
  const YamlDocument doc = YamlDocument::from_string(yaml, "w.yaml");
  MapReader r(doc, doc.root(), "");
  Widget w;
  widget_section().read(r, w);
  r.finish();
  return w;
}

std::string widget_error_of(const std::string& yaml) {
  return test::config_error_of([&] { read(yaml); });
}

std::string written(const Widget& w) {
  std::string out;
  widget_section().write(w, "  ", out);
  return out;
}

}  // namespace

TEST_CASE("config schema: absent keys keep the member initialisers, given ones are read into their members", "[config][schema]") {
  const Widget d = read("");
  CHECK(d.size == 1.5);
  CHECK(d.count == 3);
  CHECK(d.on);
  CHECK(d.shape == Shape::round);
  const Widget w = read("size: 2.5\ncount: 9\non: false\nshape: square\npair: 7\n");
  CHECK(w.size == 2.5);
  CHECK(w.count == 9);
  CHECK_FALSE(w.on);
  CHECK(w.shape == Shape::square);  // a string at the boundary, an enum inside
  CHECK(w.pair == Eigen::Vector2d(7.0, 7.0));
  CHECK(w.extra == 4.0);  // set by the then() hook of `shape`
  CHECK(read("shape: square\nextra: 0.5\n").extra == 0.5);  // a given key overrides the hook's default
}

TEST_CASE("config schema: each declared kind refuses bad values with file, line, column and key", "[config][schema]") {
  CHECK_THAT(widget_error_of("size: 0\n"), Contains("w.yaml:1:7: size: expected a number > 0, got '0'"));
  CHECK_THAT(widget_error_of("count: 10\n"), Contains("w.yaml:1:8: count: expected a whole number in [1, 9], got '10'"));
  CHECK_THAT(widget_error_of("on: perhaps\n"), Contains("on: expected true or false, got 'perhaps'"));
  CHECK_THAT(widget_error_of("shape: squar\n"), Contains("shape: expected one of round, square, got 'squar'; did you mean 'square'?"));
  CHECK_THAT(widget_error_of("pair: [1, -1]\n"), Contains("w.yaml:1:11: pair[1]: expected a number >= 0, got '-1'"));
  CHECK_THAT(widget_error_of("sise: 1\n"), Contains("w.yaml:1:1: sise: unknown key; did you mean 'size'?"));
}

TEST_CASE("config schema: the writer writes every key in declaration order, conditional ones only when on", "[config][schema]") {
  Widget w;
  CHECK(written(w) == "  size: 1.5\n  count: 3\n  on: true\n  shape: round\n  pair: [1, 2]\n");
  w.pair = Eigen::Vector2d(5.0, 5.0);
  w.extra = -2.0;
  w.shape = Shape::square;
  CHECK(written(w) == "  size: 1.5\n  count: 3\n  on: true\n  shape: square\n  pair: 5\n  extra: -2\n");
  // What is written reads back to the same struct.
  std::string yaml;
  widget_section().write(w, "", yaml);
  const Widget back = read(yaml);
  CHECK(back.pair == w.pair);
  CHECK(back.extra == w.extra);
  CHECK(back.shape == w.shape);
}

TEST_CASE("config schema: a docs row per key, default from the written value unless given", "[config][schema]") {
  const std::vector<KeyDoc> rows = widget_section().docs("widget.", Widget{});
  REQUIRE(rows.size() == 6);
  CHECK(rows[0].key == "widget.size");
  CHECK(rows[0].unit == "m");
  CHECK(rows[0].default_text == "`1.5`");
  CHECK(rows[0].range == "> 0");
  CHECK(rows[1].range == "1 … 9");
  CHECK(rows[3].range == "`round`, `square`");
  CHECK(rows[4].range == "≥ 0");
  CHECK(rows[5].default_text == "0 (off)");
  CHECK(key_table({rows[0]}) == "| key | meaning | unit | default | range |\n|---|---|---|---|---|\n| `widget.size` | how big | m | `1.5` | > 0 |\n");
  CHECK(range_text(NumberRange{0.0, 1.0, true, false}) == "(0, 1]");
  CHECK(range_text(NumberRange::any()) == "any");
}
