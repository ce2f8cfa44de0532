// An RGB(A) image in memory, top row first: what a renderer reads back and text is drawn on.
#pragma once

#include <cstdint>
#include <vector>

namespace mpo::plot {

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  // width * height * 4
};

}  // namespace mpo::plot
