// The ParaView view of a packing, read back with VTK's own XML reader.
#include <gtest/gtest.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include <filesystem>

#include "tbc/io/packing_io.hpp"

TEST(PackingVtp, ReaderSeesParticlesBondsAndArrays) {
  tbc::Packing p;
  p.x = {0.0, 1e-6, 2e-6};
  p.y = {0.0, 0.5e-6, 0.0};
  p.radius = {4e-7, 5e-7, 6e-7};
  p.layer = {1, 2, 2};
  p.bond_i = {0, 1};
  p.bond_j = {1, 2};
  p.bond_interface = {1, 0};
  p.boundary["left"] = {0};
  p.boundary["right"] = {2};
  p.boundary["bottom"] = {0, 2};
  p.boundary["top"] = {1};
  const auto path = std::filesystem::temp_directory_path() / ("tbc_vtp_" + std::to_string(::getpid()) + ".vtp");
  tbc::write_packing_vtp(path, p);
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkPolyData* poly = reader->GetOutput();
  ASSERT_EQ(poly->GetNumberOfPoints(), 3);
  ASSERT_EQ(poly->GetNumberOfLines(), 2);
  double pt[3];
  poly->GetPoint(1, pt);
  EXPECT_DOUBLE_EQ(pt[0], 1e-6);
  EXPECT_DOUBLE_EQ(pt[1], 0.5e-6);
  auto* radius = poly->GetPointData()->GetArray("radius");
  ASSERT_NE(radius, nullptr);
  EXPECT_DOUBLE_EQ(radius->GetTuple1(2), 6e-7);
  auto* flags = poly->GetPointData()->GetArray("boundary_flags");
  ASSERT_NE(flags, nullptr);
  EXPECT_EQ(flags->GetTuple1(0), 1 + 4);  // left + bottom
  EXPECT_EQ(flags->GetTuple1(1), 8);      // top
  auto* interface = poly->GetCellData()->GetArray("interface");
  ASSERT_NE(interface, nullptr);
  EXPECT_EQ(interface->GetTuple1(0), 1);
  EXPECT_EQ(interface->GetTuple1(1), 0);
  std::filesystem::remove(path);
}
