#include "covnav/scenarios/svg_png.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace covnav::scenarios {
namespace {

namespace fs = std::filesystem;

TEST(SvgPng, ConvertsWithoutAShellSoAnyFileNameIsSafe) {
  // A folder name with a quote and a space broke the shell command this replaced.
  const fs::path dir = fs::temp_directory_path() / "covnav svg'png";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path svg = dir / "a'b.svg", png = dir / "a'b.png";
  std::ofstream(svg) << "<svg xmlns='http://www.w3.org/2000/svg' width='10' height='10'>"
                        "<rect width='10' height='10' fill='red'/></svg>\n";
  ASSERT_TRUE(convertSvgToPng(svg.string(), png.string()));  // the CI installs librsvg2-bin
  std::ifstream in(png, std::ios::binary);
  char magic[4] = {};
  in.read(magic, 4);
  EXPECT_EQ(std::string(magic + 1, 3), "PNG");
  EXPECT_FALSE(convertSvgToPng((dir / "missing.svg").string(), (dir / "m.png").string()));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace covnav::scenarios
