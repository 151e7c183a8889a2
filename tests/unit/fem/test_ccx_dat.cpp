// The CalculiX .dat parser against a checked-in sample (tests/unit/fem/data/sample_p1.dat, cut
// from a run of the coarse reference cell), and the probe interpolation on synthetic fields.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "tbc/core/errors.hpp"
#include "tbc/fem/ccx_dat.hpp"
#include "tbc/fem/probes.hpp"

namespace {

const std::string kSample = std::string(TBC_SOURCE_DIR) + "/tests/unit/fem/data/sample_p1.dat";

TEST(FemCcxDat, ParsesTheSample) {
  const auto dat = tbc::fem::read_ccx_dat(kSample);
  ASSERT_EQ(dat.blocks.size(), 5u);  // S, COORD, U at 15 s; S, COORD at 30 s
  const auto s = dat.find("S", "PROBE_P1");
  ASSERT_EQ(s.size(), 2u);
  EXPECT_DOUBLE_EQ(s[0]->time, 15.0);
  EXPECT_DOUBLE_EQ(s[1]->time, 30.0);
  ASSERT_EQ(s[0]->rows.size(), 8u);  // 8 integration points of one expanded C3D20R
  EXPECT_EQ(s[0]->rows[0].size(), 8u);
  EXPECT_DOUBLE_EQ(s[0]->rows[0][0], 181);
  EXPECT_DOUBLE_EQ(s[0]->rows[0][2], -6.778560);
  EXPECT_DOUBLE_EQ(s[0]->rows[0][4], 5.547911e-102);  // Fortran's "5.547911-102" (no E) repaired
  const auto u = dat.find("U", "MONITOR");
  ASSERT_EQ(u.size(), 1u);
  ASSERT_EQ(u[0]->rows.size(), 3u);
  EXPECT_DOUBLE_EQ(u[0]->rows[1][2], 1.729982e-02);
  const auto c = dat.find("COORD", "PROBE_P1");
  ASSERT_EQ(c.size(), 2u);
  EXPECT_DOUBLE_EQ(c[0]->rows[0][3], 1.993458e+01);
}

TEST(FemCcxDat, MalformedInputNamesTheLine) {
  try {
    tbc::fem::parse_ccx_dat("\n stresses (elem) for set A and time  0.1E+01\n\n 1 2 3.0x\n", "bad.dat");
    FAIL() << "no error";
  } catch (const tbc::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.dat:4: malformed row: 1 2 3.0x"), std::string::npos) << e.what();
  }
  EXPECT_THROW(tbc::fem::parse_ccx_dat(" 1 2 3\n", "x.dat"), tbc::InputError);  // numbers outside a block
  EXPECT_THROW(tbc::fem::read_ccx_dat("/nonexistent.dat"), tbc::IoError);
}

/// A synthetic .dat: one element with integration points on a 2x2 (or 3x3) grid repeated at two
/// z levels, stresses from f(x, y), in deck units (um, MPa).
std::string synthetic(int n, double (*f)(double, double)) {
  std::ostringstream o;
  o.precision(17);
  const std::vector<double> g2 = {-0.57735, 0.57735}, g3 = {-0.774597, 0.0, 0.774597};
  const auto& g = n == 2 ? g2 : g3;
  std::vector<std::array<double, 2>> pts;
  for (double z : {-1.0, 1.0})
    for (double v : g)
      for (double u : g) pts.push_back({10 + 0.5 * u + 0.0 * z, 20 + 0.25 * v});
  o << "\n stresses (elem, integ.pnt.,sxx,syy,szz,sxy,sxz,syz) for set PROBE_Q and time  0.1000000E+03\n\n";
  for (std::size_t i = 0; i < pts.size(); ++i)
    o << " 7 " << i + 1 << " " << f(pts[i][0], pts[i][1]) << " " << 2 * f(pts[i][0], pts[i][1]) << " 0 " << -f(pts[i][0], pts[i][1])
      << " 0 0\n";
  o << "\n global coordinates (elem, integ.pnt.,x,y,z) for set PROBE_Q and time  0.1000000E+03\n\n";
  for (std::size_t i = 0; i < pts.size(); ++i) o << " 7 " << i + 1 << " " << pts[i][0] << " " << pts[i][1] << " " << (i < pts.size() / 2 ? -0.01 : 0.01) << "\n";
  return o.str();
}

TEST(FemProbes, InterpolationReproducesBilinearAndBiquadraticFields) {
  // Probe at (10.3, 20.1) um, inside the element, off the Gauss points. Deck units: um and MPa.
  const std::vector<tbc::fem::Probe> q = {{"Q", 10.3e-6, 20.1e-6}};
  auto bilinear = [](double x, double y) { return 3 + 2 * x - y + 0.5 * x * y; };
  auto h2 = tbc::fem::probe_histories(tbc::fem::parse_ccx_dat(synthetic(2, bilinear), "s.dat"), q);
  ASSERT_EQ(h2.size(), 1u);
  ASSERT_EQ(h2[0].time.size(), 1u);
  // A bilinear field through 2x2 points is reproduced exactly (1e-9 relative: the 6-digit
  // coordinates are used consistently, only rounding remains); MPa -> Pa.
  const double want = bilinear(10.3, 20.1) * 1e6;
  EXPECT_NEAR(h2[0].sxx[0], want, std::abs(want) * 1e-9);
  EXPECT_NEAR(h2[0].syy[0], 2 * want, std::abs(want) * 1e-9);
  EXPECT_NEAR(h2[0].sxy[0], -want, std::abs(want) * 1e-9);
  EXPECT_NEAR(h2[0].von_mises[0], tbc::fem::von_mises(want, 2 * want, 0, -want), std::abs(want) * 1e-9);
  auto quad = [](double x, double y) { return 1 + x * x - 0.3 * y * y + x * y; };
  auto h3 = tbc::fem::probe_histories(tbc::fem::parse_ccx_dat(synthetic(3, quad), "s.dat"), q);
  const double want3 = quad(10.3, 20.1) * 1e6;
  EXPECT_NEAR(h3[0].sxx[0], want3, std::abs(want3) * 1e-9);  // biquadratic through 3x3: exact
  // A probe outside its element is refused.
  EXPECT_THROW(tbc::fem::probe_histories(tbc::fem::parse_ccx_dat(synthetic(2, bilinear), "s.dat"), {{"Q", 14e-6, 20.1e-6}}),
               tbc::InputError);
  EXPECT_THROW(tbc::fem::probe_histories(tbc::fem::parse_ccx_dat(synthetic(2, bilinear), "s.dat"), {{"R", 10e-6, 20e-6}}),
               tbc::InputError);  // no set PROBE_R
}

TEST(FemProbes, ConvergenceTable) {
  auto run = [](double h, double sxx_p, double sxx_q) {
    nlohmann::json p = {{"sigma_xx", sxx_p}, {"sigma_yy", 0.0}, {"sigma_xy", 0.0}, {"von_mises", std::abs(sxx_p)}};
    nlohmann::json q = {{"sigma_xx", sxx_q}, {"sigma_yy", 0.0}, {"sigma_xy", 0.0}, {"von_mises", std::abs(sxx_q)}};
    // The other keys of a real probe object (x, y are one-letter too) must be skipped.
    return nlohmann::json{{"model", {{"element_size", h}}},
                          {"probes", {{"P", {{"A", p}, {"x", 0.0}, {"y", 1e-6}, {"elements", 1}, {"history", {{"sigma_xx", {1.0, 2.0}}}}}}, {"Q", {{"A", q}, {"x", 0.0}}}}}};
  };
  // Given out of order: sorted coarse to fine. P: 110 -> 101 -> 100 MPa; Q ~ 0 (below the floor).
  const auto c = tbc::fem::convergence_json({run(5e-7, 101e6, 2.0), run(1e-6, 110e6, 1.0), run(2.5e-7, 100e6, 3.0)});
  ASSERT_EQ(c["element_sizes"].size(), 3u);
  EXPECT_DOUBLE_EQ(c["element_sizes"][0].get<double>(), 1e-6);
  // |101 - 110| / 101 and |100 - 101| / 100 (rounding only: 1e-12).
  EXPECT_NEAR(c["pairs"][0]["probes"]["P"]["A"]["sigma_xx"].get<double>(), 9.0 / 101.0, 1e-12);
  EXPECT_NEAR(c["finest_pair_max_rel_change"]["A"].get<double>(), 0.01, 1e-12);
  EXPECT_NEAR(c["finest_pair_max_change_over_von_mises"]["A"].get<double>(), 0.01, 1e-12);  // vm = |sxx| here
  // Q changes by 1 Pa against a floor of 1e-3 * 100 MPa: 1e-5.
  EXPECT_NEAR(c["pairs"][1]["probes"]["Q"]["A"]["sigma_xx"].get<double>(), 1.0 / 1e5, 1e-12);
  EXPECT_THROW(tbc::fem::convergence_json({run(1e-6, 1.0, 1.0)}), tbc::InputError);
}

TEST(FemProbes, VonMises) {
  // Uniaxial: |s|; pure shear: sqrt(3) tau (exact up to rounding, 1e-12 relative).
  EXPECT_NEAR(tbc::fem::von_mises(100, 0, 0, 0), 100, 1e-10);
  EXPECT_NEAR(tbc::fem::von_mises(0, 0, 0, 10), 10 * std::sqrt(3.0), 1e-10);
  EXPECT_NEAR(tbc::fem::von_mises(50, 50, 50, 0), 0, 1e-10);
}

}  // namespace
