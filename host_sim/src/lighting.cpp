#include "host_sim/lighting.h"

#include "host_sim/det_math.h"

namespace aibo::sim {
namespace {

struct TintRow {
  double kelvin, r, b;  // R/G and B/G of a black body as a camera sees it (approximate)
};
constexpr TintRow kTints[] = {
    {1500, 2.30, 0.12}, {2000, 1.85, 0.28}, {2856, 1.45, 0.50}, {3500, 1.28, 0.64},
    {4000, 1.19, 0.73}, {5000, 1.07, 0.88}, {6500, 0.95, 1.04}, {8000, 0.89, 1.15},
    {10000, 0.84, 1.25}, {12000, 0.81, 1.31},
};
constexpr int kTintRows = static_cast<int>(sizeof(kTints) / sizeof(kTints[0]));

}  // namespace

Rgb light_tint(double temperature_k) {
  if (temperature_k <= kTints[0].kelvin) return Rgb{kTints[0].r, 1.0, kTints[0].b};
  for (int i = 1; i < kTintRows; ++i) {
    if (temperature_k <= kTints[i].kelvin) {
      const double m0 = 1e6 / kTints[i - 1].kelvin;
      const double m1 = 1e6 / kTints[i].kelvin;
      const double f = (1e6 / temperature_k - m0) / (m1 - m0);
      return Rgb{kTints[i - 1].r + f * (kTints[i].r - kTints[i - 1].r), 1.0,
                 kTints[i - 1].b + f * (kTints[i].b - kTints[i - 1].b)};
    }
  }
  return Rgb{kTints[kTintRows - 1].r, 1.0, kTints[kTintRows - 1].b};
}

std::vector<double> light_scales_at(const Lighting& lighting, double t_ms) {
  const std::size_t n = lighting.lamps.size();
  std::vector<double> scales(n + 1, 1.0);
  for (const LightEvent& e : lighting.script) {
    if (t_ms < e.t_ms) break;
    const std::size_t first = e.lamp < 0 ? 0 : static_cast<std::size_t>(e.lamp);
    const std::size_t last = e.lamp < 0 ? n : static_cast<std::size_t>(e.lamp);
    for (std::size_t i = first; i <= last; ++i) {
      if (e.duration_ms > 0.0 && t_ms < e.t_ms + e.duration_ms) {
        const double f = (t_ms - e.t_ms) / e.duration_ms;
        scales[i] = scales[i] + f * (e.scale - scales[i]);
      } else {
        scales[i] = e.scale;
      }
    }
  }
  return scales;
}

void lamp_samples(const Lamp& lamp, LampSample out[kTubeSamples], int* count) {
  const double intensity = lamp.lux * lamp.z_mm * lamp.z_mm;
  if (lamp.length_mm <= 0.0) {
    out[0] = LampSample{lamp.x_mm, lamp.y_mm, lamp.z_mm, intensity};
    *count = 1;
    return;
  }
  double s = 0, c = 0;
  dm::sincos(lamp.yaw_rad, &s, &c);
  for (int i = 0; i < kTubeSamples; ++i) {
    const double f = (static_cast<double>(i) + 0.5) / kTubeSamples - 0.5;
    out[i] = LampSample{lamp.x_mm + c * f * lamp.length_mm, lamp.y_mm + s * f * lamp.length_mm,
                        lamp.z_mm, intensity / kTubeSamples};
  }
  *count = kTubeSamples;
}

double floor_lux_at(const Lighting& lighting, const std::vector<double>& scales, double x_mm,
                    double y_mm) {
  double e = lighting.ambient_lux * scales.back();
  for (std::size_t l = 0; l < lighting.lamps.size(); ++l) {
    LampSample s[kTubeSamples];
    int n = 0;
    lamp_samples(lighting.lamps[l], s, &n);
    for (int i = 0; i < n; ++i) {
      const double dx = s[i].x_mm - x_mm, dy = s[i].y_mm - y_mm, dz = s[i].z_mm;
      const double r2 = dx * dx + dy * dy + dz * dz;
      // cos_emit * cos_recv / r^2 = dz^2 / r^4 for a horizontal floor under a downward lamp.
      e += scales[l] * s[i].intensity * dz * dz / (r2 * r2);
    }
  }
  return e;
}

}  // namespace aibo::sim
