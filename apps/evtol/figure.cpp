#include "figure.hpp"

#include <array>
#include <stdexcept>

#include <vtkAxis.h>
#include <vtkChartLegend.h>
#include <vtkChartMatrix.h>
#include <vtkChartXY.h>
#include <vtkContextScene.h>
#include <vtkContextView.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkPen.h>
#include <vtkPlot.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>
#include <vtkVector.h>
#include <vtkWindowToImageFilter.h>

namespace evtol::app {
namespace {

// A colour-blind-safe palette (Okabe–Ito), cycled over the series of a panel.
constexpr std::array<std::array<unsigned char, 3>, 7> palette{{
    {0, 114, 178}, {213, 94, 0}, {0, 158, 115}, {204, 121, 167}, {230, 159, 0}, {86, 180, 233}, {0, 0, 0}}};

void add_series(vtkChartXY& chart, const Series& s, std::size_t index) {
  if (s.x.size() != s.y.size()) {
    throw std::invalid_argument("figure series '" + s.label + "': x and y differ in length");
  }
  vtkNew<vtkTable> table;
  vtkNew<vtkDoubleArray> x;
  x->SetName("x");
  vtkNew<vtkDoubleArray> y;
  y->SetName(s.label.c_str());
  table->AddColumn(x);
  table->AddColumn(y);
  table->SetNumberOfRows(static_cast<vtkIdType>(s.x.size()));
  for (std::size_t i = 0; i < s.x.size(); ++i) {
    table->SetValue(static_cast<vtkIdType>(i), 0, s.x[i]);
    table->SetValue(static_cast<vtkIdType>(i), 1, s.y[i]);
  }
  vtkPlot* line = chart.AddPlot(vtkChart::LINE);
  line->SetInputData(table, 0, 1);
  const auto& c = palette[index % palette.size()];
  line->SetColor(c[0], c[1], c[2], 255);
  line->SetWidth(2.0);
  if (s.dashed) line->GetPen()->SetLineType(vtkPen::DASH_LINE);
}

void style_panel(vtkChartXY& chart, const Panel& panel) {
  chart.SetTitle(panel.title);
  chart.GetTitleProperties()->SetFontSize(16);
  chart.GetAxis(vtkAxis::BOTTOM)->SetTitle(panel.x_label);
  chart.GetAxis(vtkAxis::LEFT)->SetTitle(panel.y_label);
  for (int a : {vtkAxis::BOTTOM, vtkAxis::LEFT}) {
    chart.GetAxis(a)->GetTitleProperties()->SetFontSize(14);
    chart.GetAxis(a)->GetLabelProperties()->SetFontSize(12);
  }
  chart.SetShowLegend(panel.series.size() > 1);
  chart.GetLegend()->SetLabelSize(12);
}

}  // namespace

void write_png(const Figure& figure, const std::filesystem::path& path) {
  if (figure.panels.empty()) throw std::invalid_argument("figure without panels: " + path.string());
  const int columns = std::max(1, std::min<int>(figure.columns, static_cast<int>(figure.panels.size())));
  const int rows = (static_cast<int>(figure.panels.size()) + columns - 1) / columns;

  vtkNew<vtkContextView> view;
  view->GetRenderer()->SetBackground(1.0, 1.0, 1.0);
  vtkRenderWindow* window = view->GetRenderWindow();
  window->SetOffScreenRendering(1);
  window->SetSize(figure.width_px, figure.height_px);
  window->SetMultiSamples(0);

  vtkNew<vtkChartMatrix> matrix;
  matrix->SetSize(vtkVector2i(columns, rows));
  matrix->SetGutter(vtkVector2f(70.0f, 70.0f));
  view->GetScene()->AddItem(matrix);
  for (std::size_t p = 0; p < figure.panels.size(); ++p) {
    const int col = static_cast<int>(p) % columns;
    const int row = rows - 1 - static_cast<int>(p) / columns;  // the matrix counts rows from the bottom
    auto* chart = vtkChartXY::SafeDownCast(matrix->GetChart(vtkVector2i(col, row)));
    if (chart == nullptr) throw std::runtime_error("VTK chart matrix gave no XY chart");
    style_panel(*chart, figure.panels[p]);
    for (std::size_t s = 0; s < figure.panels[p].series.size(); ++s) add_series(*chart, figure.panels[p].series[s], s);
  }

  window->Render();
  save_window_png(window, path, "figure");
}

void save_window_png(vtkRenderWindow* window, const std::filesystem::path& path, std::string_view what) {
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->ReadFrontBufferOff();
  grab->Update();
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(path.string().c_str());
  writer->SetInputConnection(grab->GetOutputPort());
  writer->Write();
  window->Finalize();  // release the GL context before the objects go, in a defined order
  if (writer->GetErrorCode() != 0 || !std::filesystem::exists(path)) {
    throw std::runtime_error("could not write the " + std::string(what) + " " + path.string());
  }
}

}  // namespace evtol::app
