// make_tiny_benchmark DIR [SHAPES] [VERTICES]: writes a generated benchmark folder (see support/tiny_benchmark.h).
#include "../support/tiny_benchmark.h"

#include <iostream>
#include <string>

int
main (int argc, char** argv)
{
  if (argc < 2)
  {
    std::cerr << "usage: make_tiny_benchmark DIR [SHAPES] [VERTICES]\n";
    return 2;
  }
  sgsoft_test::writeTinyBenchmark (argv[1], argc > 2 ? std::stoi (argv[2]) : 3, argc > 3 ? std::stoi (argv[3]) : 400);
  return 0;
}
