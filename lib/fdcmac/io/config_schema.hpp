// One declaration per config key (docs/config.md): its name, meaning, unit, range and the
// struct member it binds, with the default in the struct's member initialiser. A
// ConfigSection<T> built from such declarations
//   - reads a mapping strictly through MapReader (file:line:column, did-you-mean, types, ranges),
//   - writes the resolved YAML lines of a T (config.yaml), and
//   - lists the rows of its key table in docs/config.md (generated, checked by a test),
// so the reader, the writer and the docs cannot drift apart. Keys are read and written in the
// order they are declared; a key's fallback is the member's current value, so a default that
// follows from another key is set by a then() hook on that key.
#pragma once

#include <array>
#include <functional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <fmt/format.h>

#include "fdcmac/io/yaml_reader.hpp"

namespace fdcmac {

// One row of a generated key table.
struct KeyDoc {
  std::string key;  // full path, e.g. "controller.gain"
  std::string meaning;
  std::string unit;
  std::string default_text;
  std::string range;
};

// What a declaration says for the docs besides the kind, range and member.
struct KeyInfo {
  std::string meaning;
  std::string unit = "—";
};

// fmt "{}": the shortest text that reads back to the same double (the resolved config's format).
std::string number_text(double v);
// A YAML double-quoted scalar of `text`: `"` and `\` escaped, control characters as \xNN, so any
// string (a path with a quote or backslash) reads back as itself.
std::string yaml_quoted(const std::string& text);
// A range in the docs' notation: "> 0", "≥ 0", "[0, 100]", "(0, 1)", "any".
std::string range_text(const NumberRange& range);
// The Markdown table of `rows` (header: key, meaning, unit, default, range).
std::string key_table(const std::vector<KeyDoc>& rows);
// A number s (meaning s·I) or a rows×cols list of lists, the shape of `fallback`.
Eigen::MatrixXd read_matrix(MapReader& r, const std::string& key, const Eigen::MatrixXd& fallback);

template <class T>
class ConfigSection {
 public:
  struct Key {
    std::string name;
    KeyInfo info;
    std::string range;         // docs text
    std::string default_text;  // docs text; empty: the value text of the default
    std::function<void(MapReader&, T&)> read;
    std::function<std::string(const T&)> text;  // the YAML value written; null for a nested section
    std::function<void(const T&, const std::string& indent, std::string& out)> write_nested;
    std::function<std::vector<KeyDoc>(const std::string& prefix, const T& defaults)> nested_docs;
    std::function<bool(const T&)> written;  // null: always written
  };

  ConfigSection() = default;
  // The section `build` declares: static const ConfigSection<T> s([](ConfigSection<T>& s) { … });
  template <class Build, class = std::enable_if_t<std::is_invocable_v<Build&, ConfigSection&>>>
  explicit ConfigSection(Build build) {
    build(*this);
  }

  ConfigSection& number(const char* name, double T::*m, const NumberRange& range, KeyInfo info) {
    return add(name, std::move(info), range_text(range),
               [=](MapReader& r, T& t) { t.*m = r.number(name, t.*m, range); },
               [=](const T& t) { return number_text(t.*m); });
  }
  template <class I>
  ConfigSection& integer(const char* name, I T::*m, long long lo, long long hi, KeyInfo info) {
    return add(name, std::move(info), fmt::format("{} … {}", lo, hi),
               [=](MapReader& r, T& t) { t.*m = static_cast<I>(r.integer(name, static_cast<long long>(t.*m), lo, hi)); },
               [=](const T& t) { return fmt::format("{}", t.*m); });
  }
  ConfigSection& boolean(const char* name, bool T::*m, KeyInfo info) {
    return add(name, std::move(info), "`true`, `false`", [=](MapReader& r, T& t) { t.*m = r.boolean(name, t.*m); },
               [=](const T& t) { return std::string(t.*m ? "true" : "false"); });
  }
  // A string choice that becomes an enum here, at the parse boundary; names in YAML order.
  template <class E>
  ConfigSection& choice(const char* name, E T::*m, std::vector<std::pair<std::string, E>> names, KeyInfo info) {
    std::vector<std::string> allowed, quoted;
    for (const auto& n : names) {
      allowed.push_back(n.first);
      quoted.push_back("`" + n.first + "`");
    }
    auto name_of = [names](E e) {
      for (const auto& n : names) {
        if (n.second == e) return n.first;
      }
      return std::string("?");
    };
    return add(name, std::move(info), fmt::format("{}", fmt::join(quoted, ", ")),
               [=](MapReader& r, T& t) {
                 const std::string v = r.choice(name, name_of(t.*m), allowed);
                 for (const auto& n : names) {
                   if (n.first == v) t.*m = n.second;
                 }
               },
               [=](const T& t) { return name_of(t.*m); });
  }
  // A per-joint value: one number (both joints) or [joint 1, joint 2]. Written as a list, or
  // as one number when both are equal and `collapse` is set.
  ConfigSection& pair(const char* name, Eigen::Vector2d T::*m, const NumberRange& range, KeyInfo info, bool collapse = false) {
    return add(name, std::move(info), range_text(range),
               [=](MapReader& r, T& t) {
                 const std::vector<double> v = r.numbers_or_one(name, {(t.*m)(0), (t.*m)(1)}, 2, range, "both joints");
                 t.*m = Eigen::Vector2d(v[0], v[1]);
               },
               [=](const T& t) {
                 const Eigen::Vector2d& v = t.*m;
                 if (collapse && v(0) == v(1)) return number_text(v(0));
                 return fmt::format("[{}, {}]", number_text(v(0)), number_text(v(1)));
               });
  }
  // A fixed-length list of numbers, e.g. a point [x, y].
  ConfigSection& point(const char* name, Eigen::Vector2d T::*m, KeyInfo info) {
    return add(name, std::move(info), "any",
               [=](MapReader& r, T& t) {
                 const std::vector<double> v = r.numbers(name, {(t.*m)(0), (t.*m)(1)}, 2);
                 t.*m = Eigen::Vector2d(v[0], v[1]);
               },
               [=](const T& t) { return fmt::format("[{}, {}]", number_text((t.*m)(0)), number_text((t.*m)(1))); });
  }
  // Five numbers (one for all five, or a list of five); `one_means` goes into the error.
  ConfigSection& five(const char* name, std::array<double, 5> T::*m, const NumberRange& range, const char* one_means,
                      KeyInfo info) {
    return add(name, std::move(info), range_text(range),
               [=](MapReader& r, T& t) {
                 const std::vector<double> v = r.numbers_or_one(name, {(t.*m).begin(), (t.*m).end()}, 5, range, one_means);
                 std::copy(v.begin(), v.end(), (t.*m).begin());
               },
               [=](const T& t) { return fmt::format("[{}]", fmt::join(t.*m, ", ")); });
  }
  // A square matrix: a number s (meaning s·I) or an N×N list of lists.
  template <int N>
  ConfigSection& matrix(const char* name, Eigen::Matrix<double, N, N> T::*m, KeyInfo info) {
    return add(name, std::move(info), "any",
               [=](MapReader& r, T& t) { t.*m = read_matrix(r, name, t.*m); },
               [=](const T& t) { return matrix_text(t.*m); });
  }
  // A key with its own reading and YAML text (e.g. a list whose keys depend on another key).
  ConfigSection& custom(const char* name, KeyInfo info, std::string range, std::function<void(MapReader&, T&)> read,
                        std::function<std::string(const T&)> text) {
    return add(name, std::move(info), std::move(range), std::move(read), std::move(text));
  }
  // A nested mapping "name: {…}" read and written by `sub`, bound to the member m. Its keys
  // get docs rows of their own, or with `document_keys` false one row for the whole mapping
  // (its keys then have a table of their own).
  template <class U>
  ConfigSection& section(const char* name, U T::*m, const ConfigSection<U>& sub, KeyInfo info, bool document_keys = true) {
    Key k;
    k.name = name;
    k.info = std::move(info);
    k.read = [=](MapReader& r, T& t) {
      MapReader child = r.child(name);
      sub.read(child, t.*m);
      child.finish();
    };
    k.write_nested = [=](const T& t, const std::string& indent, std::string& out) {
      out += indent + name + ":\n";
      sub.write(t.*m, indent + "  ", out);
    };
    const KeyInfo whole = k.info;
    k.nested_docs = [=](const std::string& prefix, const T& defaults) {
      if (!document_keys) return std::vector<KeyDoc>{{prefix + name, whole.meaning, whole.unit, "below", "below"}};
      return sub.docs(prefix + name + ".", defaults.*m);
    };
    keys_.push_back(std::move(k));
    return *this;
  }
  // The keys of `sub`, bound to the member m, at this level (a struct held inside T).
  template <class U>
  ConfigSection& embed(U T::*m, const ConfigSection<U>& sub) {
    for (const auto& k : sub.keys()) {
      Key a;
      a.name = k.name;
      a.info = k.info;
      a.range = k.range;
      a.default_text = k.default_text;
      a.read = [=](MapReader& r, T& t) { k.read(r, t.*m); };
      if (k.text) a.text = [=](const T& t) { return k.text(t.*m); };
      if (k.write_nested) a.write_nested = [=](const T& t, const std::string& i, std::string& out) { k.write_nested(t.*m, i, out); };
      if (k.nested_docs) a.nested_docs = [=](const std::string& p, const T& d) { return k.nested_docs(p, d.*m); };
      if (k.written) a.written = [=](const T& t) { return k.written(t.*m); };
      keys_.push_back(std::move(a));
    }
    return *this;
  }

  // Modifiers of the key declared last.
  ConfigSection& when(std::function<bool(const T&)> written) {  // written only when true
    keys_.back().written = std::move(written);
    return *this;
  }
  // Runs after the key is read, given or not: a default that follows from it, or a check.
  ConfigSection& then(std::function<void(MapReader&, T&)> after) {
    auto read = keys_.back().read;
    keys_.back().read = [read, after](MapReader& r, T& t) {
      read(r, t);
      after(r, t);
    };
    return *this;
  }
  ConfigSection& default_is(std::string text) {  // docs default when not the written value
    keys_.back().default_text = std::move(text);
    return *this;
  }
  ConfigSection& note(const std::string& text) {  // appended to the docs range
    std::string& range = keys_.back().range;
    range = range.empty() || range == "any" ? text : range + "; " + text;
    return *this;
  }
  ConfigSection& range_is(std::string text) {  // replaces the docs range
    keys_.back().range = std::move(text);
    return *this;
  }
  ConfigSection& writes_as(std::function<std::string(const T&)> text) {  // replaces the YAML value
    keys_.back().text = std::move(text);
    return *this;
  }

  // Reads every key in declaration order into `out` (absent keys keep their value); the
  // caller calls r.finish() after any checks of its own.
  void read(MapReader& r, T& out) const {
    for (const auto& k : keys_) k.read(r, out);
  }
  // Appends "indent key: value\n" for every key written for `value` that `include` accepts.
  void write(const T& value, const std::string& indent, std::string& out,
             const std::function<bool(const std::string&)>& include = nullptr) const {
    for (const auto& k : keys_) {
      if ((include && !include(k.name)) || (k.written && !k.written(value))) continue;
      if (k.write_nested) {
        k.write_nested(value, indent, out);
      } else {
        out += fmt::format("{}{}: {}\n", indent, k.name, k.text(value));
      }
    }
  }
  // The docs rows of every key, "prefix" + name; nested sections add their keys' rows.
  std::vector<KeyDoc> docs(const std::string& prefix, const T& defaults) const {
    std::vector<KeyDoc> rows;
    for (const auto& k : keys_) {
      if (k.nested_docs) {
        for (auto& row : k.nested_docs(prefix, defaults)) rows.push_back(std::move(row));
        continue;
      }
      rows.push_back({prefix + k.name, k.info.meaning, k.info.unit,
                      !k.default_text.empty() ? k.default_text : fmt::format("`{}`", k.text(defaults)), k.range});
    }
    return rows;
  }
  const std::vector<Key>& keys() const { return keys_; }
  bool declares(const std::string& name) const {
    for (const auto& k : keys_) {
      if (k.name == name) return true;
    }
    return false;
  }

 private:
  ConfigSection& add(const char* name, KeyInfo info, std::string range, std::function<void(MapReader&, T&)> read,
                     std::function<std::string(const T&)> text) {
    Key k;
    k.name = name;
    k.info = std::move(info);
    k.range = std::move(range);
    k.read = std::move(read);
    k.text = std::move(text);
    keys_.push_back(std::move(k));
    return *this;
  }
  template <class M>
  static std::string matrix_text(const M& m) {
    std::vector<std::string> rows;
    for (Eigen::Index i = 0; i < m.rows(); ++i) {
      std::vector<double> row;
      for (Eigen::Index j = 0; j < m.cols(); ++j) row.push_back(m(i, j));
      rows.push_back(fmt::format("[{}]", fmt::join(row, ", ")));
    }
    return fmt::format("[{}]", fmt::join(rows, ", "));
  }

  std::vector<Key> keys_;
};

}  // namespace fdcmac
