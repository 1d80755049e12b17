// check_screenshot FILE.png [PANELS]: exits 0 when the image is a real render: not blank,
// and each of PANELS equal-width vertical strips (default 2: source and target side by
// side) holds a clearly visible shape (>= 2% of its pixels differ from the background).
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <vector>

int
main (int argc, char** argv)
{
  if (argc < 2)
  {
    std::cerr << "usage: check_screenshot FILE.png [PANELS]\n";
    return 2;
  }
  const int panels = argc > 2 ? std::atoi (argv[2]) : 2;
  vtkNew<vtkPNGReader> reader;
  if (!reader->CanReadFile (argv[1]))
  {
    std::cerr << argv[1] << ": not a readable PNG\n";
    return 1;
  }
  reader->SetFileName (argv[1]);
  reader->Update ();
  vtkImageData* image = reader->GetOutput ();
  int dims[3];
  image->GetDimensions (dims);
  const int channels = image->GetNumberOfScalarComponents ();
  if (dims[0] < 100 || dims[1] < 100 || channels < 3)
  {
    std::cerr << argv[1] << ": " << dims[0] << " x " << dims[1] << " with " << channels << " channels is not a render\n";
    return 1;
  }
  // The background is the colour of the top-left pixel; count pixels that differ from it.
  auto pixel = [&] (int x, int y, int c) {
    return static_cast<int> (static_cast<unsigned char*> (image->GetScalarPointer (x, y, 0))[c]);
  };
  const int bg[3] = {pixel (0, dims[1] - 1, 0), pixel (0, dims[1] - 1, 1), pixel (0, dims[1] - 1, 2)};
  std::vector<long> foreground (static_cast<std::size_t> (panels), 0);
  for (int y = 0; y < dims[1]; ++y)
    for (int x = 0; x < dims[0]; ++x)
    {
      int diff = 0;
      for (int c = 0; c < 3; ++c)
        diff += std::abs (pixel (x, y, c) - bg[c]);
      if (diff > 30)
        ++foreground[static_cast<std::size_t> (std::min (panels - 1, x * panels / dims[0]))];
    }
  bool ok = true;
  const long strip = static_cast<long> (dims[0] / panels) * dims[1];
  for (int p = 0; p < panels; ++p)
  {
    const double fraction = static_cast<double> (foreground[static_cast<std::size_t> (p)]) / strip;
    std::cout << "panel " << p << ": " << 100.0 * fraction << "% foreground\n";
    ok = ok && fraction >= 0.02;
  }
  std::cout << (ok ? "a real render" : "blank or missing a shape") << "\n";
  return ok ? 0 : 1;
}
