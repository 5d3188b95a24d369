#include "launcher/plot_axes.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <opencv2/imgproc.hpp>
#include <sstream>

namespace mrslam::launcher {
namespace {

const cv::Scalar kBlack(0, 0, 0);
const cv::Scalar kGridGrey(225, 225, 225);

// A tick value with as many decimals as the step needs (none for whole numbers).
std::string TickLabel(double value, double step) {
  const int decimals = step >= 1.0 ? 0 : static_cast<int>(std::ceil(-std::log10(step)));
  std::ostringstream out;
  out << std::fixed << std::setprecision(decimals) << value;
  return out.str();
}

int TextWidth(const std::string& text, double scale) {
  int baseline = 0;
  return cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, scale, 1, &baseline).width;
}

void DrawXTicks(cv::Mat* image, const PlotFrame& frame) {
  const std::vector<double> ticks = NiceTicks(frame.x_max, 8);
  const double step = ticks.size() > 1 ? ticks[1] : 1.0;
  for (double t : ticks) {
    const cv::Point bottom = frame.ToPixel(t, 0);
    cv::line(*image, frame.ToPixel(t, frame.y_max), bottom, kGridGrey, 1);
    cv::line(*image, bottom, bottom + cv::Point(0, 5), kBlack, 1);
    const std::string label = TickLabel(t, step);
    PutPlotText(image, label, bottom + cv::Point(-TextWidth(label, 0.42) / 2, 20), 0.42);
  }
}

void DrawYTicks(cv::Mat* image, const PlotFrame& frame, double y_scale) {
  const std::vector<double> ticks = NiceTicks(frame.y_max * y_scale, 5);
  const double step = ticks.size() > 1 ? ticks[1] : 1.0;
  for (double v : ticks) {
    const cv::Point left = frame.ToPixel(0, v / y_scale);
    cv::line(*image, left, frame.ToPixel(frame.x_max, v / y_scale), kGridGrey, 1);
    cv::line(*image, left - cv::Point(5, 0), left, kBlack, 1);
    const std::string label = TickLabel(v, step);
    PutPlotText(image, label, left + cv::Point(-10 - TextWidth(label, 0.42), 5), 0.42);
  }
}

}  // namespace

cv::Point PlotFrame::ToPixel(double x, double y) const {
  return cv::Point(area.x + static_cast<int>(std::lround(area.width * x / x_max)),
                   area.y + area.height - static_cast<int>(std::lround(area.height * y / y_max)));
}

std::vector<double> NiceTicks(double max, int wanted) {
  if (!(max > 0) || wanted < 1) return {0.0};
  const double raw = max / wanted;
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  double step = 10 * power;
  for (double factor : {1.0, 2.0, 5.0}) {
    if (factor * power >= raw) {
      step = factor * power;
      break;
    }
  }
  std::vector<double> ticks;
  for (int i = 0; i * step <= max * (1 + 1e-9); ++i) ticks.push_back(i * step);
  return ticks;
}

void DrawAxes(cv::Mat* image, const PlotFrame& frame, const std::string& x_title,
              const std::string& y_title, double y_scale) {
  if (frame.numeric_x) DrawXTicks(image, frame);
  DrawYTicks(image, frame, y_scale);
  cv::line(*image, frame.ToPixel(0, 0), frame.ToPixel(frame.x_max, 0), kBlack, 1);
  cv::line(*image, frame.ToPixel(0, 0), frame.ToPixel(0, frame.y_max), kBlack, 1);
  const cv::Point x_title_at(frame.area.x + frame.area.width / 2 - TextWidth(x_title, 0.5) / 2,
                             frame.area.y + frame.area.height + 45);
  PutPlotText(image, x_title, x_title_at, 0.5);
  PutPlotText(image, y_title, cv::Point(std::max(5, frame.area.x - 50), frame.area.y - 12), 0.5);
}

void DrawLegend(cv::Mat* image, cv::Point corner, const std::vector<LegendEntry>& entries) {
  const int row = 22;
  int width = 0;
  for (const auto& e : entries) width = std::max(width, TextWidth(e.label, 0.45));
  const cv::Rect box(corner, cv::Size(width + 50, row * static_cast<int>(entries.size()) + 10));
  cv::rectangle(*image, box, cv::Scalar(255, 255, 255), cv::FILLED);
  cv::rectangle(*image, box, cv::Scalar(160, 160, 160), 1);
  for (size_t i = 0; i < entries.size(); ++i) {
    const cv::Point at = corner + cv::Point(8, 18 + row * static_cast<int>(i));
    if (entries[i].filled_box) {
      cv::rectangle(*image, cv::Rect(at + cv::Point(0, -10), cv::Size(24, 12)), entries[i].colour,
                    cv::FILLED);
    } else {
      cv::line(*image, at + cv::Point(0, -5), at + cv::Point(24, -5), entries[i].colour,
               entries[i].thickness, cv::LINE_AA);
    }
    PutPlotText(image, entries[i].label, at + cv::Point(32, 0));
  }
}

void PutPlotText(cv::Mat* image, const std::string& text, cv::Point origin, double scale,
                 const cv::Scalar& colour, int thickness) {
  cv::putText(*image, text, origin, cv::FONT_HERSHEY_SIMPLEX, scale, colour, thickness,
              cv::LINE_AA);
}

}  // namespace mrslam::launcher
