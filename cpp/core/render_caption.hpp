#pragma once
// A caption under a picture (classify's explanation picture: the class and
// the clause that decided it): lines of text wrapped at spaces to the
// picture's width, white on black in a strip appended below it.

#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace plocrl {

constexpr double caption_font_scale = 0.4;  // FONT_HERSHEY_SIMPLEX, as the region numbers
constexpr int caption_line_height = 16;     // pixels per line
constexpr int caption_margin = 4;           // pixels left of the text and above/below the block

// The lines wrapped at spaces so that each fits in `width` pixels at the
// caption's font (a word wider than that stays whole, on its own line).
// Characters outside printable ASCII, which the Hershey fonts cannot draw,
// become '?'. Empty input lines are kept as empty lines. Throws
// std::invalid_argument for a width < 1.
std::vector<std::string> wrap_caption(const std::vector<std::string>& lines, int width);

// `picture` (CV_8UC3, not empty) with the wrapped lines below it: the
// result has the picture's width and caption_line_height pixels per
// wrapped line plus 2 * caption_margin more rows; the picture's pixels are
// unchanged. No lines: a copy of the picture. Throws std::invalid_argument
// for an empty picture or another type.
cv::Mat add_caption(const cv::Mat& picture, const std::vector<std::string>& lines);

}  // namespace plocrl
