// post fem-table (issue 18): the per-configuration worst ratio and every probe's signed difference
// on the point's FEM scale, read from synthetic report JSONs whose values are chosen by hand.
#include <gtest/gtest.h>

#include "tbc/core/errors.hpp"
#include "tbc/post/fem_table.hpp"

namespace {
using nlohmann::json;

json probe(double diff_xx, double diff_yy, double fem_xx, double fem_yy) {
  return {{"fem", {{"sigma_xx", fem_xx}, {"sigma_yy", fem_yy}}}, {"diff", {{"sigma_xx", diff_xx}, {"sigma_yy", diff_yy}}}};
}

// Two probes at A and D; the worst entries are as post report writes them (fem_worst).
json report(double p1_diff_at_A) {
  json r;
  r["points"]["D"]["time"] = 36600.0;
  r["points"]["A"]["time"] = 300.0;
  r["run"] = {{"particles_requested", 4000}, {"creep_stress", "zhou"}};
  r["fem"]["plane"] = "stress";
  r["fem"]["creep"] = true;
  r["fem"]["probes"]["P1"]["A"] = probe(p1_diff_at_A, 1e6, -100e6, 200e6);
  r["fem"]["probes"]["P2"]["A"] = probe(-4e6, 0, 50e6, -20e6);
  r["fem"]["probes"]["P1"]["D"] = probe(3e6, -2e6, 100e6, 10e6);
  r["fem"]["probes"]["P2"]["D"] = probe(0.5e6, 1e6, 10e6, 10e6);
  r["fem"]["worst"]["A"] = {{"largest_diff", std::abs(p1_diff_at_A)}, {"at", "P1 sigma_xx"}, {"fem_scale", 200e6}, {"scale_from", "A"},
                            {"ratio", std::abs(p1_diff_at_A) / 200e6}};
  r["fem"]["worst"]["D"] = {{"largest_diff", 3e6}, {"at", "P1 sigma_xx"}, {"fem_scale", 100e6}, {"scale_from", "D"}, {"ratio", 0.03}};
  return r;
}

TEST(FemTable, GathersWorstRatiosAndSignedProbeDifferencesInTimeOrder) {
  const json t = tbc::post::fem_table_json({{"elastic", report(-2e6)}, {"creep", report(20e6)}}, {"e.json", "c.json"});
  ASSERT_EQ(t["cases"].size(), 2u);
  const json& creep = t["cases"][1];
  EXPECT_EQ(creep["name"], "creep");
  EXPECT_EQ(creep["configuration"]["plane"], "stress");
  EXPECT_EQ(creep["configuration"]["particles_requested"], 4000);
  ASSERT_EQ(creep["points"].size(), 2u);
  EXPECT_EQ(creep["points"][0]["point"], "A");  // by time, not by key
  EXPECT_NEAR(creep["points"][0]["ratio"].get<double>(), 0.1, 1e-15);
  EXPECT_NEAR(creep["points"][0]["probes"]["P2"]["sigma_xx"].get<double>(), -0.02, 1e-15);
  EXPECT_NEAR(creep["points"][1]["probes"]["P1"]["sigma_yy"].get<double>(), -0.02, 1e-15);
  EXPECT_NEAR(t["worst"]["ratio"].get<double>(), 0.1, 1e-15);
  EXPECT_EQ(t["worst"]["at"], "creep A P1 sigma_xx");
  // Entries: elastic A 1 %, D 3 %; creep A 10 %, D 3 %: 3 within 5 %, 3 within 3 % (3 % is the goal).
  EXPECT_EQ(t["entries"], 4);
  EXPECT_EQ(t["within_bound"], 3);
  EXPECT_EQ(t["within_goal"], 3);
  const std::string md = tbc::post::fem_table_markdown(t);
  EXPECT_NE(md.find("| creep | stress | true | A | 10.0 % | P1 sigma_xx | 200 (A) | no |"), std::string::npos) << md;
  EXPECT_NE(md.find("| P2 | -2.0 | +0.0 | +0.5 | +1.0 |"), std::string::npos) << md;
}

TEST(FemTable, RefusesAReportWithoutItsFemBlockNamingTheFile) {
  json r = report(1e6);
  r.erase("fem");
  try {
    tbc::post::fem_table_json({{"elastic", r}}, {"out/e/report.json"});
    FAIL() << "expected InputError";
  } catch (const tbc::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("out/e/report.json"), std::string::npos) << e.what();
  }
}

}  // namespace
