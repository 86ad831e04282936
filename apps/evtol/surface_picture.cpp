#include "surface_picture.hpp"

#include "figure.hpp"
#include "picture_annotations.hpp"

#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>
#include <fmt/ranges.h>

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

// One line a colour in the walls' order, naming the tags drawn in it ("hubs, hub": the body
// domain's and the propeller domains' hubs share theirs). A tag may come once per domain.
std::vector<app::LegendEntry> tag_legend(const std::vector<TaggedTriangles>& walls) {
  std::vector<std::array<unsigned char, 3>> colours;
  std::vector<std::vector<std::string>> tags;  // per colour
  for (const TaggedTriangles& w : walls) {
    const auto c = colour_of(w.tag);
    const auto at = static_cast<std::size_t>(std::find(colours.begin(), colours.end(), c) - colours.begin());
    if (at == colours.size()) {
      colours.push_back(c);
      tags.emplace_back();
    }
    if (std::find(tags[at].begin(), tags[at].end(), w.tag) == tags[at].end()) tags[at].push_back(w.tag);
  }
  std::vector<app::LegendEntry> entries;
  for (std::size_t i = 0; i < colours.size(); ++i) {
    entries.push_back({fmt::format("{}", fmt::join(tags[i], ", ")),
                       {colours[i][0] / 255.0, colours[i][1] / 255.0, colours[i][2] / 255.0}});
  }
  return entries;
}

// A view of the walls in `viewport`, its triad and a length scale true at `focus` (`focus_name`).
vtkRenderer* add_view(vtkRenderWindow* window, vtkPolyData* data, const double viewport[4], const Eigen::Vector3d& focus,
                      const Eigen::Vector3d& from, const std::string& title, const std::string& focus_name) {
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
  // In the renderer's own pixels: a display position would put the right view's title in the
  // left view, where the right renderer does not draw.
  label->GetPositionCoordinate()->SetCoordinateSystemToViewport();
  label->GetPositionCoordinate()->SetValue(12.0, 12.0);
  renderer->AddActor2D(label);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(focus.data());
  camera->SetPosition(from.data());
  camera->SetViewUp(0.0, 1.0, 0.0);
  renderer->ResetCameraClippingRange();
  window->AddRenderer(renderer);
  app::add_orientation_triad(window, renderer);
  app::add_length_scale(renderer, focus, "at " + focus_name);
  return renderer;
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
  vtkRenderer* whole = add_view(window, data, left, view.aircraft_centre,
                                view.aircraft_centre + 2.2 * view.aircraft_size_m * dir_a, "aircraft surface mesh",
                                "the aircraft's centre of mass");
  app::add_legend(whole, tag_legend(walls));
  const Eigen::Vector3d dir_r = Eigen::Vector3d(0.6, 1.0, -0.9).normalized();
  add_view(window, data, right, view.rotor_centre, view.rotor_centre + 4.5 * view.rotor_radius_m * dir_r,
           "one rotor: blades and hub", "the rotor's centre");
  window->Render();
  app::save_window_png(window, path, "picture");
}

}  // namespace evtol::grid
