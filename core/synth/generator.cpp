#include "synth/generator.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "detector/errors.h"
#include "synth/renderer.h"

namespace fj::core {
namespace {

constexpr double kPi = std::numbers::pi;

TableKind chooseTable(TableChoice c, Rng& rng) {
  const bool dark = rng.bernoulli(0.5);
  switch (c) {
    case TableChoice::Dark:
      return TableKind::Dark;
    case TableChoice::Light:
      return TableKind::Light;
    case TableChoice::Mixed:
      break;
  }
  return dark ? TableKind::Dark : TableKind::Light;
}

TableScene tableFor(Rng& rng, TableKind kind, const CameraRays& rays) {
  Eigen::Vector2d lo, hi;
  viewFootprint(rays, lo, hi);
  lo -= Eigen::Vector2d(10, 10);
  hi += Eigen::Vector2d(10, 10);
  return makeTableScene(rng, kind, lo, hi, pixelFootprintMm(rays.camera));
}

// A smooth sub-millimetre tremor (sum of sines at 4-11 Hz with random phases).
struct Tremor {
  std::array<double, 12> phase{};
  double amplitude_mm = 0.15;
  Tremor() = default;
  Tremor(std::uint64_t seed, double amplitude) : amplitude_mm(amplitude) {
    Rng rng(seed, 0x74726d72ull);
    for (double& p : phase) p = rng.uniform(0.0, 2.0 * kPi);
  }
  HandPose apply(const HandPose& p, double t) const {
    static constexpr std::array<double, 4> f = {4.3, 6.1, 8.7, 10.9};
    static constexpr std::array<double, 4> w = {0.55, 0.45, 0.3, 0.2};
    double dx = 0, dy = 0, da = 0;
    for (int k = 0; k < 4; ++k) {
      dx += w[k] * std::sin(2 * kPi * f[k] * t + phase[k]);
      dy += w[k] * std::sin(2 * kPi * f[k] * t + phase[4 + k]);
      da += w[k] * std::sin(2 * kPi * f[k] * t + phase[8 + k]);
    }
    HandPose q = p;
    q.x_mm += amplitude_mm * dx;
    q.y_mm += amplitude_mm * dy;
    q.angle_rad += amplitude_mm / 100.0 * da;  // ~0.1 deg per mm of tremor
    return q;
  }
};

SynthFrame assemble(const HandModel& hand, const HandPose& pose, const CameraRays& rays,
                    const HeightField& field, const ShadowMap& shadow, const TableScene& table,
                    const cv::Mat& albedo, const cv::Mat& light, int supersampling,
                    const cv::Mat& kernel, double sigma, std::uint64_t noise_image,
                    const cv::Mat* background, std::uint64_t noise_background) {
  ShadingOptions shading = table.shading;
  shading.supersampling = supersampling;
  const HandLayer layer = renderHand(field, shadow, rays, pose, shading);
  SynthFrame f;
  f.image = finishImage(composite(albedo, light, layer, kernel), sigma, noise_image);
  f.background =
      background ? *background : finishImage(lit(albedo, light), sigma, noise_background);
  f.part = layer.part;
  f.alpha = layer.alpha;
  f.shadow = layer.shadow;
  f.truth.side = hand.side;
  f.truth.table = table.kind;
  f.truth.hand_length_mm = hand.hand_length_mm;
  f.truth.finger_width_mm = hand.finger_width_mm;
  f.truth.pose = pose;
  f.truth.touching = hand.touching;
  f.truth.view = measureView(hand, pose, rays.camera, layer);
  return f;
}

}  // namespace

void SynthOptions::check() const {
  auto fail = [](const std::string& field, const std::string& why) {
    throw Error(ErrorCode::InvalidOptions, field, why);
  };
  if (image_size.width < 64 || image_size.height < 64 || image_size.width > 8192 ||
      image_size.height > 8192)
    fail("image_size", "each side must be between 64 and 8192 px, is " +
                           std::to_string(image_size.width) + "x" +
                           std::to_string(image_size.height));
  if (!(noise_sigma >= 0.0 && noise_sigma <= 50.0))
    fail("noise_sigma", "must be between 0 and 50 grey levels");
  if (!(motion_blur_probability >= 0.0 && motion_blur_probability <= 1.0))
    fail("motion_blur_probability", "must be between 0 and 1");
  if (!(partial_probability >= 0.0 && partial_probability <= 1.0))
    fail("partial_probability", "must be between 0 and 1");
  if (!(motion_blur_min_px > 0.0 && motion_blur_min_px <= motion_blur_max_px &&
        motion_blur_max_px <= 100.0))
    fail("motion_blur_min_px", "needs 0 < min <= max <= 100 px");
  if (!(hand.touching_probability >= 0.0 && hand.touching_probability <= 1.0))
    fail("hand.touching_probability", "must be between 0 and 1");
  if (!(hand.min_hand_length_mm >= 120.0 && hand.min_hand_length_mm <= hand.max_hand_length_mm &&
        hand.max_hand_length_mm <= 260.0))
    fail("hand.min_hand_length_mm", "needs 120 <= min <= max <= 260 mm");
  if (!(hand.max_spread_deg >= 0.0 && hand.max_spread_deg <= 30.0))
    fail("hand.max_spread_deg", "must be between 0 and 30 degrees");
  if (supersampling < 1 || supersampling > 8) fail("supersampling", "must be between 1 and 8");
  if (camera) {
    if (camera->image_size != image_size) fail("camera", "image size differs from image_size");
    camera->check("camera");
  }
}

PinholeCamera SynthOptions::effectiveCamera() const {
  return camera ? *camera : defaultTopDownCamera(image_size);
}

SynthGenerator::SynthGenerator(const SynthOptions& options) : options_(options) {
  options_.check();
  rays_ = std::make_shared<const CameraRays>(CameraRays::build(options_.effectiveCamera()));
}

SynthFrame SynthGenerator::frame(int index) const {
  const SynthOptions& o = options_;
  const CameraRays& rays = *rays_;
  Rng hand_rng(o.seed, streamId(index, RngStream::Hand));
  const HandModel hand = sampleHand(hand_rng, o.hand);
  Rng extras(o.seed, streamId(index, RngStream::Extras));
  const bool partial = extras.bernoulli(o.partial_probability);
  const bool blur = extras.bernoulli(o.motion_blur_probability);
  const double blur_px =
      extras.uniform(o.motion_blur_min_px, o.motion_blur_max_px) * o.image_size.width / 1024.0;
  const double blur_angle = extras.uniform(0.0, kPi);
  Rng place_rng(o.seed, streamId(index, RngStream::Place));
  const HandPose pose = placeHand(place_rng, hand, {&rays}, partial);
  Rng table_rng(o.seed, streamId(index, RngStream::Table));
  const TableKind kind = chooseTable(o.table, table_rng);
  const TableScene table = tableFor(table_rng, kind, rays);
  Rng noise_rng(o.seed, streamId(index, RngStream::Noise));
  const std::uint64_t n1 = noise_rng.next64(), n2 = noise_rng.next64();

  const double cell = kFieldCellPerPixel * pixelFootprintMm(rays.camera);
  const HeightField field = visibleHeightField(hand, pose, {&rays}, cell);
  const ShadowMap shadow =
      buildShadowMap(field, pose.dirToLocal(table.shading.light_table), table.shadow_strength,
                     table.ao_strength, table.penumbra_mm);
  const cv::Mat albedo = tableAlbedo(table, rays);
  const cv::Mat light = lightField(table, rays);
  const cv::Mat kernel = blur ? motionKernel(blur_px, blur_angle) : cv::Mat();
  SynthFrame f = assemble(hand, pose, rays, field, shadow, table, albedo, light, o.supersampling,
                          kernel, o.noise_sigma, n1, nullptr, n2);
  f.truth.motion_blur = blur;
  f.truth.motion_blur_px = blur ? blur_px : 0.0;
  f.truth.motion_blur_angle_deg = blur ? blur_angle * 180.0 / kPi : 0.0;
  return f;
}

// ---------------------------------------------------------------------------------------------
struct StillSequence::Scene {
  SynthOptions options;
  CameraRays rays;
  HandModel hand;
  HandPose pose;
  TableScene table;
  HeightField field;
  ShadowMap shadow;
  cv::Mat albedo, light, background_clean;
  Tremor tremor;
  int hand_index = 0;
};

StillSequence::StillSequence(const SynthOptions& options, int hand_index, double fps,
                             double tremor_mm)
    : fps_(fps), tremor_mm_(tremor_mm), seed_(options.seed) {
  options.check();
  if (!(fps > 0.0)) throw Error(ErrorCode::InvalidOptions, "fps", "must be positive");
  if (!(tremor_mm >= 0.0 && tremor_mm < 1.0))
    throw Error(ErrorCode::InvalidOptions, "tremor_mm", "must be between 0 and 1 mm");
  auto s = std::make_shared<Scene>();
  s->options = options;
  s->hand_index = hand_index;
  s->rays = CameraRays::build(options.effectiveCamera());
  Rng hand_rng(options.seed, streamId(hand_index, RngStream::Hand));
  s->hand = sampleHand(hand_rng, options.hand);
  Rng place_rng(options.seed, streamId(hand_index, RngStream::Place));
  s->pose = placeHand(place_rng, s->hand, {&s->rays}, false);
  Rng table_rng(options.seed, streamId(hand_index, RngStream::Table));
  s->table = tableFor(table_rng, chooseTable(options.table, table_rng), s->rays);
  s->field = visibleHeightField(s->hand, s->pose, {&s->rays},
                                kFieldCellPerPixel * pixelFootprintMm(s->rays.camera));
  s->shadow = buildShadowMap(s->field, s->pose.dirToLocal(s->table.shading.light_table),
                             s->table.shadow_strength, s->table.ao_strength, s->table.penumbra_mm);
  s->albedo = tableAlbedo(s->table, s->rays);
  s->light = lightField(s->table, s->rays);
  s->background_clean = lit(s->albedo, s->light);
  s->tremor = Tremor(options.seed + static_cast<std::uint64_t>(hand_index), tremor_mm);
  Rng noise_rng(options.seed, streamId(hand_index, RngStream::Noise));
  background_ = finishImage(s->background_clean, options.noise_sigma, noise_rng.next64());
  scene_ = s;
}

SynthFrame StillSequence::frame(int index) const {
  const Scene& s = *scene_;
  const double t = index / fps_;
  const HandPose pose = s.tremor.apply(s.pose, t);
  Rng noise_rng(seed_, streamId(static_cast<std::int64_t>(s.hand_index) * 1000003 + index + 7,
                                RngStream::Noise));
  const std::uint64_t n1 = noise_rng.next64(), n2 = noise_rng.next64();
  return assemble(s.hand, pose, s.rays, s.field, s.shadow, s.table, s.albedo, s.light,
                  s.options.supersampling, cv::Mat(), s.options.noise_sigma, n1, nullptr, n2);
}

// ---------------------------------------------------------------------------------------------
namespace {
struct DemoScript {
  static constexpr double kEmpty1 = 1.5, kEnter = 4.0, kSettle1 = 5.0, kHold1 = 11.0, kMove = 12.0,
                          kSettle2 = 12.7, kHold2 = 18.7, kLeave = 21.2, kPeriod = 23.0;
};

double ease(double x) {
  x = std::clamp(x, 0.0, 1.0);
  return x * x * (3.0 - 2.0 * x);
}

HandPose lerp(const HandPose& a, const HandPose& b, double t) {
  return {a.x_mm + (b.x_mm - a.x_mm) * t, a.y_mm + (b.y_mm - a.y_mm) * t,
          a.angle_rad + (b.angle_rad - a.angle_rad) * t};
}
}  // namespace

struct DemoSequence::Scene {
  CameraRays rays;
  HandModel hand;
  HandPose outside, p1, p2, outside2;
  TableScene table;
  HeightField field;
  ShadowMap shadow;
  cv::Mat albedo, light, background_clean;
  Tremor tremor;
  double noise_sigma = 2.0;
};

std::string_view toString(DemoSequence::Phase phase) {
  switch (phase) {
    case DemoSequence::Phase::Empty:
      return "empty";
    case DemoSequence::Phase::Entering:
      return "entering";
    case DemoSequence::Phase::Settling:
      return "settling";
    case DemoSequence::Phase::Holding:
      return "holding";
    case DemoSequence::Phase::Moving:
      return "moving";
    case DemoSequence::Phase::Leaving:
      return "leaving";
  }
  return "unknown";
}

DemoSequence::DemoSequence(cv::Size size, std::uint64_t seed, TableKind table) : seed_(seed) {
  SynthOptions o;
  o.image_size = size;
  o.seed = seed;
  o.check();
  auto s = std::make_shared<Scene>();
  s->rays = CameraRays::build(defaultTopDownCamera(size));
  HandOptions ho;
  ho.touching_probability = 0.0;
  ho.max_spread_deg = 14.0;
  Rng hand_rng(seed, 0xde30ull);
  s->hand = sampleHand(hand_rng, ho);
  // Working position: wrist ~50 mm inside the bottom edge, fingers up the image.
  const cv::Vec2f bottom = s->rays.table_xy.at<cv::Vec2f>(size.height - 1, size.width / 2);
  const cv::Vec2f top = s->rays.table_xy.at<cv::Vec2f>(0, size.width / 2);
  const Eigen::Vector2d b(bottom[0], bottom[1]), tp(top[0], top[1]);
  const Eigen::Vector2d up = (tp - b).normalized();
  const double base_angle = std::atan2(-up.x(), up.y());
  const double span = (tp - b).norm();
  const double margin = std::max(20.0, 0.5 * (span - s->hand.hand_length_mm - 15.0));
  const Eigen::Vector2d w1 = b + up * std::min(margin, 55.0);
  s->p1 = {w1.x(), w1.y(), base_angle + 4.0 * kPi / 180.0};
  s->p2 = {w1.x() + 30.0, w1.y() + 8.0, base_angle - 3.0 * kPi / 180.0};
  const double away = s->hand.hand_length_mm + 80.0;
  s->outside = {s->p1.x_mm - up.x() * away, s->p1.y_mm - up.y() * away, s->p1.angle_rad};
  s->outside2 = {s->p2.x_mm - up.x() * away, s->p2.y_mm - up.y() * away, s->p2.angle_rad};
  Rng table_rng(seed, 0xde31ull);
  s->table = tableFor(table_rng, table, s->rays);
  Eigen::Vector2d lo, hi;
  handExtent(s->hand, 260.0, lo, hi);
  s->field =
      buildHeightField(s->hand, lo, hi, kFieldCellPerPixel * pixelFootprintMm(s->rays.camera));
  s->shadow = buildShadowMap(s->field, s->p1.dirToLocal(s->table.shading.light_table),
                             s->table.shadow_strength, s->table.ao_strength, s->table.penumbra_mm);
  s->albedo = tableAlbedo(s->table, s->rays);
  s->light = lightField(s->table, s->rays);
  s->background_clean = lit(s->albedo, s->light);
  s->tremor = Tremor(seed ^ 0xde32ull, 0.12);
  s->noise_sigma = o.noise_sigma;
  Rng noise_rng(seed, 0xde33ull);
  background_ = finishImage(s->background_clean, s->noise_sigma, noise_rng.next64());
  scene_ = s;
}

const PinholeCamera& DemoSequence::camera() const {
  return scene_->rays.camera;
}

double DemoSequence::period() const {
  return DemoScript::kPeriod;
}

DemoSequence::Phase DemoSequence::phaseAt(double t) const {
  double tau = std::fmod(t, DemoScript::kPeriod);
  if (tau < 0) tau += DemoScript::kPeriod;
  using S = DemoScript;
  if (tau < S::kEmpty1) return Phase::Empty;
  if (tau < S::kEnter) return Phase::Entering;
  if (tau < S::kSettle1) return Phase::Settling;
  if (tau < S::kHold1) return Phase::Holding;
  if (tau < S::kMove) return Phase::Moving;
  if (tau < S::kSettle2) return Phase::Settling;
  if (tau < S::kHold2) return Phase::Holding;
  if (tau < S::kLeave) return Phase::Leaving;
  return Phase::Empty;
}

HandPose DemoSequence::poseAt(double t, bool& present) const {
  const Scene& s = *scene_;
  using S = DemoScript;
  double tau = std::fmod(t, S::kPeriod);
  if (tau < 0) tau += S::kPeriod;
  present = tau >= S::kEmpty1 && tau < S::kLeave;
  HandPose p = s.p1;
  auto settle = [&](const HandPose& base, double since, double amp) {
    const double e = std::exp(-4.0 * since) * std::sin(2 * kPi * 1.6 * since);
    HandPose q = base;
    q.x_mm += amp * e * 0.6;
    q.y_mm += amp * e;
    return q;
  };
  if (tau < S::kEnter) {
    p = lerp(s.outside, s.p1, ease((tau - S::kEmpty1) / (S::kEnter - S::kEmpty1)));
  } else if (tau < S::kSettle1) {
    p = settle(s.p1, tau - S::kEnter, 4.0);
  } else if (tau < S::kHold1) {
    p = s.p1;
  } else if (tau < S::kMove) {
    p = lerp(s.p1, s.p2, ease((tau - S::kHold1) / (S::kMove - S::kHold1)));
  } else if (tau < S::kSettle2) {
    p = settle(s.p2, tau - S::kMove, 2.0);
  } else if (tau < S::kHold2) {
    p = s.p2;
  } else {
    p = lerp(s.p2, s.outside2, ease((tau - S::kHold2) / (S::kLeave - S::kHold2)));
  }
  return s.tremor.apply(p, t);
}

SynthFrame DemoSequence::frameAt(double t) const {
  const Scene& s = *scene_;
  bool present = false;
  const HandPose pose = poseAt(t, present);
  const long long ms = static_cast<long long>(std::floor(t * 1000.0));
  Rng noise_rng(seed_, 0x100000ull + static_cast<std::uint64_t>(ms));
  const std::uint64_t n1 = noise_rng.next64();
  if (!present) {
    SynthFrame f;
    f.image = finishImage(s.background_clean, s.noise_sigma, n1);
    f.background = background_;
    f.part = cv::Mat::zeros(s.albedo.size(), CV_8U);
    f.alpha = cv::Mat::zeros(s.albedo.size(), CV_32F);
    f.shadow = cv::Mat(s.albedo.size(), CV_32F, cv::Scalar(1.0));
    f.truth.hand_present = false;
    f.truth.table = s.table.kind;
    return f;
  }
  SynthFrame f = assemble(s.hand, pose, s.rays, s.field, s.shadow, s.table, s.albedo, s.light, 2,
                          cv::Mat(), s.noise_sigma, n1, &background_, 0);
  return f;
}

}  // namespace fj::core
