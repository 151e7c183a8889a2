// The reduced fracture validation (libs/effects/validation/fracture_cases.hpp; the full cases run in
// `make -C pipelines/validation fracture`, docs/effects.md "Fracture validation"):
// - the single-edge-notched strip's notch, elastic: the energy it releases at a given traction
//   (W_notched - W_unnotched, W = f.u / 2 of the same end forces) against LEFM, (pi sigma^2 t / E')
//   int_0^a a' F(a'/W)^2 da' with the geometry factor of Gross, Srawley and Brown (Tada), 4000
//   discs, two packings. Tolerance: d ln W / d ln a (3.33 at a/W = 0.4) times the mean radius over
//   a, the notch tip being known to within a disc (between the last removed and the first kept
//   bond across the line): 11.6 % here. A lattice that released the notch's energy wrongly (a
//   wrong E', a notch not cut, a wrong geometry factor) would miss it by far more: the energy
//   grows as a^3.3.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "validation/fracture_cases.hpp"

namespace {
using namespace tbc;

TEST(FractureValidation, SentNotchReleasesTheLefmEnergyWithinTheNotchTipsDisc) {
  for (std::uint64_t seed : {31u, 32u}) {
    validation::SentOptions o;
    o.particles = 4000;
    o.seed = seed;
    o.fracture = false;
    const auto r = validation::sent_tension(o);
    std::cout << "SENT notch, seed " << seed << ": release " << r.release << " J (LEFM " << r.release_theory << " J, "
              << 100 * r.release_rel_error << " %, tolerance " << 100 * r.release_tolerance << " %), E' " << r.E << " Pa, "
              << r.notch_bonds << " bonds cut" << std::endl;
    ASSERT_GT(r.notch_bonds, 10u) << "the notch line should cut bonds";
    EXPECT_GT(r.release_tolerance, 0.05);
    EXPECT_LT(r.release_tolerance, 0.15);
    EXPECT_LT(std::abs(r.release_rel_error), r.release_tolerance);
  }
}

}  // namespace
