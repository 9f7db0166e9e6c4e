#include "fdcmac/io/json.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include <fmt/format.h>

namespace fdcmac {
namespace {

std::string scalar_text(const Json& v) {
  switch (v.type()) {
    case Json::value_t::number_float: {
      const double x = v.get<double>();
      return std::isfinite(x) ? fmt::format("{}", x) : "null";  // JSON has no NaN or inf
    }
    case Json::value_t::number_integer: return fmt::format("{}", v.get<std::int64_t>());
    case Json::value_t::number_unsigned: return fmt::format("{}", v.get<std::uint64_t>());
    default: return v.dump(-1, ' ', false, Json::error_handler_t::replace);  // strings, true, false, null
  }
}

class Writer {
 public:
  explicit Writer(const std::vector<std::string>& one_line_keys) : one_line_(one_line_keys) {}

  // `indent` spaces before the members of a multi-line container, closing bracket two fewer.
  void write(const Json& v, std::size_t indent, bool one_line) {
    if (!v.is_structured()) {
      out_ += scalar_text(v);
      return;
    }
    const bool object = v.is_object();
    out_ += object ? '{' : '[';
    bool first = true;
    for (auto it = v.begin(); it != v.end(); ++it) {
      out_ += first ? "" : ",";
      out_ += one_line ? (first ? "" : " ") : "\n" + std::string(indent, ' ');
      first = false;
      bool member_one_line = one_line;
      if (object) {
        out_ += Json(it.key()).dump(-1, ' ', false, Json::error_handler_t::replace) + ": ";
        member_one_line = one_line || std::find(one_line_.begin(), one_line_.end(), it.key()) != one_line_.end();
      }
      write(it.value(), indent + 2, member_one_line);
    }
    if (!one_line && !v.empty()) out_ += "\n" + std::string(indent - 2, ' ');
    out_ += object ? '}' : ']';
  }

  std::string take() { return std::move(out_); }

 private:
  const std::vector<std::string>& one_line_;
  std::string out_;
};

// "[json.exception.parse_error.101] parse error at line 1, column 3: ..." without the tag.
std::string without_tag(const std::string& what) {
  const auto close = what.find("] ");
  return what.rfind("[json.exception.", 0) == 0 && close != std::string::npos ? what.substr(close + 2) : what;
}

}  // namespace

Json parse_json(const std::string& text, const std::string& source) {
  // The keys seen so far in each object being parsed, innermost last.
  std::vector<std::set<std::string>> keys;
  const Json::parser_callback_t check = [&](int depth, Json::parse_event_t event, Json& parsed) {
    // depth 0 is the top level
    if (depth >= kMaxJsonDepth) throw JsonError(fmt::format("{}: nested deeper than {} levels", source, kMaxJsonDepth));
    switch (event) {
      case Json::parse_event_t::object_start: keys.emplace_back(); break;
      case Json::parse_event_t::object_end: keys.pop_back(); break;
      case Json::parse_event_t::key:
        if (!keys.back().insert(parsed.get<std::string>()).second) {
          throw JsonError(fmt::format("{}: key {} appears twice in one object", source, parsed.dump()));
        }
        break;
      default: break;
    }
    return true;
  };
  try {
    return Json::parse(text, check);
  } catch (const Json::exception& e) {
    throw JsonError(fmt::format("{}: malformed JSON: {}", source, without_tag(e.what())));
  }
}

std::string to_json_text(const Json& value, const std::vector<std::string>& one_line_keys) {
  Writer w(one_line_keys);
  w.write(value, 2, false);
  return w.take() + "\n";
}

std::string json_value_text(const Json& value) {
  static const std::vector<std::string> none;
  Writer w(none);
  w.write(value, 2, true);
  return w.take();
}

}  // namespace fdcmac
