#include "flow_picture.hpp"

#include <array>
#include <cmath>

#include <fmt/format.h>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCellDataToPointData.h>
#include <vtkContourFilter.h>
#include <vtkCutter.h>
#include <vtkDoubleArray.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkPlane.h>
#include <vtkPlaneSource.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkUnstructuredGrid.h>

#include "figure.hpp"
#include "picture_annotations.hpp"

namespace evtol::app {
namespace {

// The flow with a point array `speed` (|velocity| averaged from the cells to the nodes).
vtkSmartPointer<vtkDataSet> with_speed(vtkUnstructuredGrid* flow) {
  vtkNew<vtkUnstructuredGrid> copy;
  copy->ShallowCopy(flow);
  vtkDataArray* u = flow->GetCellData()->GetArray("velocity");
  if (u == nullptr) throw std::runtime_error("flow picture: the flow grid has no velocity");
  vtkNew<vtkDoubleArray> speed;
  speed->SetName("speed");
  speed->SetNumberOfTuples(u->GetNumberOfTuples());
  for (vtkIdType c = 0; c < u->GetNumberOfTuples(); ++c) {
    const double* v = u->GetTuple3(c);
    speed->SetValue(c, std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]));
  }
  copy->GetCellData()->AddArray(speed);
  vtkNew<vtkCellDataToPointData> to_points;
  to_points->SetInputData(copy);
  to_points->Update();
  vtkSmartPointer<vtkDataSet> out = to_points->GetOutput();
  out->GetPointData()->SetActiveScalars("speed");
  return out;
}

vtkSmartPointer<vtkPolyData> wall_polydata(const std::vector<grid::TaggedTriangles>& walls) {
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> cells;
  for (const auto& w : walls) {
    for (const auto& tri : w.triangles) {
      vtkIdType ids[3];
      for (int i = 0; i < 3; ++i) ids[i] = points->InsertNextPoint(tri[static_cast<std::size_t>(i)].data());
      cells->InsertNextCell(3, ids);
    }
  }
  vtkSmartPointer<vtkPolyData> data = vtkSmartPointer<vtkPolyData>::New();
  data->SetPoints(points);
  data->SetPolys(cells);
  return data;
}

// `flat`: drawn in its colour unshaded (the ground: the headlight from aside would darken it to
// a brown that matches neither its legend swatch nor the walls' grey).
void add_polydata(vtkRenderer* r, vtkPolyData* data, const double colour[3], double opacity, bool scalars,
                  vtkLookupTable* lut = nullptr, double lo = 0.0, double hi = 1.0, bool flat = false) {
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(data);
  if (scalars) {
    mapper->SetScalarModeToUsePointData();
    mapper->SetLookupTable(lut);
    mapper->SetScalarRange(lo, hi);
    mapper->ScalarVisibilityOn();
  } else {
    mapper->ScalarVisibilityOff();
  }
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(colour[0], colour[1], colour[2]);
  actor->GetProperty()->SetOpacity(opacity);
  if (flat) {
    actor->GetProperty()->SetAmbient(1.0);
    actor->GetProperty()->SetDiffuse(0.0);
  }
  r->AddActor(actor);
}

void add_title(vtkRenderer* r, const std::string& text) {
  vtkNew<vtkTextActor> label;
  label->SetInput(text.c_str());
  label->GetTextProperty()->SetFontSize(22);
  label->GetTextProperty()->SetColor(0.1, 0.1, 0.1);
  label->SetDisplayPosition(14, 14);
  r->AddActor2D(label);
}

// An off-screen window of the pictures' size in which `r` looks from `from` at `focus`, y up.
// The camera is set before anything is drawn because the length scale and the triad read it.
vtkSmartPointer<vtkRenderWindow> framed(vtkRenderer* r, const Eigen::Vector3d& focus, const Eigen::Vector3d& from) {
  vtkSmartPointer<vtkRenderWindow> window = vtkSmartPointer<vtkRenderWindow>::New();
  window->SetOffScreenRendering(1);
  window->SetSize(1600, 1000);
  window->SetMultiSamples(0);
  r->SetBackground(1.0, 1.0, 1.0);
  window->AddRenderer(r);
  vtkCamera* camera = r->GetActiveCamera();
  camera->SetFocalPoint(focus.data());
  camera->SetPosition(from.data());
  camera->SetViewUp(0.0, 1.0, 0.0);
  return window;
}

// What every flow picture has: its title, the x-y-z triad and a length scale true at `scale_at`.
void annotate(vtkRenderWindow* window, vtkRenderer* r, const FlowPictureView& view, const Eigen::Vector3d& scale_at,
              const std::string& scale_where) {
  add_title(r, view.title);
  add_orientation_triad(window, r);
  add_length_scale(r, scale_at, scale_where);
}

void render(vtkRenderWindow* window, vtkRenderer* r, const std::filesystem::path& path, const char* what) {
  r->ResetCameraClippingRange();
  window->Render();
  save_window_png(window, path, what);
}

// A colour as it shows at `opacity` over the white background: what a legend's swatch of a
// translucent surface should look like.
std::array<double, 3> over_white(const double colour[3], double opacity) {
  std::array<double, 3> seen{};
  for (std::size_t i = 0; i < 3; ++i) seen[i] = opacity * colour[i] + (1.0 - opacity);
  return seen;
}

}  // namespace

void write_isosurface_png(vtkUnstructuredGrid* flow, const std::vector<grid::TaggedTriangles>& walls,
                          const FlowPictureView& view, const std::filesystem::path& path) {
  const vtkSmartPointer<vtkDataSet> data = with_speed(flow);
  vtkNew<vtkContourFilter> contour;
  contour->SetInputData(data);
  contour->SetValue(0, view.speed_mps);
  contour->ComputeScalarsOff();
  contour->Update();
  vtkNew<vtkRenderer> r;
  const double blue[3] = {0.25, 0.55, 0.95}, grey[3] = {0.55, 0.55, 0.6}, ground[3] = {0.85, 0.8, 0.7};
  const double iso_opacity = 0.55;
  add_polydata(r, contour->GetOutput(), blue, iso_opacity, false);
  add_polydata(r, wall_polydata(walls), grey, 1.0, false);
  // The ground under the aircraft, 30 m square.
  vtkNew<vtkPlaneSource> plane;
  const Eigen::Vector3d c = view.aircraft_centre;
  plane->SetOrigin(c.x() - 15.0, 0.0, c.z() - 15.0);
  plane->SetPoint1(c.x() + 15.0, 0.0, c.z() - 15.0);
  plane->SetPoint2(c.x() - 15.0, 0.0, c.z() + 15.0);
  plane->Update();
  add_polydata(r, plane->GetOutput(), ground, 1.0, false, nullptr, 0.0, 1.0, true);
  const Eigen::Vector3d focus(c.x(), 0.5 * c.y(), c.z());
  const vtkSmartPointer<vtkRenderWindow> window =
      framed(r, focus, focus + 3.5 * view.aircraft_size_m * Eigen::Vector3d(1.0, 0.7, -1.2).normalized());
  // The view looks down at the aircraft from aside, so the scale holds at the aircraft's depth.
  annotate(window, r, view, c, "at the aircraft");
  add_legend(r, {{fmt::format("|u| = {:g} m/s", view.speed_mps), over_white(blue, iso_opacity)},
                 {"aircraft walls", {grey[0], grey[1], grey[2]}},
                 {"ground", {ground[0], ground[1], ground[2]}}});
  render(window, r, path, "isosurface picture");
}

void write_pair_slice_png(vtkUnstructuredGrid* flow, const std::vector<grid::TaggedTriangles>& walls,
                          const FlowPictureView& view, const std::filesystem::path& path) {
  const vtkSmartPointer<vtkDataSet> data = with_speed(flow);
  vtkNew<vtkPlane> plane;
  plane->SetOrigin(view.pair_axis_point.data());
  plane->SetNormal(0.0, 0.0, 1.0);  // the x-y plane through the pair's (vertical) axis
  vtkNew<vtkCutter> cutter;
  cutter->SetInputData(data);
  cutter->SetCutFunction(plane);
  cutter->Update();
  vtkNew<vtkLookupTable> lut;
  lut->SetHueRange(0.667, 0.0);
  lut->SetTableRange(0.0, view.slice_max_speed_mps);  // the colour bar reads its range here
  lut->Build();
  vtkNew<vtkRenderer> r;
  const double none[3] = {1.0, 1.0, 1.0}, grey[3] = {0.3, 0.3, 0.35};
  add_polydata(r, cutter->GetOutput(), none, 1.0, true, lut, 0.0, view.slice_max_speed_mps);
  add_polydata(r, wall_polydata(walls), grey, 1.0, false);
  // Straight at the plane, from the side the pair stands on, far enough back to see the wake
  // from the rotors down to the ground.
  const Eigen::Vector3d focus(view.aircraft_centre.x(), 0.5 * view.pair_axis_point.y(), view.pair_axis_point.z());
  const double side = view.pair_axis_point.z() >= 0.0 ? 1.0 : -1.0;
  const vtkSmartPointer<vtkRenderWindow> window =
      framed(r, focus, focus + Eigen::Vector3d(0.0, 0.0, side * 3.5 * view.aircraft_size_m));
  // The camera looks square at the slice through `focus`: the scale holds all over it.
  annotate(window, r, view, focus, "in the slice plane");
  add_colour_bar(r, lut, "speed (m/s)");
  render(window, r, path, "slice picture");
}

}  // namespace evtol::app
