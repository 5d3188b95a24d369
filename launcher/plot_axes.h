#ifndef MRSLAM_LAUNCHER_PLOT_AXES_H_
#define MRSLAM_LAUNCHER_PLOT_AXES_H_

#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace mrslam::launcher {

// A plot's drawing area in pixels and the data range it shows.
struct PlotFrame {
  cv::Rect area;  // inside the axes
  double x_max = 1.0;
  double y_max = 1.0;
  bool numeric_x = true;  // false for categories (bars): no x ticks
  cv::Point ToPixel(double x, double y) const;
};

// Tick values 0, step, 2 step, ... up to max, with step 1, 2 or 5 times a power of ten,
// giving about `wanted` ticks.
std::vector<double> NiceTicks(double max, int wanted);

// Axis lines, grey grid lines, tick marks and values on both axes, and the axis titles (units
// in the title). `y_scale` multiplies the y tick values (100 for fractions shown as %).
void DrawAxes(cv::Mat* image, const PlotFrame& frame, const std::string& x_title,
              const std::string& y_title, double y_scale = 1.0);

struct LegendEntry {
  std::string label;
  cv::Scalar colour;  // BGR
  int thickness = 1;
  bool filled_box = false;  // a colour swatch (bars) instead of a line sample
};

// A framed legend with its top-left corner at `corner`.
void DrawLegend(cv::Mat* image, cv::Point corner, const std::vector<LegendEntry>& entries);

// Text in the plots' font (Hershey simplex, antialiased).
void PutPlotText(cv::Mat* image, const std::string& text, cv::Point origin, double scale = 0.45,
                 const cv::Scalar& colour = cv::Scalar(0, 0, 0), int thickness = 1);

}  // namespace mrslam::launcher

#endif  // MRSLAM_LAUNCHER_PLOT_AXES_H_
