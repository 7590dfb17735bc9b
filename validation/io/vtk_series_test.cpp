// Pins the VTK output: the .vtp read back with VTK's own reader has every array with the right
// component count and values, covariance_sqrt squares to the covariance, and the .pvd lists every
// frame with its time at full precision.
#include "io/vtk_series.h"

#include <gtest/gtest.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/particle_fields.h"
#include "validation/io/sample_particles.h"

namespace gsph::io {
namespace {

TEST(VtkSeries, ArraysRoundTripThroughVtkReader) {
  const auto dir = std::filesystem::path(GSPH_BINARY_DIR) / "vtk_series_test";
  std::filesystem::remove_all(dir);
  const ParticleSet p = testing_support::sample_particles(300, 1, 5);
  VtkSeries series(dir.string(), "fluid");
  series.write_frame(p, {0.1, 100, "sample", 1000});
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName((dir / "fluid_000000.vtp").string().c_str());
  reader->Update();
  vtkPolyData* poly = reader->GetOutput();
  ASSERT_EQ(poly->GetNumberOfPoints(), 300);
  ASSERT_EQ(poly->GetNumberOfVerts(), 300);
  vtkPointData* pd = poly->GetPointData();
  const std::pair<const char*, int> expected[] = {
      {"velocity", 3}, {"density", 1}, {"pressure", 1}, {"density_error", 1}, {"id", 1},
      {"opacity", 1}, {"colour", 3}, {"covariance", 9}, {"covariance_sqrt", 9},
      {"scale_axis_0", 3}, {"scale_axis_1", 3}, {"scale_axis_2", 3}, {"seeded", 1}};
  for (const auto& [name, components] : expected) {
    vtkDataArray* a = pd->GetArray(name);
    ASSERT_NE(a, nullptr) << name;
    EXPECT_EQ(a->GetNumberOfComponents(), components) << name;
  }
  for (vtkIdType i = 0; i < 300; ++i) {
    double x[3];
    poly->GetPoint(i, x);
    EXPECT_EQ(Vec3(x[0], x[1], x[2]), p.position_m[i]);  // doubles are stored exactly
    EXPECT_EQ(pd->GetArray("density")->GetTuple1(i), p.density_kg_m3[i]);
    EXPECT_DOUBLE_EQ(pd->GetArray("density_error")->GetTuple1(i), (p.density_kg_m3[i] - 1000) / 1000);
    Mat3 root;
    const double* t = pd->GetArray("covariance_sqrt")->GetTuple9(i);
    for (int k = 0; k < 9; ++k) root(k / 3, k % 3) = t[k];
    // The square of the symmetric root is Sigma up to eigen-solver round-off (~1e-15 relative).
    EXPECT_LT((root * root - p.covariance_m2[i]).norm(), 1e-12 * p.covariance_m2[i].norm());
    EXPECT_LT((root - root.transpose()).norm(), 1e-12 * root.norm());
  }
  vtkFieldData* fd = poly->GetFieldData();
  ASSERT_NE(fd->GetArray("TimeValue"), nullptr);
  EXPECT_EQ(fd->GetArray("TimeValue")->GetTuple1(0), 0.1);
  EXPECT_EQ(fd->GetArray("step")->GetTuple1(0), 100);
}

TEST(VtkSeries, CollectionListsEveryFrameAtFullPrecision) {
  const auto dir = std::filesystem::path(GSPH_BINARY_DIR) / "vtk_series_pvd_test";
  std::filesystem::remove_all(dir);
  const ParticleSet p = testing_support::sample_particles(10, 0, 6);
  VtkSeries series(dir.string(), "fluid");
  const double times[] = {0.0, 1.0 / 3.0, 0.1 + 0.2};
  for (double t : times) series.write_frame(p, {t, 0, "c", 1000});
  std::ifstream in(series.pvd_path());
  std::stringstream text;
  text << in.rdbuf();
  int found = 0;
  std::string::size_type at = 0;
  while ((at = text.str().find("timestep=\"", at)) != std::string::npos) {
    at += 10;
    const double t = std::stod(text.str().substr(at));
    EXPECT_EQ(t, times[found]);  // 17 significant digits round-trip a double exactly
    ++found;
  }
  EXPECT_EQ(found, 3);
}

TEST(ParticleFields, PrincipalAxesOfDiagonalCovariance) {
  const PrincipalAxes a = principal_axes(Vec3(4.0, 9.0, 1.0).asDiagonal());
  EXPECT_NEAR(a.axes[0].norm(), 1.0, 1e-15);  // ascending eigenvalues: 1, 4, 9 -> sigmas 1, 2, 3
  EXPECT_NEAR(a.axes[1].norm(), 2.0, 1e-15);
  EXPECT_NEAR(a.axes[2].norm(), 3.0, 1e-15);
  EXPECT_NEAR(std::abs(a.axes[2].y()), 3.0, 1e-15);
}

}  // namespace
}  // namespace gsph::io
