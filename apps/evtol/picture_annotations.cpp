#include "picture_annotations.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include <vtkActor2D.h>
#include <vtkAxesActor.h>
#include <vtkCamera.h>
#include <vtkCaptionActor2D.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCoordinate.h>
#include <vtkLegendBoxActor.h>
#include <vtkMath.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper2D.h>
#include <vtkProperty.h>
#include <vtkProperty2D.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkScalarsToColors.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>

namespace evtol::app {
namespace {

constexpr double ink[3] = {0.1, 0.1, 0.1};  // the titles' colour, dark on the white background
constexpr int margin_px = 14;               // from the renderer's edges, as the titles sit

void set_text(vtkTextProperty* p, int size_px) {
  p->SetColor(ink[0], ink[1], ink[2]);
  p->SetFontSize(size_px);
  p->BoldOff();
  p->ItalicOff();
  p->ShadowOff();
}

// The renderer's size in pixels from its window's size, which is set before anything is drawn
// (vtkViewport::GetSize may answer 0 x 0 until the window has been realised).
Eigen::Vector2d size_px(vtkRenderer* r) {
  const int* window = r->GetRenderWindow()->GetSize();
  const double* vp = r->GetViewport();
  return {(vp[2] - vp[0]) * window[0], (vp[3] - vp[1]) * window[1]};
}

// How many metres the view spans from bottom to top at the depth of `at`.
double visible_height_m(vtkCamera* camera, const Eigen::Vector3d& at, const Eigen::Vector2d& px) {
  if (camera->GetParallelProjection()) return 2.0 * camera->GetParallelScale();
  Eigen::Vector3d eye, look;
  camera->GetPosition(eye.data());
  camera->GetDirectionOfProjection(look.data());
  const double span = 2.0 * (at - eye).dot(look) * std::tan(0.5 * vtkMath::RadiansFromDegrees(camera->GetViewAngle()));
  // The view angle is the horizontal one when the camera says so.
  return camera->GetUseHorizontalViewAngle() ? span * px.y() / px.x() : span;
}

// A horizontal bar from x0 to x1 at height y (pixels in the renderer) with a tick at each end.
vtkNew<vtkPolyData> bar_polydata(double x0, double x1, double y) {
  constexpr double tick = 7.0;
  vtkNew<vtkPoints> points;
  for (const double x : {x0, x1}) {
    points->InsertNextPoint(x, y - tick, 0.0);
    points->InsertNextPoint(x, y + tick, 0.0);
  }
  points->InsertNextPoint(x0, y, 0.0);
  points->InsertNextPoint(x1, y, 0.0);
  vtkNew<vtkCellArray> lines;
  for (const vtkIdType a : {0, 2, 4}) {
    const vtkIdType ids[2] = {a, a + 1};
    lines->InsertNextCell(2, ids);
  }
  vtkNew<vtkPolyData> data;
  data->SetPoints(points);
  data->SetLines(lines);
  return data;
}

// The rectangle [x0, x1] x [y0, y1] as one polygon.
vtkNew<vtkPolyData> rectangle(double x0, double y0, double x1, double y1) {
  vtkNew<vtkPoints> points;
  for (const auto& [x, y] : {std::pair{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}) points->InsertNextPoint(x, y, 0.0);
  vtkNew<vtkCellArray> cells;
  const vtkIdType ids[4] = {0, 1, 2, 3};
  cells->InsertNextCell(4, ids);
  vtkNew<vtkPolyData> data;
  data->SetPoints(points);
  data->SetPolys(cells);
  return data;
}

// A square of side 2 about the origin in the given colour: a legend entry's swatch (the box
// scales it); the colour rides on the square as a cell scalar so that the entry's text keeps
// the legend's dark ink (an entry colour would tint the text, and light tags would not show).
vtkNew<vtkPolyData> swatch(const std::array<double, 3>& colour) {
  vtkNew<vtkPolyData> square = rectangle(-1.0, -1.0, 1.0, 1.0);
  vtkNew<vtkUnsignedCharArray> rgb;
  rgb->SetNumberOfComponents(3);
  const unsigned char c[3] = {static_cast<unsigned char>(std::lround(255.0 * colour[0])),
                              static_cast<unsigned char>(std::lround(255.0 * colour[1])),
                              static_cast<unsigned char>(std::lround(255.0 * colour[2]))};
  rgb->InsertNextTypedTuple(c);
  square->GetCellData()->SetScalars(rgb);
  return square;
}

// A white, slightly see-through panel over `r`'s pixels [x0, x1] x [y0, y1], under an annotation
// that may sit over the scene (the triad's renderer draws no background of its own).
void add_backing(vtkRenderer* r, double x0, double y0, double x1, double y1) {
  vtkNew<vtkPolyDataMapper2D> mapper;
  mapper->SetInputData(rectangle(x0, y0, x1, y1));
  vtkNew<vtkActor2D> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(1.0, 1.0, 1.0);
  actor->GetProperty()->SetOpacity(0.8);
  r->AddActor2D(actor);
}

// A line of text whose bottom centre is at (x, y) in `r`'s pixels.
void add_centred_text(vtkRenderer* r, const std::string& text, double x, double y) {
  vtkNew<vtkTextActor> label;
  label->SetInput(text.c_str());
  set_text(label->GetTextProperty(), 20);
  label->GetTextProperty()->SetJustificationToCentered();
  label->GetPositionCoordinate()->SetCoordinateSystemToViewport();
  label->GetPositionCoordinate()->SetValue(x, y);
  r->AddActor2D(label);
}

void style_axis_label(vtkCaptionActor2D* label) {
  set_text(label->GetCaptionTextProperty(), 20);
  // A caption scales its text with the (small) corner renderer unless told not to.
  label->GetTextActor()->SetTextScaleModeToNone();
}

}  // namespace

double round_length_m(double at_most_m) {
  const double decade = std::pow(10.0, std::floor(std::log10(at_most_m)));
  for (const double mantissa : {5.0, 2.0}) {
    // The tolerance keeps 2 m and 5 m themselves from losing to rounding in log10 and pow.
    if (mantissa * decade <= at_most_m * (1.0 + 1e-9)) return mantissa * decade;
  }
  return decade;
}

void add_colour_bar(vtkRenderer* r, vtkScalarsToColors* colours, const std::string& title) {
  // Laid out in pixels, with the title as a text of its own: the bar's own title and background
  // do not keep to its box once the font sizes are fixed, and the panel must hold them all.
  const Eigen::Vector2d px = size_px(r);
  const double x1 = px.x() - margin_px, x0 = x1 - 160.0, y0 = 0.2 * px.y(), y1 = 0.8 * px.y();
  add_backing(r, x0, y0 - 24.0, x1, y1 + 44.0);
  vtkNew<vtkScalarBarActor> bar;
  bar->SetLookupTable(colours);
  bar->SetOrientationToVertical();
  bar->SetNumberOfLabels(6);
  bar->SetLabelFormat("%g");
  bar->UnconstrainedFontSizeOn();  // fixed sizes: left to itself the bar sizes its text from its box
  set_text(bar->GetLabelTextProperty(), 18);
  bar->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  bar->GetPositionCoordinate()->SetValue((x0 + 16.0) / px.x(), y0 / px.y());
  bar->SetWidth(120.0 / px.x());
  bar->SetHeight((y1 - y0) / px.y());
  r->AddActor2D(bar);
  add_centred_text(r, title, 0.5 * (x0 + x1), y1 + 14.0);
}

void add_length_scale(vtkRenderer* r, const Eigen::Vector3d& at, const std::string& where) {
  const Eigen::Vector2d px = size_px(r);
  const double px_per_m = px.y() / visible_height_m(r->GetActiveCamera(), at, px);
  const double length_m = round_length_m(0.2 * px.x() / px_per_m);
  // Right-aligned with a margin that leaves room under a colour bar's labels.
  const double x1 = px.x() - 10.0 * margin_px, x0 = x1 - length_m * px_per_m, y = 3.0 * margin_px;
  vtkNew<vtkPolyDataMapper2D> mapper;
  mapper->SetInputData(bar_polydata(x0, x1, y));
  vtkNew<vtkActor2D> bar;
  bar->SetMapper(mapper);
  bar->GetProperty()->SetColor(ink[0], ink[1], ink[2]);
  bar->GetProperty()->SetLineWidth(3.0f);
  r->AddActor2D(bar);
  add_centred_text(r, fmt::format("{:g} m {}", length_m, where), 0.5 * (x0 + x1), y + 12.0);
}

void add_orientation_triad(vtkRenderWindow* window, vtkRenderer* r) {
  const Eigen::Vector2d px = size_px(r);
  const int* window_px = window->GetSize();
  const double side_px = std::clamp(0.2 * std::min(px.x(), px.y()), 110.0, 190.0);
  const double* vp = r->GetViewport();
  vtkNew<vtkRenderer> corner;
  corner->SetViewport(vp[0], vp[3] - side_px / window_px[1], vp[0] + side_px / window_px[0], vp[3]);
  corner->SetLayer(1);  // drawn over `r` without clearing it
  corner->InteractiveOff();
  window->SetNumberOfLayers(std::max(2, window->GetNumberOfLayers()));
  add_backing(r, 0.0, px.y() - side_px, side_px, px.y());

  vtkNew<vtkAxesActor> axes;
  axes->SetXAxisLabelText("x");
  axes->SetYAxisLabelText("y (up)");
  axes->SetZAxisLabelText("z");
  // VTK's yellow y does not show on white: red, green, blue for x, y, z.
  axes->GetYAxisShaftProperty()->SetColor(0.1, 0.6, 0.1);
  axes->GetYAxisTipProperty()->SetColor(0.1, 0.6, 0.1);
  axes->GetZAxisShaftProperty()->SetColor(0.1, 0.2, 0.9);
  axes->GetZAxisTipProperty()->SetColor(0.1, 0.2, 0.9);
  for (vtkCaptionActor2D* label :
       {axes->GetXAxisCaptionActor2D(), axes->GetYAxisCaptionActor2D(), axes->GetZAxisCaptionActor2D()}) {
    style_axis_label(label);
  }
  corner->AddActor(axes);

  // The scene's direction of view and up, without its perspective, centred on the origin: the
  // unit arrows may point any way, and a parallel scale of 1.15 leaves room for their labels
  // (ResetCamera would fit the labels' bounds too and draw the triad a third of the size).
  vtkCamera* scene = r->GetActiveCamera();
  double look[3];
  scene->GetDirectionOfProjection(look);
  vtkCamera* camera = corner->GetActiveCamera();
  camera->ParallelProjectionOn();
  camera->SetParallelScale(1.15);
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  camera->SetPosition(-10.0 * look[0], -10.0 * look[1], -10.0 * look[2]);
  camera->SetViewUp(scene->GetViewUp());
  camera->SetClippingRange(5.0, 15.0);
  window->AddRenderer(corner);
}

void add_legend(vtkRenderer* r, const std::vector<LegendEntry>& entries) {
  if (entries.empty()) return;
  const Eigen::Vector2d px = size_px(r);
  const double row_px = 24.0, width_px = 200.0;
  vtkNew<vtkLegendBoxActor> legend;
  legend->SetNumberOfEntries(static_cast<int>(entries.size()));
  double no_tint[3] = {-1.0, -1.0, -1.0};  // the swatch's own scalars colour it
  for (std::size_t i = 0; i < entries.size(); ++i) {
    legend->SetEntry(static_cast<int>(i), swatch(entries[i].colour), entries[i].name.c_str(), no_tint);
  }
  set_text(legend->GetEntryTextProperty(), 18);
  legend->BorderOn();
  legend->GetProperty()->SetColor(ink[0], ink[1], ink[2]);
  legend->SetPadding(6);
  legend->UseBackgroundOn();  // legible where the legend sits over the scene
  legend->SetBackgroundColor(1.0, 1.0, 1.0);
  legend->SetBackgroundOpacity(0.8);
  const double height_px = row_px * static_cast<double>(entries.size()) + 12.0;
  legend->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  legend->GetPositionCoordinate()->SetValue(1.0 - (width_px + margin_px) / px.x(), 1.0 - (height_px + margin_px) / px.y());
  legend->SetWidth(width_px / px.x());
  legend->SetHeight(height_px / px.y());
  r->AddActor2D(legend);
}

}  // namespace evtol::app
