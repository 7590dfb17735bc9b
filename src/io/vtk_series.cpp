#include "io/vtk_series.h"

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkStringArray.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnsignedIntArray.h>
#include <vtkXMLPolyDataWriter.h>

#include <cstdio>
#include <fstream>
#include <filesystem>
#include <iomanip>
#include <sstream>

#include "core/errors.h"
#include "core/particle_set_fields.h"
#include "io/atomic_file.h"
#include "io/particle_fields.h"

namespace gsph::io {

namespace {

vtkNew<vtkDoubleArray> make_array(const char* name, int components, std::size_t n) {
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->SetNumberOfComponents(components);
  a->SetNumberOfTuples(static_cast<vtkIdType>(n));
  return a;
}

void set_matrix(vtkDoubleArray* a, std::size_t i, const Mat3& m) {
  double row_major[9];
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) row_major[3 * r + c] = m(r, c);
  a->SetTypedTuple(static_cast<vtkIdType>(i), row_major);
}

// Points as double coordinates with one vertex cell each (ParaView draws vertices as points).
vtkSmartPointer<vtkPolyData> vertex_cloud(const std::vector<Vec3>& positions) {
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(positions.size()));
  vtkNew<vtkCellArray> vertices;
  for (std::size_t i = 0; i < positions.size(); ++i) {
    points->SetPoint(static_cast<vtkIdType>(i), positions[i].data());
    const vtkIdType id = static_cast<vtkIdType>(i);
    vertices->InsertNextCell(1, &id);
  }
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->SetVerts(vertices);
  return poly;
}

void write_poly_data(const std::string& path, vtkPolyData* poly) {
  const std::string temporary = temporary_path_for(path);
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetFileName(temporary.c_str());
  writer->SetInputData(poly);
  writer->SetDataModeToAppended();
  writer->EncodeAppendedDataOff();
  // LZ4, not zlib: 6.7x faster to write for 27 % larger files (docs/findings/performance.md).
  writer->SetCompressorTypeToLZ4();
  if (writer->Write() != 1) {
    std::remove(temporary.c_str());
    throw InputError(path + ": VTK could not write the file (directory writable? disk full?)");
  }
  commit_temporary(temporary, path);
}

// One field as a point array, by element type: Vec3 as 3 components, Mat3 as 9 (row-major).
vtkSmartPointer<vtkDataArray> field_array(const char* name, const std::vector<double>& v) {
  auto a = make_array(name, 1, v.size());
  for (std::size_t i = 0; i < v.size(); ++i) a->SetValue(static_cast<vtkIdType>(i), v[i]);
  return a.Get();
}
vtkSmartPointer<vtkDataArray> field_array(const char* name, const std::vector<Vec3>& v) {
  auto a = make_array(name, 3, v.size());
  for (std::size_t i = 0; i < v.size(); ++i) a->SetTypedTuple(static_cast<vtkIdType>(i), v[i].data());
  return a.Get();
}
vtkSmartPointer<vtkDataArray> field_array(const char* name, const std::vector<Mat3>& v) {
  auto a = make_array(name, 9, v.size());
  for (std::size_t i = 0; i < v.size(); ++i) set_matrix(a, i, v[i]);
  return a.Get();
}
template <class VtkArray, class T>
vtkSmartPointer<vtkDataArray> integer_array(const char* name, const std::vector<T>& v) {
  vtkNew<VtkArray> a;
  a->SetName(name);
  a->SetNumberOfTuples(static_cast<vtkIdType>(v.size()));
  for (std::size_t i = 0; i < v.size(); ++i) a->SetValue(static_cast<vtkIdType>(i), v[i]);
  return a.Get();
}
vtkSmartPointer<vtkDataArray> field_array(const char* name, const std::vector<Index>& v) {
  return integer_array<vtkUnsignedIntArray>(name, v);
}
vtkSmartPointer<vtkDataArray> field_array(const char* name, const std::vector<std::uint8_t>& v) {
  return integer_array<vtkUnsignedCharArray>(name, v);
}

// The derived arrays (io/particle_fields.h), each after the stored field that precedes it in the
// file: density_error after pressure, colour after opacity, covariance_sqrt and the principal
// axes scale_axis_0..2 after covariance.
void add_derived_arrays_after(const std::string& field, vtkPointData* pd,
                              const ParticleSet& particles, const VtkFrameMeta& meta) {
  const std::size_t n = particles.size();
  if (field == "pressure") {
    auto error = make_array("density_error", 1, n);
    for (std::size_t i = 0; i < n; ++i)
      error->SetValue(static_cast<vtkIdType>(i),
                      density_error(particles.density_kg_m3[i], meta.rest_density_kg_m3));
    pd->AddArray(error);
  } else if (field == "opacity") {
    auto colour = make_array("colour", 3, n);
    for (std::size_t i = 0; i < n; ++i) {
      const Vec3 c = base_colour(particles, i);
      colour->SetTypedTuple(static_cast<vtkIdType>(i), c.data());
    }
    pd->AddArray(colour);
  } else if (field == "covariance") {
    auto covariance_sqrt = make_array("covariance_sqrt", 9, n);
    vtkSmartPointer<vtkDoubleArray> axes[3];
    for (int k = 0; k < 3; ++k) axes[k] = make_array(("scale_axis_" + std::to_string(k)).c_str(), 3, n).Get();
    for (std::size_t i = 0; i < n; ++i) {
      const PrincipalAxes p = principal_axes(particles.covariance_m2[i]);
      set_matrix(covariance_sqrt, i, p.sqrt_covariance);
      for (int k = 0; k < 3; ++k) axes[k]->SetTypedTuple(static_cast<vtkIdType>(i), p.axes[k].data());
    }
    pd->AddArray(covariance_sqrt);
    for (int k = 0; k < 3; ++k) pd->AddArray(axes[k]);
  }
}

}  // namespace

// The point arrays: the fields marked in_vtk (visit_particle_fields, positions as the points) and
// the derived arrays among them.
void write_vtp(const std::string& path, const ParticleSet& particles, const VtkFrameMeta& meta) {
  vtkSmartPointer<vtkPolyData> poly = vertex_cloud(particles.position_m);
  vtkPointData* pd = poly->GetPointData();
  visit_particle_fields(particles, [&](const ParticleField& field, auto member, const auto&) {
    if (!field.in_vtk || field.coordinates) return;
    if constexpr (requires { field_array(field.name, particles.*member); })
      pd->AddArray(field_array(field.name, particles.*member));
    else
      GSPH_CHECK(false, std::string(field.name) + ": no VTK array for this element type");
    add_derived_arrays_after(field.name, pd, particles, meta);
  });
  pd->SetActiveVectors("velocity");
  pd->SetActiveScalars("density");
  pd->SetActiveTensors("covariance");

  vtkNew<vtkDoubleArray> time;
  time->SetName("TimeValue");
  time->InsertNextValue(meta.time_s);
  vtkNew<vtkDoubleArray> step;
  step->SetName("step");
  step->InsertNextValue(static_cast<double>(meta.step));
  vtkNew<vtkStringArray> name;
  name->SetName("case_name");
  name->InsertNextValue(meta.case_name);
  poly->GetFieldData()->AddArray(time);
  poly->GetFieldData()->AddArray(step);
  poly->GetFieldData()->AddArray(name);

  write_poly_data(path, poly);
}

void write_points_vtp(const std::string& path, const std::vector<Vec3>& positions,
                      const std::vector<std::pair<std::string, std::vector<double>>>& scalars) {
  vtkSmartPointer<vtkPolyData> poly = vertex_cloud(positions);
  for (const auto& [name, values] : scalars) {
    GSPH_CHECK(values.size() == positions.size(), "one value per point");
    auto a = make_array(name.c_str(), 1, values.size());
    for (std::size_t i = 0; i < values.size(); ++i) a->SetValue(static_cast<vtkIdType>(i), values[i]);
    poly->GetPointData()->AddArray(a);
  }
  write_poly_data(path, poly);
}

VtkSeries::VtkSeries(std::string dir, std::string name)
    : dir_(std::move(dir)), name_(std::move(name)), pvd_path_(dir_ + "/" + name_ + ".pvd") {
  std::error_code ec;
  std::filesystem::create_directories(dir_, ec);
  if (ec) throw InputError(dir_ + ": cannot create the output directory: " + ec.message());
}

void VtkSeries::write_frame(const ParticleSet& particles, const VtkFrameMeta& meta) {
  std::ostringstream file;
  file << name_ << '_' << std::setw(6) << std::setfill('0') << entries_.size() << ".vtp";
  write_vtp(dir_ + "/" + file.str(), particles, meta);
  entries_.push_back({meta.time_s, file.str()});
  write_pvd();
}

VtkSeries VtkSeries::reopen(std::string dir, std::string name) {
  VtkSeries series(std::move(dir), std::move(name));
  std::ifstream in(series.pvd_path_);
  std::string line;
  while (std::getline(in, line)) {
    const auto t = line.find("timestep=\"");
    const auto f = line.find("file=\"");
    if (t == std::string::npos || f == std::string::npos) continue;
    const auto f_end = line.find('"', f + 6);
    series.entries_.push_back({std::stod(line.substr(t + 10)), line.substr(f + 6, f_end - f - 6)});
  }
  return series;
}

void VtkSeries::add_existing(double time_s, const std::string& file) {
  entries_.push_back({time_s, file});
  write_pvd();
}

void VtkSeries::keep_frames_until(double time_s) {
  std::erase_if(entries_, [&](const Entry& e) { return e.time_s > time_s; });
  write_pvd();
}

void VtkSeries::write_pvd() const {
  std::ostringstream out;
  out << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      << "  <Collection>\n";
  out << std::setprecision(17);  // full precision: times round-trip exactly
  for (const Entry& e : entries_)
    out << "    <DataSet timestep=\"" << e.time_s << "\" group=\"\" part=\"0\" file=\"" << e.file
        << "\"/>\n";
  out << "  </Collection>\n</VTKFile>\n";
  write_file_atomically(pvd_path_, out.str());
}

}  // namespace gsph::io
