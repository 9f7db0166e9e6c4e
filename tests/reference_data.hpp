// Test helper: loads tests/data/reference_values.json (independently computed values, see
// tests/data/README.md) with the JSON reader (io/json), converts its arrays to Eigen, and compares matrices
// entry by entry with explicit Catch2 matchers.
#pragma once

#include <string>

#include <Eigen/Core>
#include <catch2/catch.hpp>
#include <fmt/format.h>

#include "fdcmac/io/file_reader.hpp"
#include "fdcmac/io/json.hpp"
#include "fdcmac/model/types.hpp"
#include "test_paths.hpp"

namespace fdcmac::test {

// The reference file is an independent double-precision computation: agreement to 1e-12
// relative leaves room for a few ulps of different operation order, nothing more. Reference
// zeros are compared absolutely.
inline constexpr double kRefRel = 1e-12;
inline constexpr double kRefAbs = 1e-15;

// The whole reference file, parsed once per test process.
inline const Json& reference_values() {
  static const std::string path = fdcmac::test::data_path() + "/reference_values.json";
  static const Json root = parse_json(read_file(path), path);
  return root;
}

// A JSON array of numbers (vector) or of equal-length arrays (matrix, row-major).
inline Eigen::MatrixXd to_matrix(const Json& node) {
  REQUIRE(node.is_array());
  if (node.size() > 0 && node[0].is_array()) {
    Eigen::MatrixXd m(node.size(), node[0].size());
    for (std::size_t i = 0; i < node.size(); ++i) {
      REQUIRE(node[i].size() == node[0].size());
      for (std::size_t j = 0; j < node[i].size(); ++j) {
        m(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = node[i][j].get<double>();
      }
    }
    return m;
  }
  Eigen::MatrixXd v(node.size(), 1);
  for (std::size_t i = 0; i < node.size(); ++i) {
    v(static_cast<Eigen::Index>(i), 0) = node[i].get<double>();
  }
  return v;
}

inline Vec2 to_vec2(const Json& node) {
  const Eigen::MatrixXd m = to_matrix(node);
  REQUIRE(m.rows() == 2);
  REQUIRE(m.cols() == 1);
  return m;
}

inline Mat2 to_mat2(const Json& node) {
  const Eigen::MatrixXd m = to_matrix(node);
  REQUIRE(m.rows() == 2);
  REQUIRE(m.cols() == 2);
  return m;
}

// Every entry within `rel` relative, or within `abs` absolute (for reference zeros, where a
// relative test is meaningless). Reports the entry, both values and the tolerances.
inline void check_close(const Eigen::MatrixXd& actual, const Eigen::MatrixXd& expected,
                        double rel, double abs) {
  REQUIRE(actual.rows() == expected.rows());
  REQUIRE(actual.cols() == expected.cols());
  for (Eigen::Index i = 0; i < expected.rows(); ++i) {
    for (Eigen::Index j = 0; j < expected.cols(); ++j) {
      // fmt "{}" prints the shortest round-trip form, so a failure is reproducible.
      const std::string actual_value = fmt::format("{}", actual(i, j));
      const std::string expected_value = fmt::format("{}", expected(i, j));
      CAPTURE(i, j, actual_value, expected_value, rel, abs);
      CHECK_THAT(actual(i, j), Catch::Matchers::WithinRel(expected(i, j), rel) ||
                                   Catch::Matchers::WithinAbs(expected(i, j), abs));
    }
  }
}

}  // namespace fdcmac::test
