#include "synth/renderer.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace fj::core {
namespace {

struct FieldView {
  const HeightField& f;
  const float* hbf;  // (height, bottom, footprint) per cell
  std::size_t step;  // floats per row
  int cols, rows;
  float ox, oy, inv_cell;
  const float* bm;
  std::size_t bstep;
  int bcols, brows;
  float inv_block;
  float hmax;

  explicit FieldView(const HeightField& field)
      : f(field),
        hbf(field.packed.ptr<float>(0)),
        step(field.packed.step1()),
        cols(field.cols()),
        rows(field.rows()),
        ox(static_cast<float>(field.origin.x())),
        oy(static_cast<float>(field.origin.y())),
        inv_cell(static_cast<float>(1.0 / field.cell_mm)),
        bm(field.block_max.ptr<float>(0)),
        bstep(field.block_max.step1()),
        bcols(field.block_max.cols),
        brows(field.block_max.rows),
        inv_block(static_cast<float>(1.0 / (field.cell_mm * HeightField::kBlock))),
        hmax(field.max_height) {}

  // At (x, y, z): psi = max(z - height, bottom - z, -footprint), negative inside the hand and
  // continuous (mm), and top = z - height.
  struct Sample {
    float psi, top;
  };
  Sample sample(float x, float y, float z) const {
    const float fx = (x - ox) * inv_cell, fy = (y - oy) * inv_cell;
    if (!(fx >= 0.0f && fy >= 0.0f && fx < cols - 1 && fy < rows - 1)) return {1.0f, 1.0f};
    const int x0 = static_cast<int>(fx), y0 = static_cast<int>(fy);
    const float tx = fx - x0, ty = fy - y0;
    const float* a = hbf + y0 * step + 3 * x0;
    const float* b = a + step;
    const float w00 = (1 - tx) * (1 - ty), w10 = tx * (1 - ty), w01 = (1 - tx) * ty, w11 = tx * ty;
    const float hh = a[0] * w00 + a[3] * w10 + b[0] * w01 + b[3] * w11;
    const float bb = a[1] * w00 + a[4] * w10 + b[1] * w01 + b[4] * w11;
    const float ff = a[2] * w00 + a[5] * w10 + b[2] * w01 + b[5] * w11;
    return {std::max(std::max(z - hh, bb - z), -ff), z - hh};
  }
  float inside(float x, float y, float z) const { return sample(x, y, z).psi; }

  // Underside height at (x, y), mm.
  float underside(float x, float y) const {
    const float fx = (x - ox) * inv_cell, fy = (y - oy) * inv_cell;
    if (!(fx >= 0.0f && fy >= 0.0f && fx < cols - 1 && fy < rows - 1)) return 0.0f;
    const int x0 = static_cast<int>(fx), y0 = static_cast<int>(fy);
    const float tx = fx - x0, ty = fy - y0;
    const float* a = hbf + y0 * step + 3 * x0;
    const float* b = a + step;
    return (a[1] * (1 - tx) + a[4] * tx) * (1 - ty) + (b[1] * (1 - tx) + b[4] * tx) * ty;
  }

  float block(float x, float y) const {
    // Cell (0, 0) spans [-0.5, 0.5) in cell units; block b holds cells [b * kBlock, (b + 1) *
    // kBlock).
    constexpr float inv_b = 1.0f / HeightField::kBlock;
    const float fx = ((x - ox) * inv_cell + 0.5f) * inv_b;
    const float fy = ((y - oy) * inv_cell + 0.5f) * inv_b;
    if (!(fx >= 0.0f && fy >= 0.0f)) return 0.0f;
    const int bx = static_cast<int>(fx), by = static_cast<int>(fy);
    if (bx >= bcols || by >= brows) return 0.0f;
    return bm[by * bstep + bx];
  }
};

struct Hit {
  float x, y, z;
};

// Intersects the ray O + t d (local frame, d.z < 0) with the height field. The ray's footprint
// between z = hmax and the table is cut into block-sized pieces; a piece whose lowest z lies above
// the (dilated) block maximum is skipped, the others are stepped through at about 1.5 cells and
// the crossing is refined by regula falsi.
bool castRay(const FieldView& v, const float O[3], const float d[3], Hit& hit) {
  if (d[2] > -1e-6f) return false;
  const float t0 = -O[2] / d[2];
  const float px = O[0] + t0 * d[0], py = O[1] + t0 * d[1];
  const float wx = d[0] / d[2], wy = d[1] / d[2];  // xy(z) = p0 + z * w
  const float wl = std::sqrt(wx * wx + wy * wy);
  const float block_mm = 1.0f / v.inv_block;
  const float cell = 1.0f / v.inv_cell;
  const int nb = 1 + static_cast<int>(wl * v.hmax / block_mm);
  const float seg = v.hmax / static_cast<float>(nb);  // z extent of one piece
  for (int b = nb - 1; b >= 0; --b) {
    const float z_hi = seg * static_cast<float>(b + 1), z_lo = seg * static_cast<float>(b);
    const float zm = 0.5f * (z_hi + z_lo);
    const float m = v.block(px + zm * wx, py + zm * wy);
    if (m <= z_lo) continue;
    const float ztop = std::min(z_hi, m + 1e-3f);
    const int n = std::max(1, static_cast<int>(std::ceil(wl * (ztop - z_lo) / (1.5f * cell))));
    const float dz = (ztop - z_lo) / static_cast<float>(n);
    float zp = ztop;
    FieldView::Sample sp = v.sample(px + zp * wx, py + zp * wy, zp);
    if (sp.psi <= 0.0f) {
      hit = {px + zp * wx, py + zp * wy, zp};
      return true;
    }
    for (int k = 1; k <= n; ++k) {
      const float z = k == n ? z_lo : ztop - dz * static_cast<float>(k);
      const FieldView::Sample sc = v.sample(px + z * wx, py + z * wy, z);
      if (sc.psi < 0.0f) {
        // Entered the hand between zp and z: regula falsi on psi.
        float za = zp, fa = sp.psi, zb = z, fb = sc.psi;
        for (int it = 0; it < 4; ++it) {
          const float zc = za - fa * (zb - za) / (fb - fa);
          const float fc = v.inside(px + zc * wx, py + zc * wy, zc);
          if (fc > 0.0f) {
            za = zc;
            fa = fc;
          } else {
            zb = zc;
            fb = fc;
          }
        }
        hit = {px + zb * wx, py + zb * wy, zb};
        return true;
      }
      if (sp.top > 0.0f && sc.top <= 0.0f) {
        // Passed the top surface and the underside within one step (a steep ray through a thin
        // part, or a vertical one through a finger): find the top crossing and test it.
        float za = zp, fa = sp.top, zb = z, fb = sc.top;
        for (int it = 0; it < 5; ++it) {
          const float zc = za - fa * (zb - za) / (fb - fa);
          const float fc = v.sample(px + zc * wx, py + zc * wy, zc).top;
          if (fc > 0.0f) {
            za = zc;
            fa = fc;
          } else {
            zb = zc;
            fb = fc;
          }
        }
        const float zh = zb;
        if (v.inside(px + zh * wx, py + zh * wy, zh) <= 0.0f) {
          hit = {px + zh * wx, py + zh * wy, zh};
          return true;
        }
      }
      zp = z;
      sp = sc;
    }
  }
  return false;
}

bool onUnderside(const FieldView& v, const Hit& hit) {
  const float b = v.underside(hit.x, hit.y);
  return b > 0.05f && hit.z < b + 0.2f;
}

struct Surface {
  cv::Vec3f albedo;
  float gx, gy, gloss;
  std::uint8_t part;
};

// Bilinear surface attributes at a hit, over the neighbouring cells that belong to the hand.
Surface surfaceAt(const HeightField& f, float x, float y) {
  const float fx = static_cast<float>((x - f.origin.x()) / f.cell_mm);
  const float fy = static_cast<float>((y - f.origin.y()) / f.cell_mm);
  const int x0 = std::clamp(static_cast<int>(std::floor(fx)), 0, f.cols() - 2);
  const int y0 = std::clamp(static_cast<int>(std::floor(fy)), 0, f.rows() - 2);
  const float tx = std::clamp(fx - x0, 0.0f, 1.0f), ty = std::clamp(fy - y0, 0.0f, 1.0f);
  Surface s{{0, 0, 0}, 0, 0, 0, part::kNone};
  float wsum = 0.0f, wbest = -1.0f;
  for (int j = 0; j < 2; ++j) {
    const int r = y0 + j;
    const float* H = f.height.ptr<float>(r) + x0;
    const cv::Vec2f* G = f.gradient.ptr<cv::Vec2f>(r) + x0;
    const cv::Vec3f* A = f.albedo.ptr<cv::Vec3f>(r) + x0;
    const float* S = f.gloss.ptr<float>(r) + x0;
    const std::uint8_t* P = f.part.ptr<std::uint8_t>(r) + x0;
    for (int i = 0; i < 2; ++i) {
      if (H[i] <= 0.0f) continue;
      const float w = (i ? tx : 1.0f - tx) * (j ? ty : 1.0f - ty) + 1e-6f;
      s.albedo += A[i] * w;
      s.gx += G[i][0] * w;
      s.gy += G[i][1] * w;
      s.gloss += S[i] * w;
      wsum += w;
      if (w > wbest) {
        wbest = w;
        s.part = P[i];
      }
    }
  }
  if (wsum > 0.0f) {
    const float inv = 1.0f / wsum;
    s.albedo *= inv;
    s.gx *= inv;
    s.gy *= inv;
    s.gloss *= inv;
  }
  return s;
}

struct Shader {
  float l[3];
  float ambient, wrap, specular;

  // `underside`: the hit lies on the part of a finger or forearm below its equator; its normal
  // points outwards and a little down (away from the uphill direction of the top surface).
  cv::Vec3f shade(const Surface& s, const float d[3], bool underside = false) const {
    float nx = -s.gx, ny = -s.gy, nz = 1.0f;
    if (underside) {
      const float g = std::sqrt(s.gx * s.gx + s.gy * s.gy) + 1e-6f;
      nx = -s.gx / g;
      ny = -s.gy / g;
      nz = -0.35f;
    }
    const float inv = 1.0f / std::sqrt(nx * nx + ny * ny + nz * nz);
    nx *= inv;
    ny *= inv;
    nz *= inv;
    const float ndl = nx * l[0] + ny * l[1] + nz * l[2];
    const float diffuse = std::max(0.0f, (ndl + wrap) / (1.0f + wrap));
    // Half vector between the light and the direction to the camera (-d).
    float hx = l[0] - d[0], hy = l[1] - d[1], hz = l[2] - d[2];
    const float hn = 1.0f / std::sqrt(hx * hx + hy * hy + hz * hz);
    hx *= hn;
    hy *= hn;
    hz *= hn;
    const float ndh = std::max(0.0f, nx * hx + ny * hy + nz * hz);
    float spec = 0.0f;
    if (s.gloss > 0.0f && ndh > 0.0f) {
      // Schlick's cheap stand-in for pow(ndh, e).
      const float e = 12.0f + 60.0f * s.gloss;
      spec = specular * s.gloss * ndh / (e - (e - 1.0f) * ndh) * 255.0f;
    }
    const float k = ambient + (1.0f - ambient) * diffuse;
    return s.albedo * k + cv::Vec3f(spec, spec, spec);
  }
};

}  // namespace

CameraRays CameraRays::build(const PinholeCamera& camera) {
  CameraRays rays;
  rays.camera = camera;
  const int W = camera.image_size.width, H = camera.image_size.height;
  rays.normalized.create(H, W, CV_32FC2);
  rays.table_xy.create(H, W, CV_32FC2);
  const Eigen::Vector3d C = camera.centre();
  const Eigen::Matrix3d Rt = camera.R.transpose();
  for (int v = 0; v < H; ++v) {
    cv::Vec2f* N = rays.normalized.ptr<cv::Vec2f>(v);
    cv::Vec2f* T = rays.table_xy.ptr<cv::Vec2f>(v);
    for (int u = 0; u < W; ++u) {
      const Eigen::Vector2d n =
          camera.pixelToNormalized({static_cast<double>(u), static_cast<double>(v)});
      N[u] = {static_cast<float>(n.x()), static_cast<float>(n.y())};
      const Eigen::Vector3d d = Rt * Eigen::Vector3d(n.x(), n.y(), 1.0);
      if (d.z() < -1e-12) {
        const double s = -C.z() / d.z();
        T[u] = {static_cast<float>(C.x() + s * d.x()), static_cast<float>(C.y() + s * d.y())};
      } else {
        T[u] = {std::nanf(""), std::nanf("")};
      }
    }
  }
  return rays;
}

cv::Rect projectedBox(const PinholeCamera& camera, const HandPose& pose, const Eigen::Vector2d& lo,
                      const Eigen::Vector2d& hi, double height) {
  double u0 = 1e18, v0 = 1e18, u1 = -1e18, v1 = -1e18;
  bool any = false;
  const int n = 16;
  for (double z : {0.0, height}) {
    for (int i = 0; i <= n; ++i) {
      const double t = static_cast<double>(i) / n;
      const Eigen::Vector2d pts[4] = {{lo.x() + t * (hi.x() - lo.x()), lo.y()},
                                      {lo.x() + t * (hi.x() - lo.x()), hi.y()},
                                      {lo.x(), lo.y() + t * (hi.y() - lo.y())},
                                      {hi.x(), lo.y() + t * (hi.y() - lo.y())}};
      for (const auto& p : pts) {
        const auto px = camera.project(pose.toTable({p.x(), p.y(), z}));
        if (!px) continue;
        any = true;
        u0 = std::min(u0, px->x());
        v0 = std::min(v0, px->y());
        u1 = std::max(u1, px->x());
        v1 = std::max(v1, px->y());
      }
    }
  }
  if (!any) return {};
  const cv::Rect full(0, 0, camera.image_size.width, camera.image_size.height);
  const int x0 = static_cast<int>(std::floor(std::max(u0, -1e6))) - 3;
  const int y0 = static_cast<int>(std::floor(std::max(v0, -1e6))) - 3;
  const int x1 = static_cast<int>(std::ceil(std::min(u1, 1e6))) + 4;
  const int y1 = static_cast<int>(std::ceil(std::min(v1, 1e6))) + 4;
  return cv::Rect(cv::Point(x0, y0), cv::Point(x1, y1)) & full;
}

HandLayer renderHand(const HeightField& field, const ShadowMap& shadow, const CameraRays& rays,
                     const HandPose& pose, const ShadingOptions& options) {
  const PinholeCamera& cam = rays.camera;
  const cv::Size size = cam.image_size;
  HandLayer layer;
  layer.colour = cv::Mat::zeros(size, CV_32FC3);
  layer.alpha = cv::Mat::zeros(size, CV_32F);
  layer.part = cv::Mat::zeros(size, CV_8U);
  layer.shadow = cv::Mat(size, CV_32F, cv::Scalar(1.0));

  const Eigen::Vector2d shadow_lo = shadow.origin;
  const Eigen::Vector2d shadow_hi =
      shadow.origin +
      Eigen::Vector2d(shadow.factor.cols - 1, shadow.factor.rows - 1) * shadow.cell_mm;
  const cv::Rect roi =
      projectedBox(cam, pose, shadow_lo, shadow_hi, field.max_height) |
      projectedBox(cam, pose, field.minCorner(), field.maxCorner(), field.max_height);
  layer.roi = roi & cv::Rect(0, 0, size.width, size.height);
  if (layer.roi.empty()) return layer;

  // Camera in the local frame: rays d_local = M * (xn, yn, 1) from O_local.
  const Eigen::Matrix3d Rz_inv =
      Eigen::AngleAxisd(-pose.angle_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Matrix3f M = (Rz_inv * cam.R.transpose()).cast<float>();
  const Eigen::Vector3f O = pose.toLocal(cam.centre()).cast<float>();
  const float Oa[3] = {O.x(), O.y(), O.z()};
  const Eigen::Vector3d ll = pose.dirToLocal(options.light_table).normalized();
  const Shader shader{
      {static_cast<float>(ll.x()), static_cast<float>(ll.y()), static_cast<float>(ll.z())},
      static_cast<float>(options.ambient),
      static_cast<float>(options.wrap),
      static_cast<float>(options.specular)};
  const FieldView view(field);

  auto rayDir = [&](float xn, float yn, float d[3]) {
    d[0] = M(0, 0) * xn + M(0, 1) * yn + M(0, 2);
    d[1] = M(1, 0) * xn + M(1, 1) * yn + M(1, 2);
    d[2] = M(2, 0) * xn + M(2, 1) * yn + M(2, 2);
    const float inv = 1.0f / std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    d[0] *= inv;
    d[1] *= inv;
    d[2] *= inv;
  };

  const cv::Rect r = layer.roi;
  const cv::Rect field_box =
      projectedBox(cam, pose, field.minCorner(), field.maxCorner(), field.max_height);
  // Pass 1: rays on the even lattice of the region (every second pixel in both directions).
  const int lw = (r.width + 2) / 2 + 1, lh = (r.height + 2) / 2 + 1;
  std::vector<Hit> lattice_hit(static_cast<std::size_t>(lw) * lh);
  std::vector<std::uint8_t> lattice_state(static_cast<std::size_t>(lw) * lh, 0);  // 1 miss, 2 hit
  std::vector<float> lattice_shadow(static_cast<std::size_t>(lw) * lh, 1.0f);
  auto cast = [&](int u, int v, float d[3], Hit& hit) {
    const cv::Vec2f n = rays.normalized.at<cv::Vec2f>(v, u);
    rayDir(n[0], n[1], d);
    if (!field_box.contains(cv::Point(u, v))) return false;
    return castRay(view, Oa, d, hit);
  };
  for (int j = 0; j < lh; ++j) {
    const int v = std::min(r.y + 2 * j, r.br().y - 1);
    for (int i = 0; i < lw; ++i) {
      const int u = std::min(r.x + 2 * i, r.br().x - 1);
      float d[3];
      Hit hit;
      const bool h = cast(u, v, d, hit);
      const std::size_t k = static_cast<std::size_t>(j) * lw + i;
      lattice_hit[k] = hit;
      lattice_state[k] = h ? 2 : 1;
      if (!h && d[2] < 0.0f) {
        const float t0 = -Oa[2] / d[2];
        lattice_shadow[k] = shadow.at(Oa[0] + t0 * d[0], Oa[1] + t0 * d[1]);
      }
    }
  }
  auto state = [&](int i, int j) -> int {
    i = std::clamp(i, 0, lw - 1);
    j = std::clamp(j, 0, lh - 1);
    return lattice_state[static_cast<std::size_t>(j) * lw + i];
  };
  // Lattice cells whose 3x3 neighbourhood of lattice rays agrees (1 all miss, 2 all hit, 0 mixed).
  std::vector<std::uint8_t> agree_cell(static_cast<std::size_t>(lw) * lh, 0);
  for (int j = 0; j < lh; ++j)
    for (int i = 0; i < lw; ++i) {
      int a = state(i, j);
      for (int dj = -1; dj <= 1 && a; ++dj)
        for (int di = -1; di <= 1 && a; ++di)
          if (state(i + di, j + dj) != a) a = 0;
      agree_cell[static_cast<std::size_t>(j) * lw + i] = static_cast<std::uint8_t>(a);
    }
  // Pass 2: every pixel. Where all lattice rays within two lattice steps agree, a miss stays a miss
  // and a hit's surface point is interpolated from its four lattice neighbours (the surface is
  // smooth there); elsewhere the pixel gets its own ray.
  cv::Mat hitmask = cv::Mat::zeros(r.size(), CV_8U);
  for (int v = r.y; v < r.br().y; ++v) {
    const int j0 = (v - r.y) / 2;
    const float ty = 0.5f * static_cast<float>((v - r.y) % 2);
    const cv::Vec2f* N = rays.normalized.ptr<cv::Vec2f>(v);
    cv::Vec3f* C = layer.colour.ptr<cv::Vec3f>(v);
    float* A = layer.alpha.ptr<float>(v);
    std::uint8_t* P = layer.part.ptr<std::uint8_t>(v);
    float* S = layer.shadow.ptr<float>(v);
    std::uint8_t* HM = hitmask.ptr<std::uint8_t>(v - r.y);
    for (int u = r.x; u < r.br().x; ++u) {
      const int i0 = (u - r.x) / 2;
      const float tx = 0.5f * static_cast<float>((u - r.x) % 2);
      const int agree = agree_cell[static_cast<std::size_t>(j0) * lw + i0];
      if (agree == 1) {
        // Table, with the (smooth) shadow interpolated from the lattice.
        const std::size_t k = static_cast<std::size_t>(j0) * lw + i0;
        const std::size_t k1 = std::min(i0 + 1, lw - 1) - i0;
        const std::size_t kj = j0 + 1 < lh ? static_cast<std::size_t>(lw) : 0;
        const float s00 = lattice_shadow[k], s10 = lattice_shadow[k + k1];
        const float s01 = lattice_shadow[k + kj], s11 = lattice_shadow[k + kj + k1];
        if (s00 < 1.0f || s10 < 1.0f || s01 < 1.0f || s11 < 1.0f)
          S[u] = (s00 * (1 - tx) + s10 * tx) * (1 - ty) + (s01 * (1 - tx) + s11 * tx) * ty;
        continue;
      }
      float d[3];
      rayDir(N[u][0], N[u][1], d);
      Hit hit;
      bool is_hit;
      if (agree == 2) {
        const auto at = [&](int i, int j) -> const Hit& {
          return lattice_hit[static_cast<std::size_t>(std::min(j, lh - 1)) * lw +
                             std::min(i, lw - 1)];
        };
        const Hit& h00 = at(i0, j0);
        const Hit& h10 = at(i0 + 1, j0);
        const Hit& h01 = at(i0, j0 + 1);
        const Hit& h11 = at(i0 + 1, j0 + 1);
        const float w00 = (1 - tx) * (1 - ty), w10 = tx * (1 - ty), w01 = (1 - tx) * ty,
                    w11 = tx * ty;
        hit = {h00.x * w00 + h10.x * w10 + h01.x * w01 + h11.x * w11,
               h00.y * w00 + h10.y * w10 + h01.y * w01 + h11.y * w11,
               h00.z * w00 + h10.z * w10 + h01.z * w01 + h11.z * w11};
        is_hit = true;
      } else {
        is_hit = field_box.contains(cv::Point(u, v)) && castRay(view, Oa, d, hit);
      }
      if (is_hit) {
        const Surface sf = surfaceAt(field, hit.x, hit.y);
        C[u] = shader.shade(sf, d, onUnderside(view, hit));
        A[u] = 1.0f;
        P[u] = sf.part;
        HM[u - r.x] = 255;
      } else if (d[2] < 0.0f) {
        const float t0 = -Oa[2] / d[2];
        S[u] = shadow.at(Oa[0] + t0 * d[0], Oa[1] + t0 * d[1]);
      }
    }
  }

  // Supersample the silhouette: pixels whose 3x3 neighbourhood mixes hand and table.
  const int ss = std::max(1, options.supersampling);
  if (ss > 1) {
    cv::Mat dil, ero;
    cv::dilate(hitmask, dil, cv::Mat());
    cv::erode(hitmask, ero, cv::Mat(), cv::Point(-1, -1), 1, cv::BORDER_CONSTANT, 0);
    const int W = size.width, H = size.height;
    auto normalizedAt = [&](float fu, float fv, float& xn, float& yn) {
      const float cu = std::clamp(fu, 0.0f, static_cast<float>(W - 1) - 1e-3f);
      const float cv_ = std::clamp(fv, 0.0f, static_cast<float>(H - 1) - 1e-3f);
      const int u0 = static_cast<int>(cu), v0 = static_cast<int>(cv_);
      const int u1 = std::min(u0 + 1, W - 1), v1 = std::min(v0 + 1, H - 1);
      // Linear extrapolation beyond the outer pixel centres.
      const float tu = fu - u0, tv = fv - v0;
      const cv::Vec2f a = rays.normalized.at<cv::Vec2f>(v0, u0);
      const cv::Vec2f b = rays.normalized.at<cv::Vec2f>(v0, u1);
      const cv::Vec2f c = rays.normalized.at<cv::Vec2f>(v1, u0);
      const cv::Vec2f e = rays.normalized.at<cv::Vec2f>(v1, u1);
      const cv::Vec2f top = a + (b - a) * tu, bot = c + (e - c) * tu;
      const cv::Vec2f n = top + (bot - top) * tv;
      xn = n[0];
      yn = n[1];
    };
    const float inv_n = 1.0f / static_cast<float>(ss * ss);
    for (int y = 0; y < r.height; ++y) {
      const std::uint8_t* D = dil.ptr<std::uint8_t>(y);
      const std::uint8_t* E = ero.ptr<std::uint8_t>(y);
      for (int x = 0; x < r.width; ++x) {
        if (D[x] == E[x]) continue;
        const int u = r.x + x, v = r.y + y;
        cv::Vec3f sum(0, 0, 0);
        int hits = 0;
        for (int j = 0; j < ss; ++j) {
          for (int i = 0; i < ss; ++i) {
            const float fu = u + (i + 0.5f) / ss - 0.5f, fv = v + (j + 0.5f) / ss - 0.5f;
            float xn, yn, d[3];
            normalizedAt(fu, fv, xn, yn);
            rayDir(xn, yn, d);
            Hit hit;
            if (field_box.contains(cv::Point(u, v)) && castRay(view, Oa, d, hit)) {
              sum += shader.shade(surfaceAt(field, hit.x, hit.y), d, onUnderside(view, hit));
              ++hits;
            }
          }
        }
        layer.colour.at<cv::Vec3f>(v, u) = sum * inv_n;
        layer.alpha.at<float>(v, u) = static_cast<float>(hits) * inv_n;
        if (layer.shadow.at<float>(v, u) == 1.0f && hits < ss * ss) {
          float d[3];
          const cv::Vec2f n = rays.normalized.at<cv::Vec2f>(v, u);
          rayDir(n[0], n[1], d);
          if (d[2] < 0.0f) {
            const float t0 = -Oa[2] / d[2];
            layer.shadow.at<float>(v, u) = shadow.at(Oa[0] + t0 * d[0], Oa[1] + t0 * d[1]);
          }
        }
      }
    }
  }
  return layer;
}

cv::Mat lit(const cv::Mat& albedo, const cv::Mat& light) {
  cv::Mat out(albedo.size(), CV_32FC3);
  for (int v = 0; v < out.rows; ++v) {
    const cv::Vec3f* A = albedo.ptr<cv::Vec3f>(v);
    const float* L = light.ptr<float>(v);
    cv::Vec3f* O = out.ptr<cv::Vec3f>(v);
    for (int u = 0; u < out.cols; ++u) O[u] = A[u] * L[u];
  }
  return out;
}

}  // namespace fj::core
