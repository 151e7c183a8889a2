// Calibration of the microscopic beam parameters (paper eq. 1-2): a numerical tensile test maps
// (E_mu, r_mu) to the macroscopic (E_M, nu_M) of a packing. The lattice is linear in E_mu, so
// nu_M depends on r_mu only and ln(E_mu / E_M) = Q(ln r_mu); P inverts nu_M(r_mu). P and Q are
// cubic polynomials fitted to sampled tensile tests and stored (JSON) with the packing statistics they
// hold for. A nu outside the sampled range is an InputError, never a clamp.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "tbc/core/packing.hpp"
#include "tbc/lattice/lattice.hpp"
#include "tbc/lattice/stress.hpp"

namespace tbc {

/// Result of one tensile test along x (left: symmetry ux = 0, one particle uy = 0; right: a
/// uniform traction sigma spread over the edge particles).
struct TensileResult {
  double E = 0;            ///< interior Zhou sigma_xx / interior eps_xx [Pa] (bulk modulus)
  double nu = 0;           ///< -eps_yy / eps_xx
  double eps_xx = 0, eps_yy = 0;
  double traction = 0;     ///< applied sigma [Pa]
  double interior_sxx = 0; ///< Omega-weighted Zhou stress of the interior particles [Pa]
  double strip_sxx = 0;    ///< the same over the full-height strip 3 mean radii in from left/right [Pa]
};

/// The particles at least `margin` (m) inside the domain box.
std::vector<std::int32_t> interior_particles(const Lattice& lat, double margin);

/// Implicit tensile test along x of a single-material lattice with traction `sigma` [Pa]. The strain
/// is the least-squares displacement gradient of the particles more than 3 mean radii inside; their
/// Zhou stress with `volume` over that strain is the interior modulus E.
TensileResult tensile_test(const Lattice& lat, double sigma = 1e6, ParticleVolume volume = kDefaultParticleVolume);

/// The fitted maps and what they hold for.
struct Calibration {
  std::vector<double> P;   ///< r_mu = sum_k P[k] nu^k
  std::vector<double> Q;   ///< ln(E_mu / E_M) = sum_k Q[k] (ln r_mu)^k
  double nu_min = 0, nu_max = 0;      ///< reachable (sampled) range of nu_M
  double r_mu_min = 0, r_mu_max = 0;  ///< sampled range of r_mu
  std::vector<double> samples_r_mu, samples_nu, samples_ratio;  ///< the tensile tests
  // Packing statistics the fit holds for:
  double packing_fraction = 0, coordination = 0, radius_spread = 0;
  std::int64_t particles = 0;
  std::uint64_t seed = 0;      ///< first seed; the packings used seeds seed .. seed + packings - 1
  std::int64_t packings = 1;   ///< samples averaged over this many packings
  std::string edges;  ///< "cut" or "walls"
};

/// Runs tensile tests at the given r_mu values on each packing (same statistics, different seeds),
/// averages nu and E_mu / E over the packings and fits P and Q (cubic polynomials).
Calibration calibrate(const std::vector<Packing>& packings, const std::vector<double>& r_mu_samples);

/// (E_mu, r_mu) for the macroscopic (E, nu); InputError if nu is outside [nu_min, nu_max].
MicroMaterial micro_from_macro(const Calibration& cal, double E, double nu, double density);

void write_calibration(const std::filesystem::path& path, const Calibration& cal);
Calibration read_calibration(const std::filesystem::path& path);

/// E_mu / E_M at r_mu from the fit Q.
double q_ratio(const Calibration& cal, double r_mu);

/// Evaluates sum_k c[k] x^k.
double polynomial(const std::vector<double>& c, double x);

}  // namespace tbc
