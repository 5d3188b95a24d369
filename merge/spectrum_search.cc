#include "merge/spectrum_search.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace mrslam {
namespace merge {
namespace {

constexpr int kAngles = 180;  // one-degree bins over the half turn a line's normal spans

struct Points {
  std::vector<float> x, y;
};

Points WallPoints(const ClassifiedGrid& g, int max_points) {
  Points all;
  for (int y = g.min_y; y <= g.max_y; ++y) {
    for (int x = g.min_x; x <= g.max_x; ++x) {
      if (g.At(x, y) != kClassOccupied) continue;
      all.x.push_back(static_cast<float>(x));
      all.y.push_back(static_cast<float>(y));
    }
  }
  const size_t step = std::max<size_t>(1, all.x.size() / std::max(1, max_points));
  Points kept;
  for (size_t i = 0; i < all.x.size(); i += step) {
    kept.x.push_back(all.x[i]);
    kept.y.push_back(all.y[i]);
  }
  return kept;
}

// HS(theta) = sum over rho of H(theta, rho)^2, normalised to zero mean and unit norm.
std::vector<double> HoughSpectrum(const Points& p, int width, int height) {
  const int span = static_cast<int>(std::ceil(std::hypot(width, height))) + 2;
  std::vector<int> histogram(2 * span + 1);
  std::vector<double> spectrum(kAngles, 0.0);
  for (int k = 0; k < kAngles; ++k) {
    const double c = std::cos(k * M_PI / kAngles), s = std::sin(k * M_PI / kAngles);
    std::fill(histogram.begin(), histogram.end(), 0);
    for (size_t i = 0; i < p.x.size(); ++i) {
      ++histogram[RoundToInt(p.x[i] * c + p.y[i] * s) + span];
    }
    double sum = 0.0;
    for (int h : histogram) sum += static_cast<double>(h) * h;
    spectrum[k] = sum;
  }
  double mean = 0.0, norm = 0.0;
  for (double v : spectrum) mean += v / kAngles;
  for (double& v : spectrum) {
    v -= mean;
    norm += v * v;
  }
  for (double& v : spectrum) v /= std::max(1e-12, std::sqrt(norm));
  return spectrum;
}

// Rotations (radians) at the best peaks of the spectra's circular cross-correlation.
std::vector<double> RotationPeaks(const std::vector<double>& sa, const std::vector<double>& sb,
                                  int peaks) {
  std::vector<double> correlation(kAngles, 0.0);
  for (int shift = 0; shift < kAngles; ++shift) {
    for (int k = 0; k < kAngles; ++k) correlation[shift] += sa[(k + shift) % kAngles] * sb[k];
  }
  std::vector<double> rotations;
  for (int n = 0; n < peaks; ++n) {
    const int best = static_cast<int>(std::max_element(correlation.begin(), correlation.end()) -
                                      correlation.begin());
    rotations.push_back(best * M_PI / kAngles);
    rotations.push_back(best * M_PI / kAngles + M_PI);
    for (int d = -3; d <= 3; ++d) correlation[(best + d + kAngles) % kAngles] = -1e9;
  }
  return rotations;
}

// A's coarse score image: 1 within a coarse cell of a wall, -penalty on free space, 0 unknown.
cv::Mat CoarseScore(const ClassifiedGrid& a, int cell, double penalty) {
  const int w = (a.width + cell - 1) / cell, h = (a.height + cell - 1) / cell;
  cv::Mat walls = cv::Mat::zeros(h, w, CV_8U), free = cv::Mat::zeros(h, w, CV_8U);
  for (int y = 0; y < a.height; ++y) {
    for (int x = 0; x < a.width; ++x) {
      const uint8_t c = a.At(x, y);
      if (c == kClassOccupied) walls.at<uint8_t>(y / cell, x / cell) = 1;
      if (c == kClassFree) free.at<uint8_t>(y / cell, x / cell) = 1;
    }
  }
  cv::dilate(walls, walls, cv::Mat::ones(3, 3, CV_8U));
  cv::Mat score(h, w, CV_32F, cv::Scalar(0.0f));
  score.setTo(static_cast<float>(-penalty), free);
  score.setTo(1.0f, walls);
  return score;
}

struct Guess {
  Rigid2 pose;
  double score;
};

// The best translations of B's walls turned by `theta` over A's score image.
void TranslationPeaks(const cv::Mat& a_score, const Points& b, double theta,
                      const SpectrumSearchOptions& o, std::vector<Guess>* out) {
  const double c = std::cos(theta), s = std::sin(theta);
  std::vector<float> rx(b.x.size()), ry(b.x.size());
  float min_x = 1e9f, min_y = 1e9f, max_x = -1e9f, max_y = -1e9f;
  for (size_t i = 0; i < b.x.size(); ++i) {
    rx[i] = static_cast<float>(c * b.x[i] - s * b.y[i]);
    ry[i] = static_cast<float>(s * b.x[i] + c * b.y[i]);
    min_x = std::min(min_x, rx[i]);
    min_y = std::min(min_y, ry[i]);
    max_x = std::max(max_x, rx[i]);
    max_y = std::max(max_y, ry[i]);
  }
  const int tw = static_cast<int>((max_x - min_x) / o.cell) + 1;
  const int th = static_cast<int>((max_y - min_y) / o.cell) + 1;
  cv::Mat templ = cv::Mat::zeros(th, tw, CV_32F);
  for (size_t i = 0; i < rx.size(); ++i) {
    templ.at<float>(static_cast<int>((ry[i] - min_y) / o.cell),
                    static_cast<int>((rx[i] - min_x) / o.cell)) = 1.0f;
  }
  cv::Mat padded;
  cv::copyMakeBorder(a_score, padded, th, th, tw, tw, cv::BORDER_CONSTANT, cv::Scalar(0));
  cv::Mat result;
  cv::matchTemplate(padded, templ, result, cv::TM_CCORR);
  for (int n = 0; n < o.translation_peaks; ++n) {
    double best;
    cv::Point at;
    cv::minMaxLoc(result, nullptr, &best, nullptr, &at);
    // The template's corner at coarse (at.x - tw, at.y - th) of A: B's point min lands there.
    const double tx = (at.x - tw) * o.cell - min_x;
    const double ty = (at.y - th) * o.cell - min_y;
    out->push_back({Rigid2(tx, ty, theta), best});
    cv::rectangle(result, cv::Rect(at.x - 2, at.y - 2, 5, 5), cv::Scalar(-1e9), cv::FILLED);
  }
}

}  // namespace

std::vector<Rigid2> SpectrumSearch::Propose(const ClassifiedGrid& a,
                                            const ClassifiedGrid& b) const {
  const Points pa = WallPoints(a, options_.max_points);
  const Points pb = WallPoints(b, options_.max_points);
  if (pa.x.size() < 10 || pb.x.size() < 10) return {};
  const std::vector<double> rotations =
      RotationPeaks(HoughSpectrum(pa, a.width, a.height), HoughSpectrum(pb, b.width, b.height),
                    options_.rotation_peaks);
  const cv::Mat a_score = CoarseScore(a, options_.cell, options_.free_penalty);
  std::vector<Guess> guesses;
  for (double theta : rotations) TranslationPeaks(a_score, pb, theta, options_, &guesses);
  std::stable_sort(guesses.begin(), guesses.end(),
                   [](const Guess& x, const Guess& y) { return x.score > y.score; });
  std::vector<Rigid2> poses;
  for (const Guess& g : guesses) {
    if (static_cast<int>(poses.size()) >= options_.max_guesses) break;
    poses.push_back(g.pose);
  }
  return poses;
}

}  // namespace merge
}  // namespace mrslam
