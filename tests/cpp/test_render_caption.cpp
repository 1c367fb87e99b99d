// Captions under pictures (classify's explanation picture): wrapping at
// spaces to the width, the strip's size, text drawn, bad input refused.
#include "render_caption.hpp"

#include <doctest/doctest.h>

#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>
#include <vector>

using namespace plocrl;

namespace {

int width_of(const std::string& text) {
  int baseline = 0;
  return cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, caption_font_scale, 1, &baseline).width;
}

}  // namespace

TEST_CASE("Caption/WrapsAtSpacesToTheWidth") {
  const std::string clause = "class(ball, A) :- member(B, A), normal_spherical_theta(B, '-90 +/- 15'), "
                             "member(C, A), angle(B, C, '45 +/- 15').";
  const std::vector<std::string> wrapped = wrap_caption({"class: ball", clause}, 200);
  REQUIRE(wrapped.size() >= 4);
  CHECK(wrapped[0] == "class: ball");
  std::string joined;
  for (std::size_t i = 1; i < wrapped.size(); ++i) {
    CHECK(width_of(wrapped[i]) <= 200 - 2 * caption_margin);
    joined += (i > 1 ? " " : "") + wrapped[i];
  }
  CHECK(joined == clause);  // nothing lost, words kept whole
  // Wide enough: one line each.
  CHECK(wrap_caption({"class: ball", clause}, 4000).size() == 2);
  // A word wider than the picture stays whole on its own line.
  CHECK(wrap_caption({"a verylongwordthatcannotfit b"}, 40) ==
        std::vector<std::string>{"a", "verylongwordthatcannotfit", "b"});
  CHECK_THROWS_AS(wrap_caption({"x"}, 0), std::invalid_argument);
}

TEST_CASE("Caption/NonAsciiBecomesQuestionMark") {
  // '90 ± 15': the Hershey fonts have no '±'.
  CHECK(wrap_caption({"angle(B, C, '90 \xc2\xb1 15')"}, 4000) ==
        std::vector<std::string>{"angle(B, C, '90 ? 15')"});
}

TEST_CASE("Caption/StripBelowThePictureHoldsTheText") {
  const cv::Mat picture(50, 300, CV_8UC3, cv::Scalar(0, 200, 0));
  const cv::Mat out = add_caption(picture, {"class: ball", "class(ball, A) :- member(B, A)."});
  CHECK(out.cols == 300);
  CHECK(out.rows == 50 + 2 * caption_line_height + 2 * caption_margin);
  cv::Mat diff;
  cv::absdiff(out(cv::Rect(0, 0, 300, 50)), picture, diff);
  CHECK(cv::countNonZero(diff.reshape(1)) == 0);  // the picture is unchanged
  // White text in each line's band of the strip, black elsewhere.
  for (int line = 0; line < 2; ++line) {
    const cv::Rect band(0, 50 + caption_margin + line * caption_line_height, 300, caption_line_height);
    cv::Mat grey;
    cv::cvtColor(out(band), grey, cv::COLOR_BGR2GRAY);
    CHECK(cv::countNonZero(grey > 128) > 20);
  }
  CHECK(add_caption(picture, {}).rows == 50);
  CHECK_THROWS_AS(add_caption(cv::Mat(), {"x"}), std::invalid_argument);
  CHECK_THROWS_AS(add_caption(cv::Mat(5, 5, CV_8UC1), {"x"}), std::invalid_argument);
}
