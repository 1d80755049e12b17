#include <pcl_sgsoft/vis/shape_scene.h>
#include <pcl_sgsoft/atomic_file.h>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataNormals.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <stdexcept>

namespace pcl {
namespace sgsoft {
namespace {

vtkSmartPointer<vtkActor>
shapeActor (const SceneShape& shape, double point_size)
{
  const Surface& s = shape.surface;
  vtkNew<vtkPoints> points;
  points->SetNumberOfPoints (s.numVertices ());
  for (int i = 0; i < s.numVertices (); ++i)
  {
    const Eigen::RowVector3d p = s.vertices.row (i) + shape.offset;
    points->SetPoint (i, p.x (), p.y (), p.z ());
  }
  vtkNew<vtkPolyData> poly;
  poly->SetPoints (points);
  vtkNew<vtkCellArray> cells;
  if (s.isPointCloud ())
  {
    for (vtkIdType i = 0; i < s.numVertices (); ++i)
      cells->InsertNextCell (1, &i);
    poly->SetVerts (cells);
  }
  else
  {
    for (int f = 0; f < s.numFaces (); ++f)
    {
      const vtkIdType ids[3] = {s.faces (f, 0), s.faces (f, 1), s.faces (f, 2)};
      cells->InsertNextCell (3, ids);
    }
    poly->SetPolys (cells);
  }
  vtkNew<vtkUnsignedCharArray> rgb;
  rgb->SetName ("colours");
  rgb->SetNumberOfComponents (3);
  rgb->SetNumberOfTuples (s.numVertices ());
  for (int i = 0; i < s.numVertices (); ++i)
    for (int k = 0; k < 3; ++k)
      rgb->SetComponent (i, k, shape.colours.rows () == s.numVertices () ? shape.colours (i, k) : 200);
  poly->GetPointData ()->SetScalars (rgb);

  vtkNew<vtkPolyDataMapper> mapper;
  if (s.isPointCloud ())
    mapper->SetInputData (poly);
  else
  {
    // Smooth shading needs vertex normals; splitting is off so colours stay per vertex.
    vtkNew<vtkPolyDataNormals> normals;
    normals->SetInputData (poly);
    normals->SplittingOff ();
    normals->ConsistencyOff ();
    normals->Update ();
    mapper->SetInputConnection (normals->GetOutputPort ());
  }
  mapper->SetColorModeToDirectScalars ();
  mapper->ScalarVisibilityOn ();
  vtkSmartPointer<vtkActor> actor = vtkSmartPointer<vtkActor>::New ();
  actor->SetMapper (mapper);
  actor->GetProperty ()->SetPointSize (static_cast<float> (point_size));
  actor->GetProperty ()->SetInterpolationToPhong ();
  return actor;
}

vtkSmartPointer<vtkActor>
linesActor (const std::vector<SceneLine>& lines)
{
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> cells;
  vtkNew<vtkUnsignedCharArray> rgb;
  rgb->SetNumberOfComponents (3);
  for (const auto& l : lines)
  {
    const vtkIdType a = points->InsertNextPoint (l.from.x (), l.from.y (), l.from.z ());
    const vtkIdType b = points->InsertNextPoint (l.to.x (), l.to.y (), l.to.z ());
    const vtkIdType ids[2] = {a, b};
    cells->InsertNextCell (2, ids);
    rgb->InsertNextTypedTuple (l.colour.data ());
  }
  vtkNew<vtkPolyData> poly;
  poly->SetPoints (points);
  poly->SetLines (cells);
  poly->GetCellData ()->SetScalars (rgb);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData (poly);
  mapper->SetColorModeToDirectScalars ();
  vtkSmartPointer<vtkActor> actor = vtkSmartPointer<vtkActor>::New ();
  actor->SetMapper (mapper);
  actor->GetProperty ()->SetLineWidth (1.5f);
  actor->GetProperty ()->LightingOff ();
  return actor;
}

vtkSmartPointer<vtkRenderer>
buildRenderer (const std::vector<SceneShape>& shapes, const std::vector<SceneLine>& lines, const SceneOptions& o)
{
  vtkSmartPointer<vtkRenderer> renderer = vtkSmartPointer<vtkRenderer>::New ();
  renderer->SetBackground (1.0, 1.0, 1.0);
  for (const auto& s : shapes)
    if (s.surface.numVertices () > 0)
      renderer->AddActor (shapeActor (s, o.point_size));
  if (!lines.empty ())
    renderer->AddActor (linesActor (lines));
  vtkCamera* camera = renderer->GetActiveCamera ();
  camera->SetFocalPoint (0, 0, 0);
  camera->SetPosition (-o.view_direction.x (), -o.view_direction.y (), -o.view_direction.z ());
  camera->SetViewUp (o.view_up.x (), o.view_up.y (), o.view_up.z ());
  // Parallel projection framed on the scene's bounds: shapes fill the image whatever the layout.
  renderer->ResetCamera ();
  camera->ParallelProjectionOn ();
  double b[6];
  renderer->ComputeVisiblePropBounds (b);
  const Eigen::Vector3d up = o.view_up.transpose ().normalized ();
  const Eigen::Vector3d right = up.cross (-o.view_direction.transpose ().normalized ());
  double up_extent = 0, right_extent = 0;
  for (int corner = 0; corner < 8; ++corner)
  {
    const Eigen::Vector3d c (b[corner & 1], b[2 + ((corner >> 1) & 1)], b[4 + ((corner >> 2) & 1)]);
    const Eigen::Vector3d centre (0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]));
    up_extent = std::max (up_extent, std::abs ((c - centre).dot (up)));
    right_extent = std::max (right_extent, std::abs ((c - centre).dot (right)));
  }
  const double aspect = static_cast<double> (o.width) / std::max (1, o.height);
  camera->SetParallelScale (1.04 * std::max (up_extent, right_extent / aspect));
  return renderer;
}

} // namespace

bool
haveDisplay ()
{
  const char* d = std::getenv ("DISPLAY");
  return d && *d;
}

void
renderScenePng (const std::vector<SceneShape>& shapes, const std::vector<SceneLine>& lines, const SceneOptions& o,
                const std::string& png_path)
{
  if (!haveDisplay ())
    throw std::runtime_error ("rendering " + png_path + " needs an X display: run under xvfb-run -a");
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering (1);
  window->SetSize (o.width, o.height);
  window->SetMultiSamples (4);
  window->AddRenderer (buildRenderer (shapes, lines, o));
  window->Render ();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput (window);
  grab->ReadFrontBufferOff ();
  grab->Update ();
  replaceFileAtomically (png_path, [&] (const std::string& temporary) {
    vtkNew<vtkPNGWriter> writer;
    writer->SetFileName (temporary.c_str ());
    writer->SetInputConnection (grab->GetOutputPort ());
    writer->Write ();
    if (writer->GetErrorCode () != 0)
      throw std::runtime_error (png_path + ": cannot write the screenshot");
  });
}

void
showScene (const std::vector<SceneShape>& shapes, const std::vector<SceneLine>& lines, const SceneOptions& o)
{
  if (!haveDisplay ())
    throw std::runtime_error ("an interactive window needs an X display (use --screenshot FILE without one)");
  vtkNew<vtkRenderWindow> window;
  window->SetSize (o.width, o.height);
  window->SetWindowName (o.title.c_str ());
  window->AddRenderer (buildRenderer (shapes, lines, o));
  vtkNew<vtkRenderWindowInteractor> interactor;
  vtkNew<vtkInteractorStyleTrackballCamera> style;
  interactor->SetInteractorStyle (style);
  interactor->SetRenderWindow (window);
  window->Render ();
  interactor->Start ();
}

void
layoutGrid (std::vector<SceneShape>& shapes, int columns, double gap)
{
  columns = std::max (1, columns);
  const int rows = static_cast<int> ((shapes.size () + static_cast<std::size_t> (columns) - 1) / static_cast<std::size_t> (columns));
  double cell_w = 0;
  for (auto& s : shapes)
  {
    if (s.surface.numVertices () == 0)
      continue;
    Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>& v = s.surface.vertices;
    const Eigen::RowVector3d lo = v.colwise ().minCoeff (), hi = v.colwise ().maxCoeff ();
    v.rowwise () -= 0.5 * (lo + hi);
    const double height = std::max (1e-12, hi.y () - lo.y ());
    v /= height;
    cell_w = std::max (cell_w, (hi.x () - lo.x ()) / height);
  }
  cell_w = std::max (cell_w, 0.3) + gap;
  for (std::size_t i = 0; i < shapes.size (); ++i)
  {
    const int r = static_cast<int> (i) / columns, c = static_cast<int> (i) % columns;
    shapes[i].offset = Eigen::RowVector3d ((c - 0.5 * (columns - 1)) * cell_w, (0.5 * (rows - 1) - r) * (1.0 + gap), 0.0);
  }
}


} // namespace sgsoft
} // namespace pcl
