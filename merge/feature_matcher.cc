#include "merge/feature_matcher.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <opencv2/calib3d.hpp>
#include <opencv2/features2d.hpp>
#include <set>

namespace mrslam {
namespace merge {
namespace {

// Rows in grid order (row 0 = the grid's origin row), so image coordinates are the grid's
// cell coordinates. Grey levels as map_server writes them.
cv::Mat GridToGrey(const OccupancyGrid& grid) {
  cv::Mat image(grid.height(), grid.width(), CV_8UC1);
  for (int y = 0; y < grid.height(); ++y) {
    unsigned char* row = image.ptr<unsigned char>(y);
    const int8_t* cells = grid.cells.data() + static_cast<size_t>(y) * grid.width();
    for (int x = 0; x < grid.width(); ++x) {
      const int8_t v = cells[x];
      row[x] = v < 0 ? 205 : (v >= 50 ? 0 : 254);
    }
  }
  return image;
}

void RatioMatches(const cv::Mat& query, const cv::Mat& train, int norm, double ratio, bool swap,
                  std::set<std::pair<int, int>>* out) {
  if (query.rows < 2 || train.rows < 2) return;
  cv::BFMatcher matcher(norm);
  std::vector<std::vector<cv::DMatch>> knn;
  matcher.knnMatch(query, train, knn, 2);
  for (const auto& m : knn) {
    if (m.size() < 2) continue;
    if (m[0].distance < ratio * m[1].distance) {
      out->insert(swap ? std::make_pair(m[0].trainIdx, m[0].queryIdx)
                       : std::make_pair(m[0].queryIdx, m[0].trainIdx));
    }
  }
}

cv::Ptr<cv::Feature2D> CreateFeatures(const FeatureMatcherOptions& options) {
  if (options.kind == FeatureMatcherOptions::Kind::kAkaze) return cv::AKAZE::create();
  return cv::ORB::create(options.orb_features);
}

// Both ways, as OpenCV's BestOf2NearestMatcher does: (index in A, index in B).
std::set<std::pair<int, int>> MatchBothWays(const cv::Mat& desc_a, const cv::Mat& desc_b,
                                            double ratio) {
  std::set<std::pair<int, int>> pairs;
  RatioMatches(desc_a, desc_b, cv::NORM_HAMMING, ratio, false, &pairs);
  RatioMatches(desc_b, desc_a, cv::NORM_HAMMING, ratio, true, &pairs);
  return pairs;
}

// The partial-affine RANSAC on the matched points: fills the transform, the inliers and
// m-explore's confidence into `result`. False when RANSAC finds no transform.
bool EstimateTransform(const std::vector<cv::KeyPoint>& kp_a, const std::vector<cv::KeyPoint>& kp_b,
                       const std::set<std::pair<int, int>>& pairs, double ransac_threshold,
                       MergeResult* result) {
  std::vector<cv::Point2f> src, dst;
  for (const auto& p : pairs) {
    src.push_back(kp_b[p.second].pt);
    dst.push_back(kp_a[p.first].pt);
  }
  std::vector<uchar> mask;
  const cv::Mat affine = cv::estimateAffinePartial2D(src, dst, mask, cv::RANSAC, ransac_threshold);
  if (affine.empty()) return false;
  int inliers = 0;
  for (uchar m : mask) inliers += m != 0;
  result->inliers = inliers;
  result->confidence = inliers / (8.0 + 0.3 * pairs.size());
  result->similarity = result->confidence;
  const double theta = std::atan2(affine.at<double>(1, 0), affine.at<double>(0, 0));
  result->cells_b_to_a = Rigid2(affine.at<double>(0, 2), affine.at<double>(1, 2), theta);
  result->has_transform = true;
  return true;
}

}  // namespace

FeatureMatcher::FeatureMatcher(const FeatureMatcherOptions& options) : options_(options) {}

std::string FeatureMatcher::name() const {
  return options_.kind == FeatureMatcherOptions::Kind::kAkaze ? "akaze" : "orb";
}

MergeResult FeatureMatcher::Match(const OccupancyGrid& grid_a, const OccupancyGrid& grid_b) const {
  const auto start = std::chrono::steady_clock::now();
  const double cpu_start = ThreadCpuMs();
  MergeResult result;
  auto finish = [&](RejectReason reason, const std::string& detail) {
    result.accepted = reason == RejectReason::kNone;
    result.reason = reason;
    result.detail = detail;
    result.time_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    result.cpu_ms = ThreadCpuMs() - cpu_start;
    return result;
  };
  const CellCounts ca = CountCells(grid_a), cb = CountCells(grid_b);
  if (ca.free + ca.occupied == 0 || cb.free + cb.occupied == 0) {
    return finish(RejectReason::kEmptyMap, "a map has no known cell");
  }
  const cv::Mat image_a = GridToGrey(grid_a), image_b = GridToGrey(grid_b);
  const cv::Ptr<cv::Feature2D> features = CreateFeatures(options_);
  std::vector<cv::KeyPoint> kp_a, kp_b;
  cv::Mat desc_a, desc_b;
  try {
    features->detectAndCompute(image_a, cv::noArray(), kp_a, desc_a);
    features->detectAndCompute(image_b, cv::noArray(), kp_b, desc_b);
  } catch (const cv::Exception& e) {
    // OpenCV refuses some inputs (e.g. maps smaller than ORB's patch): no features then.
    return finish(RejectReason::kTooFewCorners,
                  std::string("the feature detector refused the map: ") + e.what());
  }
  result.corners_a = static_cast<int>(kp_a.size());
  result.corners_b = static_cast<int>(kp_b.size());
  if (kp_a.size() < 2 || kp_b.size() < 2) {
    return finish(RejectReason::kTooFewCorners, "too few features");
  }
  const std::set<std::pair<int, int>> pairs =
      MatchBothWays(desc_a, desc_b, 1.0 - options_.match_conf);
  result.candidates = static_cast<int>(pairs.size());
  if (static_cast<int>(pairs.size()) < options_.min_matches) {
    return finish(RejectReason::kNoCandidates,
                  std::to_string(pairs.size()) + " feature matches after the ratio test");
  }
  if (!EstimateTransform(kp_a, kp_b, pairs, options_.ransac_threshold, &result)) {
    return finish(RejectReason::kTooFewInliers, "RANSAC found no transform");
  }
  if (result.confidence <= options_.min_confidence) {
    char buf[160];
    std::snprintf(buf, sizeof(buf), "confidence %.3f (%d inliers of %zu matches) not above %.2f",
                  result.confidence, result.inliers, pairs.size(), options_.min_confidence);
    return finish(RejectReason::kLowConfidence, buf);
  }
  return finish(RejectReason::kNone, "");
}

}  // namespace merge
}  // namespace mrslam
