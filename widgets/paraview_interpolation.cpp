#include "widgets/paraview_interpolation.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace tfwb {
namespace {

constexpr double kPi = std::numbers::pi;

// CIE XYZ of the D65 white point, as VTK writes it (observer 2 degrees).
constexpr double kWhiteX = 0.9505, kWhiteY = 1.000, kWhiteZ = 1.089;

// sRGB companding (IEC 61966-2-1): display value <-> linear intensity.
double srgb_to_linear(double c) { return c > 0.04045 ? std::pow((c + 0.055) / 1.055, 2.4) : c / 12.92; }
double linear_to_srgb(double c) { return c > 0.0031308 ? 1.055 * std::pow(c, 1.0 / 2.4) - 0.055 : 12.92 * c; }

// CIELAB's cube root with its linear toe below (6/29)^3 = 0.008856, in VTK's rounded constants.
double lab_f(double t) { return t > 0.008856 ? std::cbrt(t) : 7.787 * t + 16.0 / 116.0; }
double lab_f_inverse(double f) {
  const double cube = f * f * f;
  return cube > 0.008856 ? cube : (f - 16.0 / 116.0) / 7.787;
}

Rgb lerp(const Rgb& a, const Rgb& b, double t) {
  return {a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2])};
}

// ---- Moreland's diverging interpolation (K. Moreland, "Diverging Color Maps for Scientific
// Visualization", ISVC 2009): Msh is Lab in polar form, M = |Lab|, s = angle from the L axis
// (saturation), h = hue angle in the (a, b) plane.
Rgb lab_to_msh(const Rgb& lab) {
  const double m = std::sqrt(lab[0] * lab[0] + lab[1] * lab[1] + lab[2] * lab[2]);
  const double s = m > 0.001 ? std::acos(std::clamp(lab[0] / m, -1.0, 1.0)) : 0.0;
  const double h = s > 0.001 ? std::atan2(lab[2], lab[1]) : 0.0;
  return {m, s, h};
}
Rgb msh_to_lab(const Rgb& msh) {
  return {msh[0] * std::cos(msh[1]), msh[0] * std::sin(msh[1]) * std::cos(msh[2]),
          msh[0] * std::sin(msh[1]) * std::sin(msh[2])};
}
// Smallest angle between two hues.
double hue_distance(double a, double b) {
  double d = std::fmod(std::abs(a - b), 2.0 * kPi);
  return d > kPi ? 2.0 * kPi - d : d;
}
// Hue for an unsaturated colour of magnitude m_unsat next to the saturated `sat`: spun away from
// sat's hue so that the perceptual change along the interpolation stays nearly constant.
double spun_hue(const Rgb& sat, double m_unsat) {
  if (sat[0] >= m_unsat - 0.1) return sat[2];
  const double spin = sat[1] * std::sqrt(m_unsat * m_unsat - sat[0] * sat[0]) / (sat[0] * std::sin(sat[1]));
  return sat[2] > -0.3 * kPi ? sat[2] + spin : sat[2] - spin;
}
Rgb diverging_between(const Rgb& rgb1, const Rgb& rgb2, double t) {
  Rgb m1 = lab_to_msh(srgb_to_lab(rgb1)), m2 = lab_to_msh(srgb_to_lab(rgb2));
  constexpr double kSaturated = 0.05;
  if (m1[1] > kSaturated && m2[1] > kSaturated && hue_distance(m1[2], m2[2]) > 0.33 * kPi) {
    // Two distinct saturated ends: pass through white-ish (M = max(M1, M2, 88)) in the middle.
    const double m_mid = std::max({m1[0], m2[0], 88.0});
    if (t < 0.5) {
      m2 = {m_mid, 0.0, 0.0};
      t = 2.0 * t;
    } else {
      m1 = {m_mid, 0.0, 0.0};
      t = 2.0 * t - 1.0;
    }
  }
  if (m1[1] < kSaturated && m2[1] > kSaturated) m1[2] = spun_hue(m2, m1[0]);
  else if (m2[1] < kSaturated && m1[1] > kSaturated) m2[2] = spun_hue(m1, m2[0]);
  // The hue is an angle: interpolate the short way round (as current VTK does).
  if (m2[2] - m1[2] > kPi) m1[2] += 2.0 * kPi;
  else if (m1[2] - m2[2] > kPi) m2[2] += 2.0 * kPi;
  return lab_to_srgb(msh_to_lab(lerp(m1, m2, t)));
}

Rgb hsv_between(const Rgb& rgb1, const Rgb& rgb2, double t, bool wrap) {
  Rgb a = rgb_to_hsv(rgb1), b = rgb_to_hsv(rgb2);
  if (wrap && std::abs(a[0] - b[0]) > 0.5) {
    if (a[0] > b[0]) a[0] -= 1.0;
    else b[0] -= 1.0;
  }
  Rgb h = lerp(a, b, t);
  if (h[0] < 0.0) h[0] += 1.0;
  return hsv_to_rgb(h);
}

}  // namespace

Rgb srgb_to_lab(const Rgb& rgb) {
  const double r = srgb_to_linear(rgb[0]), g = srgb_to_linear(rgb[1]), b = srgb_to_linear(rgb[2]);
  // Linear sRGB -> XYZ (D65), the matrix of IEC 61966-2-1 rounded to four digits as in VTK.
  const double x = r * 0.4124 + g * 0.3576 + b * 0.1805;
  const double y = r * 0.2126 + g * 0.7152 + b * 0.0722;
  const double z = r * 0.0193 + g * 0.1192 + b * 0.9505;
  const double fx = lab_f(x / kWhiteX), fy = lab_f(y / kWhiteY), fz = lab_f(z / kWhiteZ);
  return {116.0 * fy - 16.0, 500.0 * (fx - fy), 200.0 * (fy - fz)};
}

Rgb lab_to_srgb(const Rgb& lab) {
  const double fy = (lab[0] + 16.0) / 116.0;
  const double fx = lab[1] / 500.0 + fy;
  const double fz = fy - lab[2] / 200.0;
  const double x = kWhiteX * lab_f_inverse(fx), y = kWhiteY * lab_f_inverse(fy), z = kWhiteZ * lab_f_inverse(fz);
  Rgb c{linear_to_srgb(x * 3.2406 + y * -1.5372 + z * -0.4986),   // XYZ -> linear sRGB
        linear_to_srgb(x * -0.9689 + y * 1.8758 + z * 0.0415),
        linear_to_srgb(x * 0.0557 + y * -0.2040 + z * 1.0570)};
  // Out of gamut: scale down by the largest channel, then cut negatives (VTK's simple clipping).
  const double top = std::max({c[0], c[1], c[2]});
  if (top > 1.0)
    for (double& v : c) v /= top;
  for (double& v : c) v = std::max(v, 0.0);
  return c;
}

Rgb rgb_to_hsv(const Rgb& c) {
  const double hi = std::max({c[0], c[1], c[2]}), lo = std::min({c[0], c[1], c[2]});
  const double v = hi;
  const double s = hi > 0.0 ? (hi - lo) / hi : 0.0;
  double h = 0.0;
  if (s > 0.0) {
    const double d = hi - lo;
    if (c[0] == hi) h = (c[1] - c[2]) / (6.0 * d);
    else if (c[1] == hi) h = 1.0 / 3.0 + (c[2] - c[0]) / (6.0 * d);
    else h = 2.0 / 3.0 + (c[0] - c[1]) / (6.0 * d);
    if (h < 0.0) h += 1.0;
  }
  return {h, s, v};
}

Rgb hsv_to_rgb(const Rgb& hsv) {
  const double h6 = (hsv[0] - std::floor(hsv[0])) * 6.0, s = hsv[1], v = hsv[2];
  const int sector = std::min(static_cast<int>(h6), 5);
  const double f = h6 - sector;
  const double p = v * (1.0 - s), q = v * (1.0 - s * f), u = v * (1.0 - s * (1.0 - f));
  switch (sector) {
    case 0: return {v, u, p};
    case 1: return {q, v, p};
    case 2: return {p, v, u};
    case 3: return {p, q, v};
    case 4: return {u, p, v};
    default: return {v, p, q};
  }
}

double pv_segment_position(double x, double x1, double x2, bool log_scale) {
  if (!(x2 > x1)) return 1.0;
  const double t = log_scale ? (std::log10(x) - std::log10(x1)) / (std::log10(x2) - std::log10(x1)) : (x - x1) / (x2 - x1);
  return std::clamp(t, 0.0, 1.0);
}

Rgb pv_color_between(const Rgb& a, const Rgb& b, double t, PvColorSpace space, bool hsv_wrap) {
  switch (space) {
    case PvColorSpace::Rgb: return lerp(a, b, t);
    case PvColorSpace::Step: return t > 0.0 ? b : a;
    case PvColorSpace::Hsv: return hsv_between(a, b, t, hsv_wrap);
    case PvColorSpace::Lab: return lab_to_srgb(lerp(srgb_to_lab(a), srgb_to_lab(b), t));
    case PvColorSpace::Diverging: return diverging_between(a, b, t);
  }
  return lerp(a, b, t);
}

double pv_opacity_between(const PvOpacityNode& a, const PvOpacityNode& b, double t) {
  const double y1 = a.alpha, y2 = b.alpha;
  const double m = std::clamp(a.midpoint, 1e-5, 1.0 - 1e-5);  // VTK keeps the midpoint off the ends
  const double h = a.sharpness;
  // The midpoint goes to t = 0.5, where the value is the average of the two ends.
  t = t < m ? 0.5 * t / m : 0.5 + 0.5 * (t - m) / (1.0 - m);
  if (h > 0.99) return t < 0.5 ? y1 : y2;  // piecewise constant
  if (h < 0.01) return y1 + t * (y2 - y1);  // piecewise linear
  // Sharper: squeeze t towards the ends, then a cubic Hermite curve whose end tangents shrink to
  // 0 as the sharpness grows.
  const double k = 1.0 + 10.0 * h;
  if (t < 0.5) t = 0.5 * std::pow(2.0 * t, k);
  else if (t > 0.5) t = 1.0 - 0.5 * std::pow(2.0 * (1.0 - t), k);
  const double t2 = t * t, t3 = t2 * t;
  const double h00 = 2.0 * t3 - 3.0 * t2 + 1.0, h01 = -2.0 * t3 + 3.0 * t2;  // value bases
  const double h10 = t3 - 2.0 * t2 + t, h11 = t3 - t2;                       // tangent bases
  const double tangent = (1.0 - h) * (y2 - y1);
  const double y = h00 * y1 + h01 * y2 + (h10 + h11) * tangent;
  return std::clamp(y, std::min(y1, y2), std::max(y1, y2));
}

Rgb pv_color_at(const std::vector<PvColorNode>& nodes, double x, PvColorSpace space, bool hsv_wrap, bool log_scale) {
  if (nodes.empty()) return {0.0, 0.0, 0.0};
  if (x <= nodes.front().x) return nodes.front().rgb;
  if (x > nodes.back().x) return nodes.back().rgb;
  // The segment (x1, x2] holding x: a node's own position belongs to the segment on its left.
  const auto it = std::lower_bound(nodes.begin(), nodes.end(), x, [](const PvColorNode& n, double v) { return n.x < v; });
  const PvColorNode& b = *it;
  const PvColorNode& a = *(it - 1);
  return pv_color_between(a.rgb, b.rgb, pv_segment_position(x, a.x, b.x, log_scale), space, hsv_wrap);
}

double pv_opacity_at(const std::vector<PvOpacityNode>& nodes, double x, bool log_scale) {
  if (nodes.empty()) return 0.0;
  // The segment [x1, x2) holding x: a node's own position belongs to the segment on its right.
  const auto it = std::upper_bound(nodes.begin(), nodes.end(), x, [](double v, const PvOpacityNode& n) { return v < n.x; });
  if (it == nodes.end()) return nodes.back().alpha;
  if (it == nodes.begin()) return nodes.front().alpha;
  const PvOpacityNode& b = *it;
  const PvOpacityNode& a = *(it - 1);
  return pv_opacity_between(a, b, pv_segment_position(x, a.x, b.x, log_scale));
}

}  // namespace tfwb
