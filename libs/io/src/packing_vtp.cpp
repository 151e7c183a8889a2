// ParaView view of a packing: particles as points (radius, layer, boundary flags, purity),
// bonds as line cells (interface flag). Open in ParaView, pick "Point Gaussian", scale by radius.
#include "tbc/core/atomic_file.hpp"
#include "tbc/core/errors.hpp"
#include "tbc/io/packing_io.hpp"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFloatArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>
#include <vtkXMLPolyDataWriter.h>

namespace tbc {

void write_packing_vtp(const std::filesystem::path& path, const Packing& p) {
  const auto n = static_cast<vtkIdType>(p.particles());
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(n);
  vtkNew<vtkDoubleArray> radius;
  radius->SetName("radius");
  radius->SetNumberOfValues(n);
  vtkNew<vtkUnsignedCharArray> layer;
  layer->SetName("layer");
  layer->SetNumberOfValues(n);
  vtkNew<vtkUnsignedCharArray> boundary;  // bit flags: 1 left, 2 right, 4 bottom, 8 top
  boundary->SetName("boundary_flags");
  boundary->SetNumberOfValues(n);
  for (vtkIdType i = 0; i < n; ++i) {
    points->SetPoint(i, p.x[i], p.y[i], 0.0);
    radius->SetValue(i, p.radius[i]);
    layer->SetValue(i, p.layer[i]);
    boundary->SetValue(i, 0);
  }
  for (std::size_t s = 0; s < kBoundarySetNames.size(); ++s) {
    auto it = p.boundary.find(kBoundarySetNames[s]);
    if (it == p.boundary.end()) continue;
    for (auto id : it->second) boundary->SetValue(id, boundary->GetValue(id) | (1u << s));
  }
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkUnsignedCharArray> interface;
  interface->SetName("interface");
  for (std::size_t b = 0; b < p.bonds(); ++b) {
    vtkIdType ends[2] = {p.bond_i[b], p.bond_j[b]};
    lines->InsertNextCell(2, ends);
    interface->InsertNextValue(p.bond_interface[b]);
  }
  vtkNew<vtkPolyData> poly;
  poly->SetPoints(points);
  poly->SetLines(lines);
  poly->GetPointData()->AddArray(radius);
  poly->GetPointData()->AddArray(layer);
  poly->GetPointData()->AddArray(boundary);
  if (!p.label_purity.empty()) {
    vtkNew<vtkFloatArray> purity;
    purity->SetName("label_purity");
    purity->SetNumberOfValues(n);
    for (vtkIdType i = 0; i < n; ++i) purity->SetValue(i, p.label_purity[i]);
    poly->GetPointData()->AddArray(purity);
  }
  poly->GetCellData()->AddArray(interface);
  write_file_atomic(path, [&](const std::filesystem::path& tmp) {
    vtkNew<vtkXMLPolyDataWriter> writer;
    writer->SetFileName(tmp.c_str());
    writer->SetInputData(poly);
    writer->SetDataModeToAppended();
    writer->SetCompressorTypeToZLib();
    if (writer->Write() != 1) throw IoError(path.string() + ": VTK writer failed");
  });
}

}  // namespace tbc
