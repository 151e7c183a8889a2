// The .vtp/.pvd export read back with VTK's own XML readers: every array equals the HDF5 values
// (exactly: float64 both ways), the stress tensor is 3x3 with zz = 0, times match the frames.
#include <gtest/gtest.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "post_test_util.hpp"
#include "tbc/core/errors.hpp"
#include "tbc/core/packing.hpp"
#include "tbc/io/packing_io.hpp"
#include "tbc/post/vtk_frames.hpp"

namespace {
using namespace tbc::post;
using tbc::post::test::scratch;

tbc::Packing grid_packing(const tbc::ResultsParticles& rp, int nx) {
  tbc::Packing p;
  p.x = rp.x, p.y = rp.y, p.radius = rp.radius, p.layer = rp.layer;
  const int n = int(rp.size());
  for (int i = 0; i < n; ++i) {
    if ((i + 1) % nx) p.bond_i.push_back(i), p.bond_j.push_back(i + 1), p.bond_interface.push_back(p.layer[i] != p.layer[i + 1]);
    if (i + nx < n) p.bond_i.push_back(i), p.bond_j.push_back(i + nx), p.bond_interface.push_back(p.layer[i] != p.layer[i + nx]);
  }
  for (int i = 0; i < n; ++i) {
    if (i % nx == 0) p.boundary["left"].push_back(i);
    if (i % nx == nx - 1) p.boundary["right"].push_back(i);
    if (i < nx) p.boundary["bottom"].push_back(i);
    if (i >= n - nx) p.boundary["top"].push_back(i);
  }
  return p;
}

// Line c joins bond c's ends; interface, material and layer_pair follow the frame's layers.
void expect_bond_lines(vtkPolyData* poly, const tbc::Packing& pk, const std::vector<std::uint8_t>& layer) {
  auto* cd = poly->GetCellData();
  vtkDataArray *iface = cd->GetArray("interface"), *material = cd->GetArray("material"), *pair = cd->GetArray("layer_pair");
  ASSERT_TRUE(iface && material && pair);
  vtkCellArray* lines = poly->GetLines();
  vtkIdType npts = 0;
  const vtkIdType* ids = nullptr;
  lines->InitTraversal();
  std::size_t interfaces = 0;
  for (std::size_t b = 0; b < pk.bonds(); ++b) {
    ASSERT_TRUE(lines->GetNextCell(npts, ids));
    ASSERT_EQ(npts, 2);
    ASSERT_EQ(ids[0], vtkIdType(pk.bond_i[b]));
    ASSERT_EQ(ids[1], vtkIdType(pk.bond_j[b]));
    const int li = layer[pk.bond_i[b]], lj = layer[pk.bond_j[b]];
    const auto c = vtkIdType(b);
    ASSERT_EQ(iface->GetComponent(c, 0), double(li != lj));
    ASSERT_EQ(material->GetComponent(c, 0), li == lj ? double(li) : 0.0);
    ASSERT_EQ(pair->GetComponent(c, 0), double(10 * std::min(li, lj) + std::max(li, lj)));
    interfaces += li != lj;
  }
  EXPECT_GT(interfaces, 0u);  // the grid has BC-TGO and TGO-TC bonds
}

TEST(PostVtk, ReadBackEqualsResults) {
  const auto h5 = scratch("vtk.h5");
  const std::size_t bonds = 5 * 9 + 6 * 8;  // of grid_packing(6 x 9)
  tbc::post::test::write_grid_results(h5, 6, 9, {0.0, 300.0, 600.0}, true, bonds);
  const tbc::ResultsFile res(h5);
  const tbc::Packing pk = grid_packing(res.particles(), 6);
  VtkOptions opt;
  opt.packing = &pk;
  const auto pvd = scratch("run.pvd");
  const auto files = write_time_series(pvd, res, opt);
  ASSERT_EQ(files.size(), 3u);
  ASSERT_EQ(pk.bonds(), bonds);
  // The .pvd lists the physical times and the files beside it.
  std::ifstream in(pvd);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_NE(text.str().find("timestep=\"300\" group=\"\" part=\"0\" file=\"run_0001.vtp\""), std::string::npos) << text.str();
  for (std::size_t k = 0; k < 3; ++k) {
    vtkNew<vtkXMLPolyDataReader> r;
    r->SetFileName(files[k].c_str());
    r->Update();
    vtkPolyData* poly = r->GetOutput();
    ASSERT_EQ(poly->GetNumberOfPoints(), vtkIdType(res.particles().size()));
    ASSERT_EQ(poly->GetNumberOfLines(), vtkIdType(pk.bonds()));
    auto* pd = poly->GetPointData();
    const auto sxx = res.read_field(k, "sxx"), syy = res.read_field(k, "syy"), sxy = res.read_field(k, "sxy");
    const auto ux = res.read_field(k, "ux"), vm = res.read_field(k, "von_mises"), ce = res.read_field(k, "creep_eq");
    vtkDataArray* stress = pd->GetArray("stress");
    vtkDataArray* disp = pd->GetArray("displacement");
    ASSERT_TRUE(stress && disp && pd->GetArray("von_mises") && pd->GetArray("creep_eq") && pd->GetArray("s1") &&
                pd->GetArray("radius") && pd->GetArray("layer") && pd->GetArray("boundary_flags") && pd->GetArray("theta"));
    ASSERT_EQ(stress->GetNumberOfComponents(), 9);
    for (vtkIdType i = 0; i < poly->GetNumberOfPoints(); ++i) {
      double xyz[3];
      poly->GetPoint(i, xyz);
      // Exact: float64 in HDF5, float64 in the .vtp (tolerance 0).
      ASSERT_EQ(xyz[0], res.particles().x[i]);
      ASSERT_EQ(stress->GetComponent(i, 0), sxx[i]);
      ASSERT_EQ(stress->GetComponent(i, 1), sxy[i]);
      ASSERT_EQ(stress->GetComponent(i, 3), sxy[i]);
      ASSERT_EQ(stress->GetComponent(i, 4), syy[i]);
      ASSERT_EQ(stress->GetComponent(i, 8), 0.0);  // plane stress
      ASSERT_EQ(disp->GetComponent(i, 0), ux[i]);
      ASSERT_EQ(pd->GetArray("von_mises")->GetComponent(i, 0), vm[i]);
      ASSERT_EQ(pd->GetArray("creep_eq")->GetComponent(i, 0), ce[i]);
      ASSERT_EQ(pd->GetArray("layer")->GetComponent(i, 0), res.particles().layer[i]);
      // s1 >= s2 and s1 + s2 = sxx + syy (1e-9 relative, round-off).
      const double s1 = pd->GetArray("s1")->GetComponent(i, 0), s2 = pd->GetArray("s2")->GetComponent(i, 0);
      ASSERT_GE(s1, s2);
      ASSERT_NEAR(s1 + s2, sxx[i] + syy[i], 1e-9 * (std::abs(s1) + std::abs(s2) + 1));
    }
    // Corner particle 0 is left and bottom: flags 1 | 4.
    EXPECT_EQ(pd->GetArray("boundary_flags")->GetComponent(0, 0), 5.0);
    vtkDataArray* t = poly->GetFieldData()->GetArray("time");
    ASSERT_TRUE(t);
    EXPECT_EQ(t->GetComponent(0, 0), res.frame_info(k).time);
    ASSERT_TRUE(poly->GetFieldData()->GetArray("temperature"));
    EXPECT_EQ(poly->GetFieldData()->GetArray("temperature")->GetComponent(0, 0), *res.frame_info(k).temperature);
    std::size_t interfaces = 0;
    for (auto b : pk.bond_interface) interfaces += b;
    double read_interfaces = 0;
    for (vtkIdType c = 0; c < poly->GetNumberOfLines(); ++c) read_interfaces += poly->GetCellData()->GetArray("interface")->GetComponent(c, 0);
    EXPECT_EQ(read_interfaces, double(interfaces));
    // Per-bond fields as cell arrays, exact, in the packing's bond order (line c joins bond c's ends).
    ASSERT_EQ(res.bond_fields(k), (std::vector<std::string>{"bond_axial_force", "bond_moment", "bond_shear_force"}));
    for (const char* name : {"bond_axial_force", "bond_shear_force", "bond_moment"}) {
      vtkDataArray* a = poly->GetCellData()->GetArray(name);
      ASSERT_TRUE(a) << name;
      ASSERT_EQ(a->GetNumberOfTuples(), vtkIdType(bonds)) << name;
      const auto ref = res.read_bond_field(k, name);
      for (vtkIdType c = 0; c < poly->GetNumberOfLines(); ++c) ASSERT_EQ(a->GetComponent(c, 0), ref[c]) << name << " bond " << c;
    }
    expect_bond_lines(poly, pk, res.layer(k));
  }
}

TEST(PostVtk, NoBondFieldsGivesLinesWithoutForces) {
  const auto h5 = scratch("vtk_nobf.h5");
  tbc::post::test::write_grid_results(h5, 5, 6, {0.0, 300.0});  // no per-bond fields (a run without [output] bond_fields)
  const tbc::ResultsFile res(h5);
  ASSERT_TRUE(res.bond_fields(1).empty());
  const tbc::Packing pk = grid_packing(res.particles(), 5);
  VtkOptions opt;
  opt.packing = &pk;
  const auto out = scratch("nobf.vtp");
  write_frame_vtp(out, res, 1, opt);
  vtkNew<vtkXMLPolyDataReader> r;
  r->SetFileName(out.c_str());
  r->Update();
  vtkPolyData* poly = r->GetOutput();
  ASSERT_EQ(poly->GetNumberOfLines(), vtkIdType(pk.bonds()));
  auto* cd = poly->GetCellData();
  EXPECT_EQ(cd->GetNumberOfArrays(), 3);  // interface, material, layer_pair; no forces
  for (const char* name : {"bond_axial_force", "bond_shear_force", "bond_moment"}) EXPECT_FALSE(cd->GetArray(name)) << name;
  expect_bond_lines(poly, pk, res.layer(1));
}

TEST(PostVtk, BondFieldOfAnotherPackingIsAnInputError) {
  const auto h5 = scratch("vtk_bf_bad.h5");
  tbc::post::test::write_grid_results(h5, 4, 4, {0.0}, false, 7);  // 7 values per bond field, the packing has 24 bonds
  const tbc::ResultsFile res(h5);
  const tbc::Packing pk = grid_packing(res.particles(), 4);
  VtkOptions opt;
  opt.packing = &pk;
  const auto out = scratch("bf_bad.vtp");
  const std::string msg = tbc::post::test::message_of([&] { write_frame_vtp(out, res, 0, opt); });
  EXPECT_NE(msg.find("vtk_bf_bad.h5: frame 0 bond field 'bond_axial_force' has 7 values, but --packing has 24 bonds"), std::string::npos) << msg;
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(PostVtk, WrongPackingIsAnInputError) {
  const auto h5 = scratch("vtk_bad.h5");
  tbc::post::test::write_grid_results(h5, 4, 4, {0.0});
  const tbc::ResultsFile res(h5);
  tbc::Packing pk = grid_packing(tbc::post::test::grid_particles(3, 3), 3);
  VtkOptions opt;
  opt.packing = &pk;
  const auto out = scratch("bad.vtp");
  EXPECT_NE(tbc::post::test::message_of([&] { write_frame_vtp(out, res, 0, opt); }).find("not the packing of this run"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(out));
}

// Writes the inputs of the CLI case vtk_bond_field_length (tests/cli/post.cases): a 3 x 3 grid
// packing (12 bonds) and a results file of the same particles whose bond fields hold 5 values.
//   build-post/bin/test_post --gtest_also_run_disabled_tests --gtest_filter='*WriteBondCliInputs*'
TEST(PostVtk, DISABLED_WriteBondCliInputs) {
  const auto dir = std::filesystem::path(TBC_SOURCE_DIR) / "tests/cli/inputs";
  tbc::post::test::write_grid_results(dir / "post_bonds_results.h5", 3, 3, {0.0, 300.0}, false, 5);
  tbc::Packing pk = grid_packing(tbc::post::test::grid_particles(3, 3), 3);
  pk.domain.kind = "rectangle", pk.domain.x_max = 3e-6, pk.domain.y_max = 3e-6, pk.domain.material_area = 9e-12;
  tbc::write_packing(dir / "post_bonds_packing.h5", pk);
}

}  // namespace
