#include "synthetic_hand.h"

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <vector>

namespace fj::test {
namespace {

cv::Point2f unit(double deg) {
  // Angle from +y (the fingers' direction at angle 0) towards +x.
  const double r = deg * CV_PI / 180.0;
  return {static_cast<float>(std::sin(r)), static_cast<float>(std::cos(r))};
}

cv::Point2f perpOf(cv::Point2f d) {
  return {-d.y, d.x};
}

std::vector<cv::Point> toInt(const std::vector<cv::Point2f>& p) {
  std::vector<cv::Point> out;
  for (const auto& q : p)
    out.emplace_back(static_cast<int>(std::lround(q.x * 16)),
                     static_cast<int>(std::lround(q.y * 16)));
  return out;
}

void fillPoly16(cv::Mat& img, const std::vector<cv::Point2f>& poly, const cv::Scalar& c) {
  const std::vector<std::vector<cv::Point>> polys = {toInt(poly)};
  cv::fillPoly(img, polys, c, cv::LINE_8, 4);
}

void line16(cv::Mat& img, cv::Point2f a, cv::Point2f b, const cv::Scalar& c, int thickness) {
  cv::line(
      img,
      cv::Point(static_cast<int>(std::lround(a.x * 16)), static_cast<int>(std::lround(a.y * 16))),
      cv::Point(static_cast<int>(std::lround(b.x * 16)), static_cast<int>(std::lround(b.y * 16))),
      c, thickness, cv::LINE_8, 4);
}

}  // namespace

void drawCapsule(cv::Mat& img, cv::Point2f a, cv::Point2f b, double width, const cv::Scalar& c) {
  const cv::Point2f d = b - a;
  const float len = std::sqrt(d.x * d.x + d.y * d.y);
  const cv::Point2f u = len > 0 ? d * (1.f / len) : cv::Point2f(0.f, 1.f);
  const cv::Point2f q = perpOf(u) * static_cast<float>(0.5 * width);
  fillPoly16(img, {a + q, b + q, b - q, a - q}, c);
  for (const cv::Point2f& p : {a, b})
    cv::circle(
        img,
        cv::Point(static_cast<int>(std::lround(p.x * 16)), static_cast<int>(std::lround(p.y * 16))),
        static_cast<int>(std::lround(0.5 * width * 16)), c, cv::FILLED, cv::LINE_8, 4);
}

SyntheticHand drawSyntheticHand(const SyntheticHandOptions& o) {
  SyntheticHand h;
  const float fw = static_cast<float>(o.finger_width);
  h.fw = fw;
  h.hand = o.right_hand ? core::Handedness::Right : core::Handedness::Left;
  const float mirror = o.right_hand ? 1.f : -1.f;  // the thumb's side is +x for a right hand
  const cv::Point2f C = o.centre;
  const cv::Point2f image_centre(0.5f * static_cast<float>(o.size.width - 1),
                                 0.5f * static_cast<float>(o.size.height - 1));
  const double rad = o.angle_deg * CV_PI / 180.0;
  const float cs = static_cast<float>(std::cos(rad)), sn = static_cast<float>(std::sin(rad));
  // Local hand coordinates (x across, y along the fingers) to image px, rotated about the centre.
  auto P = [&](float x, float y) {
    const cv::Point2f p(C.x + mirror * x, C.y + y);
    const cv::Point2f v = p - image_centre;
    return image_centre + cv::Point2f(cs * v.x - sn * v.y, sn * v.x + cs * v.y);
  };
  auto D = [&](cv::Point2f local_dir) {  // a local direction to an image direction
    const cv::Point2f v(mirror * local_dir.x, local_dir.y);
    return cv::Point2f(cs * v.x - sn * v.y, sn * v.x + cs * v.y);
  };

  const cv::Scalar table = o.dark_table ? cv::Scalar(36, 38, 35) : cv::Scalar(226, 229, 232);
  const cv::Scalar skin = o.dark_table ? cv::Scalar(132, 160, 204) : cv::Scalar(118, 148, 198);
  const cv::Scalar crease = skin * 0.80;
  const cv::Scalar separation = skin * 0.68;
  cv::Mat img(o.size, CV_8UC3, table);
  h.mask = cv::Mat::zeros(o.size, CV_8U);

  // Long fingers: index, middle, ring, little (label medians: tip-to-MCP and tip-to-PIP in FW).
  const std::array<float, 4> tip_mcp = {4.62f, 5.27f, 4.97f, 3.78f};
  const std::array<float, 4> tip_pip = {2.40f, 2.75f, 2.61f, 2.06f};
  const std::array<float, 4> dip_of_pip = {0.46f, 0.44f, 0.44f, 0.51f};
  const std::array<float, 4> width = {0.96f, 1.0f, 0.93f, 0.82f};
  const std::array<float, 4> mcp_y = {-0.1f, 0.f, -0.1f, -0.4f};
  std::array<float, 4> mcp_x{}, angle{};
  if (o.fingers_touch) {
    mcp_x = {0.5f * (width[0] + width[1]), 0.f, -0.5f * (width[1] + width[2]),
             -0.5f * (width[1] + width[2]) - 0.5f * (width[2] + width[3])};
    angle = {0.f, 0.f, 0.f, 0.f};
  } else {
    mcp_x = {1.12f, 0.f, -1.06f, -2.0f};
    angle = {9.f, 2.f, -6.f, -14.f};
  }
  // Palm: a rounded rectangle from the wrist to the webs.
  const float palm_left = -2.0f - 0.55f, palm_right = 1.12f + 0.62f;  // in FW, local x
  const float palm_top = -3.0f, palm_bottom = 0.85f;                  // in FW, local y
  {
    std::vector<cv::Point2f> poly;
    const float r = 0.7f;
    const std::array<std::array<float, 3>, 4> corners = {{{palm_right - r, palm_bottom - r, 0.f},
                                                          {palm_left + r, palm_bottom - r, 90.f},
                                                          {palm_left + r, palm_top + r, 180.f},
                                                          {palm_right - r, palm_top + r, 270.f}}};
    for (const auto& c : corners)
      for (int a = 0; a <= 90; a += 10) {
        const double t = (c[2] + a) * CV_PI / 180.0;
        poly.push_back(P(fw * (c[0] + r * static_cast<float>(std::cos(t))),
                         fw * (c[1] + r * static_cast<float>(std::sin(t)))));
      }
    fillPoly16(img, poly, skin);
    fillPoly16(h.mask, poly, cv::Scalar(255));
  }
  if (o.forearm) {
    // Narrower than the palm, long enough to leave the image whatever the rotation.
    const float half = 1.55f, x0 = -0.35f;
    const std::vector<cv::Point2f> arm = {
        P(fw * (x0 - half), fw * (palm_top + 0.5f)), P(fw * (x0 + half), fw * (palm_top + 0.5f)),
        P(fw * (x0 + half), -2000.f), P(fw * (x0 - half), -2000.f)};
    fillPoly16(img, arm, skin);
    fillPoly16(h.mask, arm, cv::Scalar(255));
    h.wrist = P(fw * x0, fw * palm_top);
  }
  for (int i = 0; i < 4; ++i) {
    const int f = i + 1;
    const cv::Point2f dl = unit(angle[i]);  // local direction towards the tip
    const cv::Point2f mcp_local(fw * mcp_x[i], fw * mcp_y[i]);
    const cv::Point2f tip_local = mcp_local + fw * tip_mcp[i] * dl;
    const float shift = f == 2 ? static_cast<float>(o.crease_offset_fw) : 0.f;
    const cv::Point2f pip_local = tip_local - fw * (tip_pip[i] + shift) * dl;
    h.mcp[f] = P(mcp_local.x, mcp_local.y);
    h.tip[f] = P(tip_local.x, tip_local.y);
    h.pip[f] = P(pip_local.x, pip_local.y);
    const cv::Point2f d = D(dl);
    const float w = fw * width[i];
    if (f == 4 && !o.little_finger) continue;
    drawCapsule(img, h.mcp[f] - 0.3f * fw * d, h.tip[f] - 0.5f * w * d, w, skin);
    drawCapsule(h.mask, h.mcp[f] - 0.3f * fw * d, h.tip[f] - 0.5f * w * d, w, cv::Scalar(255));
  }
  // Thumb: out to the side and down from the palm's corner; tip-to-IP 1.37 FW, tip-to-MCP 2.7 FW.
  {
    // Adducted: along the index, its axis 1.055 FW from the index's (the sum of their half
    // widths) so that the two touch from the thumb's tip into the palm, its MCP 0.6 FW proximal of
    // the index's (as labelled on the adducted thumbs of the 11k photos).
    const double thumb_angle = o.thumb_adducted ? angle[0] : 48.0;
    const cv::Point2f dl = unit(thumb_angle);
    const cv::Point2f mcp_local =
        o.thumb_adducted ? cv::Point2f(fw * mcp_x[0], fw * mcp_y[0]) - 0.6f * fw * dl +
                               0.5f * (width[0] + 1.15f) * fw * cv::Point2f(dl.y, -dl.x)
                         : cv::Point2f(fw * 2.2f, fw * -1.7f);
    const cv::Point2f tip_local = mcp_local + fw * 2.7f * dl;
    const cv::Point2f ip_local = tip_local - fw * 1.37f * dl;
    h.mcp[0] = P(mcp_local.x, mcp_local.y);
    h.tip[0] = P(tip_local.x, tip_local.y);
    h.pip[0] = P(ip_local.x, ip_local.y);
    const cv::Point2f d = D(dl);
    const float w = 1.15f * fw;
    drawCapsule(img, h.mcp[0] - 1.3f * fw * d, h.tip[0] - 0.5f * w * d, w, skin);
    drawCapsule(h.mask, h.mcp[0] - 1.3f * fw * d, h.tip[0] - 0.5f * w * d, w, cv::Scalar(255));
    h.gap[0] = P(fw * (palm_right + 0.1f), fw * -0.5f);
    if (o.thumb_adducted) {
      // The crease where thumb and index touch, from near the thumb's tip into the palm.
      const cv::Point2f q = perpOf(d);
      const cv::Point2f to_index = h.mcp[1] - h.mcp[0];
      const float towards = to_index.x * q.x + to_index.y * q.y > 0.f ? 0.5f : -0.5f;
      const cv::Point2f side = towards * w * q;
      line16(img, h.mcp[0] + side - 1.0f * fw * d, h.tip[0] + side - 0.6f * fw * d, separation, 1);
      h.gap[0] = h.tip[0] + side - 0.6f * fw * d;
    }
  }
  // Webs: on the palm's edge between neighbouring long fingers.
  for (int g = 1; g < 4; ++g) {
    const float x = 0.5f * (mcp_x[g - 1] + mcp_x[g]);
    h.gap[g] = P(fw * x, fw * palm_bottom);
  }
  // Knuckle creases: two lines across the PIP, one across the DIP (and the IP of the thumb).
  if (o.creases) {
    for (int f = 0; f < 5; ++f) {
      const cv::Point2f d =
          f == 0 ? D(unit(o.thumb_adducted ? angle[0] : 48.0)) : D(unit(angle[f - 1]));
      const cv::Point2f q = perpOf(d);
      const float w = f == 0 ? 1.15f * fw : fw * width[f - 1];
      const float half = 0.32f * w;
      if (f == 4 && !o.little_finger) continue;
      for (float off : {-0.09f, 0.09f}) {
        const cv::Point2f c = h.pip[f] + off * fw * d;
        line16(img, c - half * q, c + half * q, crease, 1);
      }
      if (f > 0) {
        const cv::Point2f c =
            h.tip[f] - dip_of_pip[f - 1] * static_cast<float>(cv::norm(h.pip[f] - h.tip[f])) * d;
        line16(img, c - 0.8f * half * q, c + 0.8f * half * q, crease, 1);
      }
    }
  }
  // Touching fingers: a dark line along each shared edge, from near the tips to the webs.
  if (o.fingers_touch) {
    for (int g = 1; g < 4; ++g) {
      const float x = 0.5f * (mcp_x[g - 1] + mcp_x[g]);
      const float y_end = std::min(mcp_y[g - 1] + tip_mcp[g - 1], mcp_y[g] + tip_mcp[g]) - 0.2f;
      line16(img, P(fw * x, fw * palm_bottom), P(fw * x, fw * y_end), separation, 1);
    }
  }

  cv::RNG rng(12345);
  cv::Mat noise(img.size(), CV_16SC3);
  rng.fill(noise, cv::RNG::NORMAL, 0.0, o.noise_sigma);
  cv::Mat with_noise;
  img.convertTo(with_noise, CV_16SC3);
  with_noise += noise;
  with_noise.convertTo(h.image, CV_8UC3);
  cv::Mat bg(o.size, CV_16SC3, table);
  rng.fill(noise, cv::RNG::NORMAL, 0.0, o.noise_sigma);
  bg += noise;
  bg.convertTo(h.background, CV_8UC3);
  return h;
}

}  // namespace fj::test
