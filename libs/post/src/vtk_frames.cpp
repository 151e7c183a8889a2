// .vtp per frame and .pvd time series (VTK XML writers, appended binary, zlib).
// The stress goes out as a 9-component array so that ParaView's tensor filters see a 3x3 tensor.
#include "tbc/post/vtk_frames.hpp"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>
#include <vtkXMLPolyDataWriter.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <set>
#include <sstream>

#include "tbc/core/atomic_file.hpp"
#include "tbc/core/errors.hpp"
#include "tbc/post/fields.hpp"
#include "tbc/post/halo.hpp"

namespace tbc::post {
namespace {

vtkNew<vtkDoubleArray> scalar_array(const char* name, const std::vector<double>& v) {
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->SetNumberOfValues(vtkIdType(v.size()));
  for (std::size_t i = 0; i < v.size(); ++i) a->SetValue(vtkIdType(i), v[i]);
  return a;
}

void add_field_data(vtkPolyData* poly, const char* name, double value) {
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->SetNumberOfValues(1);
  a->SetValue(0, value);
  poly->GetFieldData()->AddArray(a);
}

}  // namespace

// ---
void write_frame_vtp(const std::filesystem::path& path, const ResultsFile& res, std::size_t k, const VtkOptions& opt) {
  const ResultsParticles& pp = res.particles();
  const auto n = vtkIdType(pp.size());
  const Packing* pk = opt.packing;
  if (pk && pk->particles() != pp.size())
    throw InputError("--packing: " + std::to_string(pk->particles()) + " particles, but " + res.path().string() + " has " +
                     std::to_string(pp.size()) + ": not the packing of this run");
  const FrameInfo& info = res.frame_info(k);
  const auto ux = res.read_field(k, "ux"), uy = res.read_field(k, "uy");
  const auto sxx = res.read_field(k, "sxx"), syy = res.read_field(k, "syy"), sxy = res.read_field(k, "sxy");
  const auto szz = field(res, k, "szz").values;
  const auto layer = res.layer(k);

  vtkNew<vtkPolyData> poly;
  vtkNew<vtkPoints> points;  // reference positions: ParaView's Warp By Vector applies displacement
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(n);
  for (vtkIdType i = 0; i < n; ++i) points->SetPoint(i, pp.x[i], pp.y[i], 0.0);
  poly->SetPoints(points);
  auto* pd = poly->GetPointData();
  pd->AddArray(scalar_array("radius", pp.radius));
  vtkNew<vtkUnsignedCharArray> lay;
  lay->SetName("layer");
  lay->SetNumberOfValues(n);
  for (vtkIdType i = 0; i < n; ++i) lay->SetValue(i, layer[i]);
  pd->AddArray(lay);
  if (pk) {
    vtkNew<vtkUnsignedCharArray> b;  // bits: 1 left, 2 right, 4 bottom, 8 top
    b->SetName("boundary_flags");
    b->SetNumberOfValues(n);
    b->FillValue(0);
    for (std::size_t s = 0; s < kBoundarySetNames.size(); ++s) {
      auto it = pk->boundary.find(kBoundarySetNames[s]);
      if (it == pk->boundary.end()) continue;
      for (auto id : it->second) b->SetValue(id, b->GetValue(id) | (1u << s));
    }
    pd->AddArray(b);
  }
  vtkNew<vtkDoubleArray> disp;
  disp->SetName("displacement");
  disp->SetNumberOfComponents(3);
  disp->SetNumberOfTuples(n);
  vtkNew<vtkDoubleArray> stress;
  stress->SetName("stress");
  stress->SetNumberOfComponents(9);
  stress->SetNumberOfTuples(n);
  std::vector<double> s1(pp.size()), s2(pp.size());
  for (vtkIdType i = 0; i < n; ++i) {
    const double d[3] = {ux[i], uy[i], 0.0};
    disp->SetTypedTuple(i, d);
    const double t[9] = {sxx[i], sxy[i], 0.0, sxy[i], syy[i], 0.0, 0.0, 0.0, szz[i]};
    stress->SetTypedTuple(i, t);
    principal(sxx[i], syy[i], sxy[i], s1[i], s2[i]);
  }
  pd->AddArray(disp);
  pd->AddArray(stress);
  pd->AddArray(scalar_array("s1", s1));
  pd->AddArray(scalar_array("s2", s2));
  // Every other stored field as it is (theta, von_mises, creep strain, szz, ...), one at a time.
  static const std::set<std::string> done = {"ux", "uy", "sxx", "syy", "sxy"};
  for (const auto& name : res.fields(k))
    if (!done.count(name)) pd->AddArray(scalar_array(name.c_str(), res.read_field(k, name)));
  if (opt.halo_radius > 0) {
    HaloOptions ho;
    ho.radius = opt.halo_radius;
    const HaloStress h = halo_stress(pp.x, pp.y, pp.radius, layer, sxx, syy, sxy, ho);
    pd->AddArray(scalar_array("halo_sxx", h.xx));
    pd->AddArray(scalar_array("halo_syy", h.yy));
    pd->AddArray(scalar_array("halo_sxy", h.xy));
  }
  add_field_data(poly, "time", info.time);
  add_field_data(poly, "load_factor", info.load_factor);
  if (info.temperature) add_field_data(poly, "temperature", *info.temperature);

  if (pk && opt.bonds) {
    vtkNew<vtkCellArray> lines;
    lines->AllocateExact(vtkIdType(pk->bonds()), 2 * vtkIdType(pk->bonds()));
    const auto m = vtkIdType(pk->bonds());
    vtkNew<vtkUnsignedCharArray> iface, material, pair;
    iface->SetName("interface");
    material->SetName("material");
    pair->SetName("layer_pair");
    iface->SetNumberOfValues(m);
    material->SetNumberOfValues(m);
    pair->SetNumberOfValues(m);
    for (vtkIdType b = 0; b < m; ++b) {
      const vtkIdType ends[2] = {pk->bond_i[b], pk->bond_j[b]};
      lines->InsertNextCell(2, ends);
      const auto li = layer[ends[0]], lj = layer[ends[1]];
      iface->SetValue(b, li != lj);  // from the frame's layers (TGO growth moves it)
      material->SetValue(b, li == lj ? li : 0);
      pair->SetValue(b, std::uint8_t(10 * std::min(li, lj) + std::max(li, lj)));  // 11 BC-BC, 12 BC-TGO, 23 TGO-TC, ...
    }
    poly->SetLines(lines);
    poly->GetCellData()->AddArray(iface);
    poly->GetCellData()->AddArray(material);
    poly->GetCellData()->AddArray(pair);
    // Bond forces and moments (bond_axial_force [N], bond_shear_force [N], bond_moment [N m]) when
    // the run wrote them; without them the lines carry material and interface only.
    for (const auto& name : res.bond_fields(k)) {
      const auto v = res.read_bond_field(k, name);
      if (v.size() != pk->bonds())
        throw InputError(res.path().string() + ": frame " + std::to_string(k) + " bond field '" + name + "' has " +
                         std::to_string(v.size()) + " values, but --packing has " + std::to_string(pk->bonds()) +
                         " bonds: not the packing of this run");
      poly->GetCellData()->AddArray(scalar_array(name.c_str(), v));
    }
  }
  write_file_atomic(path, [&](const std::filesystem::path& tmp) {
    vtkNew<vtkXMLPolyDataWriter> w;
    w->SetFileName(tmp.c_str());
    w->SetInputData(poly);
    w->SetDataModeToAppended();
    w->EncodeAppendedDataOff();  // raw binary, not base64
    w->SetCompressorTypeToZLib();
    w->SetCompressionLevel(1);   // fast: level 1 is within ~10 % of level 5 in size here
    if (w->Write() != 1) throw IoError(path.string() + ": VTK writer failed");
  });
}

// ---
void write_pvd(const std::filesystem::path& path, const std::vector<PvdEntry>& entries) {
  std::ostringstream os;
  os.precision(17);
  os << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
     << "  <Collection>\n";
  for (const auto& e : entries)
    os << "    <DataSet timestep=\"" << e.time << "\" group=\"\" part=\"0\" file=\"" << e.file << "\"/>\n";
  os << "  </Collection>\n</VTKFile>\n";
  write_text_atomic(path, os.str());
}

std::filesystem::path frame_vtp_path(const std::filesystem::path& pvd, std::size_t k) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "_%04zu.vtp", k);
  return pvd.parent_path() / (pvd.stem().string() + buf);
}

std::vector<std::filesystem::path> write_time_series(const std::filesystem::path& pvd, const ResultsFile& res,
                                                     const VtkOptions& opt, const std::vector<std::size_t>& frames) {
  std::vector<std::size_t> ks = frames;
  if (ks.empty())
    for (std::size_t k = 0; k < res.frames(); ++k) ks.push_back(k);
  for (auto k : ks) res.frame_info(k);  // every frame checked before anything is written
  std::vector<PvdEntry> entries;
  std::vector<std::filesystem::path> written;
  try {
    for (auto k : ks) {
      const std::filesystem::path f = frame_vtp_path(pvd, k);
      write_frame_vtp(f, res, k, opt);
      written.push_back(f);
      entries.push_back({res.frame_info(k).time, f.filename().string()});
    }
    write_pvd(pvd, entries);
  } catch (...) {  // a bad frame late in the run: leave no partial series behind
    std::error_code ec;
    for (const auto& f : written) std::filesystem::remove(f, ec);
    throw;
  }
  return written;
}

}  // namespace tbc::post
