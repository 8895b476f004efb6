// Ray casting of the hand's height field through a pinhole camera: every pixel's ray is the exact
// back-projection of the pixel centre (distortion included, via a per-camera cache of undistorted
// normalised coordinates), intersected with the height field by stepping along the ray below the
// hand's largest height and refining with regula falsi. Pixels on the hand's silhouette are
// supersampled (n x n rays) for anti-aliased edges; only the part of the image where the hand or
// its shadow can appear is visited.
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "geometry/pinhole_camera.h"
#include "synth/hand_model.h"
#include "synth/height_field.h"

namespace fj::core {

// Per-camera cache: the undistorted normalised coordinates of every pixel centre and where its
// ray meets the table plane (table mm; NaN when it does not).
struct CameraRays {
  PinholeCamera camera;
  cv::Mat normalized;  // CV_32FC2
  cv::Mat table_xy;    // CV_32FC2
  static CameraRays build(const PinholeCamera& camera);
};

struct ShadingOptions {
  Eigen::Vector3d light_table = Eigen::Vector3d(0.3, 0.2, 0.93).normalized();  // towards the light
  double ambient = 0.36;   // share of the light that does not depend on the normal
  double wrap = 0.25;      // wrap-around of the diffuse term (soft skin look)
  double specular = 0.30;  // scale of the highlights (times the gloss of the surface)
  int supersampling = 2;   // rays per pixel side on silhouette pixels
};

// The rendered hand, full image size; zero / one outside the visited region.
struct HandLayer {
  cv::Rect roi;    // the visited region, px
  cv::Mat colour;  // CV_32FC3, premultiplied shaded colour (before the light field), grey levels
  cv::Mat alpha;   // CV_32F, coverage [0, 1]
  cv::Mat part;    // CV_8U, part id at the pixel centre (hand_model.h part::)
  cv::Mat shadow;  // CV_32F, light reaching the table at the pixel [0, 1]
};

HandLayer renderHand(const HeightField& field, const ShadowMap& shadow, const CameraRays& rays,
                     const HandPose& pose, const ShadingOptions& options);

// The pixel box covering a local-frame rectangle [lo, hi] lifted from z = 0 to z = `height`, as
// seen by `camera` with the hand at `pose` (clipped to the image; empty when outside).
cv::Rect projectedBox(const PinholeCamera& camera, const HandPose& pose, const Eigen::Vector2d& lo,
                      const Eigen::Vector2d& hi, double height);

// The table's (or the hand's) colour under the light: per pixel albedo (CV_32FC3) times light
// (CV_32F), the clean image before noise.
cv::Mat lit(const cv::Mat& albedo, const cv::Mat& light);

}  // namespace fj::core
