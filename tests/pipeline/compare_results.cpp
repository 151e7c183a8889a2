// compare_results A.h5 B.h5 [--tolerance X]: every frame's time, temperature and load factor, every
// per-particle and per-bond field, the layer labels and every probe series of two results files.
// Tolerance 0 (the default) asks for bit-identical values (NaN equal to NaN of the same bits).
// compare_results --readable FILE...: each file opens as a results file and all its arrays read.
// Prints the largest difference per field; exit 0 when all are within the tolerance, 1 otherwise.
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

#include "tbc/core/errors.hpp"
#include "tbc/io/results_io.hpp"

namespace {

double worst = 0;
int mismatches = 0;

void compare(const std::string& what, const std::vector<double>& a, const std::vector<double>& b, double tol) {
  if (a.size() != b.size()) {
    std::printf("%s: %zu against %zu values\n", what.c_str(), a.size(), b.size());
    ++mismatches;
    return;
  }
  double d = 0;
  bool same_bits = a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
  for (std::size_t k = 0; k < a.size(); ++k) d = std::max(d, std::abs(a[k] - b[k]));
  worst = std::max(worst, d);
  if (tol == 0 ? !same_bits : !(d <= tol)) {
    std::printf("%s: largest difference %.3e%s\n", what.c_str(), d, same_bits ? "" : " (bits differ)");
    ++mismatches;
  }
}

/// --readable FILE...: each opens as a results file and every array of every frame reads back.
int readable(int argc, char** argv) {
  for (int k = 2; k < argc; ++k) {
    const tbc::ResultsFile f(argv[k]);
    for (std::size_t q = 0; q < f.frames(); ++q) {
      for (const auto& name : f.fields(q)) (void)f.read_field(q, name);
      for (const auto& name : f.bond_fields(q)) (void)f.read_bond_field(q, name);
    }
  }
  std::printf("%d files readable\n", argc - 2);
  return 0;
}

int body(int argc, char** argv) {
  if (argc >= 2 && std::string(argv[1]) == "--readable") return readable(argc, argv);
  if (argc != 3 && !(argc == 5 && std::string(argv[3]) == "--tolerance")) {
    std::fprintf(stderr, "usage: compare_results A.h5 B.h5 [--tolerance X]\n");
    return 2;
  }
  const double tol = argc == 5 ? std::stod(argv[4]) : 0.0;
  const tbc::ResultsFile A(argv[1]), B(argv[2]);
  if (A.frames() != B.frames()) {
    std::printf("frames: %zu against %zu\n", A.frames(), B.frames());
    return 1;
  }
  compare("particles x", A.particles().x, B.particles().x, tol);
  for (std::size_t k = 0; k < A.frames(); ++k) {
    const std::string f = "frame " + std::to_string(k);
    compare(f + " time", {A.frame_info(k).time, A.frame_info(k).load_factor, A.frame_info(k).temperature.value_or(0)},
            {B.frame_info(k).time, B.frame_info(k).load_factor, B.frame_info(k).temperature.value_or(0)}, tol);
    if (A.fields(k) != B.fields(k) || A.bond_fields(k) != B.bond_fields(k)) {
      std::printf("%s: the two files hold different fields\n", f.c_str());
      ++mismatches;
      continue;
    }
    for (const auto& name : A.fields(k)) compare(f + " " + name, A.read_field(k, name), B.read_field(k, name), tol);
    for (const auto& name : A.bond_fields(k)) compare(f + " " + name, A.read_bond_field(k, name), B.read_bond_field(k, name), tol);
    if (A.layer(k) != B.layer(k)) {
      std::printf("%s: layer labels differ\n", f.c_str());
      ++mismatches;
    }
  }
  if (A.probe_names() != B.probe_names()) {
    std::printf("probes differ in name\n");
    return 1;
  }
  for (const auto& p : A.probe_names()) {
    const auto pa = A.read_probe(p), pb = B.read_probe(p);
    for (const auto& [s, v] : pa.series) {
      const auto it = pb.series.find(s);
      if (it == pb.series.end()) {
        std::printf("probe %s: series %s only in the first file\n", p.c_str(), s.c_str());
        ++mismatches;
      } else {
        compare("probe " + p + " " + s, v, it->second, tol);
      }
    }
  }
  std::printf("%zu frames compared: %s (largest difference %.3e, tolerance %g%s)\n", A.frames(),
              mismatches ? "DIFFERENT" : "equal", worst, tol, tol == 0 ? ": bit-identical" : "");
  return mismatches ? 1 : 0;
}

}  // namespace

int main(int argc, char** argv) { return tbc::run_tool("compare_results", body, argc, argv); }
