#pragma once
// A 5 x 7 bitmap font for the labels of mps render: digits, lower-case
// letters (upper case is drawn as lower case) and a little punctuation.
// Each glyph is 7 rows, bit 4 the leftmost column.
#include <cstdint>

namespace mps::app {

/// The 7 rows of c, or nullptr for a character without a glyph (a space).
const std::uint8_t* glyph(char c);

}  // namespace mps::app
