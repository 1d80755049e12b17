#include <pcl_sgsoft/vis/line_plot.h>
#include <pcl_sgsoft/atomic_file.h>

#include <vtkAxis.h>
#include <vtkChartLegend.h>
#include <vtkChartXY.h>
#include <vtkContextScene.h>
#include <vtkContextView.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkPlot.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>
#include <vtkWindowToImageFilter.h>

#include <array>
#include <stdexcept>

namespace pcl {
namespace sgsoft {
namespace {

/** A table of one series: column 0 its x, column 1 its y (named after the series, for the legend). */
vtkSmartPointer<vtkTable>
seriesTable (const PlotSeries& s)
{
  if (s.x.size () != s.y.size ())
    throw std::invalid_argument ("drawLinePlot: series '" + s.label + "' has " + std::to_string (s.x.size ()) +
                                 " x values and " + std::to_string (s.y.size ()) + " y values");
  vtkNew<vtkDoubleArray> x, y;
  x->SetName ("x");
  y->SetName (s.label.c_str ());
  for (std::size_t i = 0; i < s.x.size (); ++i)
  {
    x->InsertNextValue (s.x[i]);
    y->InsertNextValue (s.y[i]);
  }
  auto table = vtkSmartPointer<vtkTable>::New ();
  table->AddColumn (x);
  table->AddColumn (y);
  return table;
}

} // namespace

void
drawLinePlot (const std::string& path, const std::vector<PlotSeries>& series, const std::string& x_label,
              const std::string& y_label, int width, int height, bool fixed_y_range)
{
  static const std::array<std::array<unsigned char, 3>, 6> colours{
      {{31, 119, 180}, {214, 39, 40}, {44, 160, 44}, {255, 127, 14}, {148, 103, 189}, {140, 86, 75}}};
  vtkNew<vtkContextView> view;
  view->GetRenderer ()->SetBackground (1.0, 1.0, 1.0);
  view->GetRenderWindow ()->SetOffScreenRendering (1);
  view->GetRenderWindow ()->SetSize (width, height);
  vtkNew<vtkChartXY> chart;
  view->GetScene ()->AddItem (chart);
  chart->SetShowLegend (true);
  chart->GetLegend ()->SetHorizontalAlignment (vtkChartLegend::RIGHT);
  chart->GetLegend ()->SetVerticalAlignment (vtkChartLegend::BOTTOM);
  chart->GetAxis (vtkAxis::BOTTOM)->SetTitle (x_label);
  chart->GetAxis (vtkAxis::LEFT)->SetTitle (y_label);
  if (fixed_y_range)
  {
    chart->GetAxis (vtkAxis::LEFT)->SetBehavior (vtkAxis::FIXED);
    chart->GetAxis (vtkAxis::LEFT)->SetRange (0.0, 1.0);
  }
  std::vector<vtkSmartPointer<vtkTable>> tables; // the plots read them when the view renders
  for (std::size_t k = 0; k < series.size (); ++k)
  {
    tables.push_back (seriesTable (series[k]));
    vtkPlot* line = chart->AddPlot (vtkChart::LINE);
    line->SetInputData (tables.back (), 0, 1);
    const auto& c = colours[k % colours.size ()];
    line->SetColor (c[0], c[1], c[2], 255);
    line->SetWidth (2.0f);
  }
  view->GetRenderWindow ()->Render ();
  vtkNew<vtkWindowToImageFilter> image;
  image->SetInput (view->GetRenderWindow ());
  image->ReadFrontBufferOff ();
  image->Update ();
  replaceFileAtomically (path, [&] (const std::string& temporary) {
    vtkNew<vtkPNGWriter> writer;
    writer->SetFileName (temporary.c_str ());
    writer->SetInputConnection (image->GetOutputPort ());
    writer->Write ();
    if (writer->GetErrorCode () != 0)
      throw std::runtime_error (path + ": cannot write the plot");
  });
}

void
writeCurvePlot (const std::string& path, const std::vector<DatasetResult>& results)
{
  std::vector<PlotSeries> series;
  for (const auto& r : results)
  {
    PlotSeries p;
    p.label = r.dataset + " " + r.method;
    for (double t : r.thresholds)
      p.x.push_back (100.0 * t);
    p.y = r.curve;
    series.push_back (p);
  }
  drawLinePlot (path, series, "geodesic error / sqrt(area), x100", "fraction of correspondences", 900, 600, true);
}

} // namespace sgsoft
} // namespace pcl
