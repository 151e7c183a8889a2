// The "did you mean" suggestions (suggest.hpp) and the number formatting (format.hpp) that every
// reader and tool shares.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "tbc/core/format.hpp"
#include "tbc/core/suggest.hpp"

namespace {

TEST(Suggest, EditDistanceCountsInsertionsDeletionsAndSubstitutions) {
  EXPECT_EQ(tbc::edit_distance("", ""), 0u);
  EXPECT_EQ(tbc::edit_distance("kitten", "sitting"), 3u);  // two substitutions, one insertion
  EXPECT_EQ(tbc::edit_distance("nu", "nuu"), 1u);
  EXPECT_EQ(tbc::edit_distance("strian", "strain"), 2u);  // a swap is two edits
  EXPECT_EQ(tbc::edit_distance("", "abc"), 3u);
  EXPECT_EQ(tbc::edit_distance("E", "E"), 0u);
  EXPECT_EQ(tbc::edit_distance("norton_b", "norton_B"), 1u);  // case-sensitive
}

TEST(Suggest, ClosestMatchTakesTyposNotUnrelatedWords) {
  EXPECT_EQ(tbc::closest_match("tolerence", {"type", "tolerance", "safety"}), "tolerance");
  EXPECT_EQ(tbc::closest_match("zzzzzzzz", {"type", "tolerance"}), "");
  EXPECT_EQ(tbc::closest_match("bc", {"BC", "TGO", "TC"}), "BC");  // case-insensitive
  EXPECT_EQ(tbc::did_you_mean("every_step", {"every_steps", "every_minutes"}), "; did you mean 'every_steps'?");
  EXPECT_EQ(tbc::did_you_mean("xyz", {"every_steps"}), "");
  const std::vector<std::string> keys = {"E", "nu", "alpha", "norton_B", "norton_n", "creep_onset"};
  EXPECT_EQ(tbc::closest_match("Ee", keys), "E");
  EXPECT_EQ(tbc::closest_match("alpah", keys), "alpha");
  EXPECT_EQ(tbc::closest_match("norton_b", keys), "norton_B");  // case-insensitive match first
  EXPECT_EQ(tbc::closest_match("creep_onst", keys), "creep_onset");
  EXPECT_EQ(tbc::closest_match("density", keys), "");  // nothing close: no suggestion
  EXPECT_EQ(tbc::did_you_mean("nuu", keys), "; did you mean 'nu'?");
  EXPECT_EQ(tbc::join_names({"a", "b", "c"}), "a, b, c");
}

TEST(Format, SignificantDigitsAsPrintfG) {
  EXPECT_EQ(tbc::format_number(0.25), "0.25");
  EXPECT_EQ(tbc::format_number(1e-6), "1e-06");
  EXPECT_EQ(tbc::format_number(183e9), "1.83e+11");
  EXPECT_EQ(tbc::format_number(183e9, 12), "183000000000");
  EXPECT_EQ(tbc::format_number(1.0 / 3.0), "0.333333");
  EXPECT_EQ(tbc::format_number(1.0 / 3.0, 4), "0.3333");
  EXPECT_EQ(tbc::format_number(6.0767e-9, 10), "6.0767e-09");
  EXPECT_EQ(tbc::format_number(std::numeric_limits<double>::infinity()), "inf");
  EXPECT_EQ(tbc::format_number(std::nan("")), "nan");
}

}  // namespace
