#include "render_caption.hpp"

#include <opencv2/imgproc.hpp>
#include <sstream>
#include <stdexcept>

namespace plocrl {

namespace {

constexpr int caption_font = cv::FONT_HERSHEY_SIMPLEX;

int text_width(const std::string& text) {
  int baseline = 0;
  return cv::getTextSize(text, caption_font, caption_font_scale, 1, &baseline).width;
}

std::string drawable(const std::string& text) {
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c >= 0x20 && c < 0x7f) {
      out += char(c);
    } else if (c >= 0xc0) {
      out += '?';  // the lead byte of a UTF-8 sequence; its continuation bytes are dropped
    } else if (c < 0x80) {
      out += ' ';  // a control character
    }
  }
  return out;
}

}  // namespace

std::vector<std::string> wrap_caption(const std::vector<std::string>& lines, int width) {
  if (width < 1) throw std::invalid_argument("wrap_caption: width must be positive, got " + std::to_string(width));
  const int room = std::max(1, width - 2 * caption_margin);
  std::vector<std::string> out;
  for (const std::string& raw : lines) {
    std::istringstream words(drawable(raw));
    std::string word, line;
    bool any = false;
    while (words >> word) {
      any = true;
      const std::string longer = line.empty() ? word : line + ' ' + word;
      if (line.empty() || text_width(longer) <= room) {
        line = longer;
      } else {
        out.push_back(line);
        line = word;
      }
    }
    out.push_back(any ? line : std::string());
  }
  return out;
}

cv::Mat add_caption(const cv::Mat& picture, const std::vector<std::string>& lines) {
  if (picture.empty() || picture.type() != CV_8UC3)
    throw std::invalid_argument("add_caption: the picture must be a non-empty 8-bit BGR image");
  if (lines.empty()) return picture.clone();
  const std::vector<std::string> wrapped = wrap_caption(lines, picture.cols);
  const int strip_height = int(wrapped.size()) * caption_line_height + 2 * caption_margin;
  cv::Mat out(picture.rows + strip_height, picture.cols, CV_8UC3, cv::Scalar(0, 0, 0));
  picture.copyTo(out(cv::Rect(0, 0, picture.cols, picture.rows)));
  for (std::size_t i = 0; i < wrapped.size(); ++i) {
    // baseline of line i: its cell's bottom minus the descent
    const int y = picture.rows + caption_margin + int(i + 1) * caption_line_height - 4;
    cv::putText(out, wrapped[i], cv::Point(caption_margin, y), caption_font, caption_font_scale,
                cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
  }
  return out;
}

}  // namespace plocrl
