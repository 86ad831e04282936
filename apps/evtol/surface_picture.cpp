#include "surface_picture.hpp"

#include "figure.hpp"

#include <stdexcept>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>

namespace evtol::grid {
namespace {

std::array<unsigned char, 3> colour_of(const std::string& tag) {
  if (tag == "fuselage") return {190, 200, 215};
  if (tag == "arms") return {120, 130, 140};
  if (tag == "hubs" || tag == "hub") return {90, 90, 100};
  if (tag == "blades") return {230, 160, 60};
  return {200, 200, 200};
}

vtkNew<vtkPolyData> polydata(const std::vector<TaggedTriangles>& walls) {
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> cells;
  vtkNew<vtkUnsignedCharArray> colours;
  colours->SetNumberOfComponents(3);
  colours->SetName("colour");
  for (const TaggedTriangles& w : walls) {
    const auto c = colour_of(w.tag);
    for (const auto& tri : w.triangles) {
      vtkIdType ids[3];
      for (int i = 0; i < 3; ++i) ids[i] = points->InsertNextPoint(tri[static_cast<std::size_t>(i)].data());
      cells->InsertNextCell(3, ids);
      colours->InsertNextTypedTuple(c.data());
    }
  }
  vtkNew<vtkPolyData> data;
  data->SetPoints(points);
  data->SetPolys(cells);
  data->GetCellData()->SetScalars(colours);
  return data;
}

void add_view(vtkRenderWindow* window, vtkPolyData* data, const double viewport[4], const Eigen::Vector3d& focus,
              const Eigen::Vector3d& from, const std::string& title) {
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(data);
  mapper->SetScalarModeToUseCellData();
  mapper->SetColorModeToDirectScalars();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->EdgeVisibilityOn();
  actor->GetProperty()->SetEdgeColor(0.15, 0.15, 0.2);
  actor->GetProperty()->SetLineWidth(0.6f);
  vtkNew<vtkRenderer> renderer;
  renderer->SetViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
  renderer->SetBackground(1.0, 1.0, 1.0);
  renderer->AddActor(actor);
  vtkNew<vtkTextActor> label;
  label->SetInput(title.c_str());
  label->GetTextProperty()->SetFontSize(20);
  label->GetTextProperty()->SetColor(0.1, 0.1, 0.1);
  label->SetDisplayPosition(12, 12);
  renderer->AddActor2D(label);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(focus.data());
  camera->SetPosition(from.data());
  camera->SetViewUp(0.0, 1.0, 0.0);
  renderer->ResetCameraClippingRange();
  window->AddRenderer(renderer);
}

}  // namespace

void write_surface_png(const std::vector<TaggedTriangles>& walls, const PictureView& view,
                       const std::filesystem::path& path, int width_px, int height_px) {
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(width_px, height_px);
  window->SetMultiSamples(0);
  vtkNew<vtkPolyData> data = polydata(walls);
  // From front-port-above for the aircraft, from above and aside for the rotor.
  const double left[4] = {0.0, 0.0, 0.5, 1.0}, right[4] = {0.5, 0.0, 1.0, 1.0};
  const Eigen::Vector3d dir_a = Eigen::Vector3d(1.0, 0.8, -1.3).normalized();
  add_view(window, data, left, view.aircraft_centre, view.aircraft_centre + 2.2 * view.aircraft_size_m * dir_a,
           "aircraft surface mesh");
  const Eigen::Vector3d dir_r = Eigen::Vector3d(0.6, 1.0, -0.9).normalized();
  add_view(window, data, right, view.rotor_centre, view.rotor_centre + 4.5 * view.rotor_radius_m * dir_r,
           "one rotor: blades and hub");
  window->Render();
  app::save_window_png(window, path, "picture");
}

}  // namespace evtol::grid
