#include <pcl_sgsoft/eval/curve_plot.h>

#include <vtkFreeTypeTools.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkStdString.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace pcl {
namespace sgsoft {
namespace {

using Rgb = std::array<unsigned char, 3>;

/** An RGB canvas with y pointing up (VTK's image convention). */
class Canvas
{
public:
  Canvas (int w, int h) : w_ (w), h_ (h)
  {
    image_->SetDimensions (w, h, 1);
    image_->AllocateScalars (VTK_UNSIGNED_CHAR, 3);
    std::fill_n (pixels (), w * h * 3, static_cast<unsigned char> (255));
  }

  void
  blend (int x, int y, const Rgb& c, double alpha = 1.0)
  {
    if (x < 0 || y < 0 || x >= w_ || y >= h_)
      return;
    unsigned char* p = pixels () + 3 * (y * w_ + x);
    for (int k = 0; k < 3; ++k)
      p[k] = static_cast<unsigned char> (std::lround (alpha * c[k] + (1.0 - alpha) * p[k]));
  }

  void
  line (double x0, double y0, double x1, double y1, const Rgb& c, int thickness = 1)
  {
    const int steps = static_cast<int> (std::ceil (std::max (std::abs (x1 - x0), std::abs (y1 - y0)))) + 1;
    for (int i = 0; i <= steps; ++i)
    {
      const double t = static_cast<double> (i) / steps;
      const int x = static_cast<int> (std::lround (x0 + t * (x1 - x0)));
      const int y = static_cast<int> (std::lround (y0 + t * (y1 - y0)));
      for (int dx = -(thickness / 2); dx <= (thickness - 1) / 2; ++dx)
        for (int dy = -(thickness / 2); dy <= (thickness - 1) / 2; ++dy)
          blend (x + dx, y + dy, c);
    }
  }

  /** Draws text with its anchor at (x, y); align 0 = left, 0.5 = centre, 1 = right. */
  void
  text (const std::string& s, int x, int y, double align = 0.0, int size = 14, double angle = 0.0)
  {
    vtkNew<vtkTextProperty> prop;
    prop->SetFontSize (size);
    prop->SetColor (0.1, 0.1, 0.1);
    prop->SetOrientation (angle);
    vtkNew<vtkImageData> glyphs;
    int dims[2] = {0, 0};
    if (!vtkFreeTypeTools::GetInstance ()->RenderString (prop, vtkStdString (s), 72, glyphs, dims))
      return;
    int extent[6];
    glyphs->GetExtent (extent);
    const int gw = extent[1] - extent[0] + 1;
    const int ox = x - static_cast<int> (align * (angle == 0.0 ? dims[0] : 0));
    const int oy = y - static_cast<int> (angle == 0.0 ? dims[1] / 2 : align * dims[1]);
    const int comps = glyphs->GetNumberOfScalarComponents ();
    auto* g = static_cast<unsigned char*> (glyphs->GetScalarPointer ());
    for (int j = 0; j <= extent[3] - extent[2]; ++j)
      for (int i = 0; i < gw; ++i)
      {
        const unsigned char* px = g + comps * (j * gw + i);
        const double a = comps == 4 ? px[3] / 255.0 : 1.0;
        if (a > 0)
          blend (ox + i, oy + j, Rgb{px[0], px[1], px[2]}, a);
      }
  }

  void
  save (const std::string& path)
  {
    vtkNew<vtkPNGWriter> writer;
    writer->SetFileName (path.c_str ());
    writer->SetInputData (image_);
    writer->Write ();
    if (writer->GetErrorCode () != 0)
      throw std::runtime_error (path + ": cannot write PNG");
  }

private:
  unsigned char*
  pixels ()
  {
    return static_cast<unsigned char*> (image_->GetScalarPointer ());
  }
  int w_, h_;
  vtkNew<vtkImageData> image_;
};

const std::array<Rgb, 8> kPalette{{{31, 119, 180}, {214, 39, 40}, {44, 160, 44}, {255, 127, 14},
                                   {148, 103, 189}, {140, 86, 75}, {227, 119, 194}, {23, 190, 207}}};

std::string
tickLabel (double v)
{
  std::ostringstream s;
  s << std::setprecision (3) << v;
  return s.str ();
}

} // namespace

void
drawLinePlot (const std::string& path, const std::vector<PlotSeries>& series, const std::string& x_label,
              const std::string& y_label, int width, int height)
{
  Canvas canvas (width, height);
  const int left = 80, right = width - 20, bottom = 60, top = height - 20;
  double x_max = 0, y_max = 0;
  for (const auto& s : series)
  {
    for (double v : s.x)
      x_max = std::max (x_max, v);
    for (double v : s.y)
      y_max = std::max (y_max, v);
  }
  x_max = x_max > 0 ? x_max : 1.0;
  y_max = y_max > 0 ? (y_max <= 1.0 ? 1.0 : y_max) : 1.0;
  const auto px = [&] (double x) { return left + (right - left) * x / x_max; };
  const auto py = [&] (double y) { return bottom + (top - bottom) * y / y_max; };

  const Rgb grid{225, 225, 225}, axis{60, 60, 60};
  for (int i = 0; i <= 5; ++i)
  {
    const double xv = x_max * i / 5.0, yv = y_max * i / 5.0;
    canvas.line (px (xv), bottom, px (xv), top, grid);
    canvas.line (left, py (yv), right, py (yv), grid);
    canvas.text (tickLabel (xv), static_cast<int> (px (xv)), bottom - 14, 0.5, 12);
    canvas.text (tickLabel (yv), left - 8, static_cast<int> (py (yv)), 1.0, 12);
  }
  canvas.line (left, bottom, right, bottom, axis, 2);
  canvas.line (left, bottom, left, top, axis, 2);
  canvas.text (x_label, (left + right) / 2, 18, 0.5, 14);
  canvas.text (y_label, 22, (bottom + top) / 2, 0.5, 14, 90.0);

  for (std::size_t k = 0; k < series.size (); ++k)
  {
    const auto& s = series[k];
    const Rgb& c = kPalette[k % kPalette.size ()];
    for (std::size_t i = 1; i < std::min (s.x.size (), s.y.size ()); ++i)
      canvas.line (px (s.x[i - 1]), py (s.y[i - 1]), px (s.x[i]), py (s.y[i]), c, 3);
    // Bottom right: cumulative curves rise towards the top left, so the legend stays clear of them.
    const int ly = bottom + 24 + 22 * static_cast<int> (series.size () - 1 - k);
    canvas.line (right - 260, ly, right - 225, ly, c, 3);
    canvas.text (s.label, right - 215, ly, 0.0, 14);
  }
  canvas.save (path);
}

} // namespace sgsoft
} // namespace pcl
