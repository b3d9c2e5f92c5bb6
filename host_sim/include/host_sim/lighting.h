// Illumination: lamp colour from colour temperature, the scripted intensity of every lamp at a
// time, and the illuminance at a floor point (unshadowed) used to set a scene to a given lux.
//
// Colour temperature -> linear RGB of the light relative to its green component, interpolated in
// mired (1e6/T) from a table of black-body values (approximate; 2856 K, 5000 K and 6500 K are the
// ERS-7 white-balance presets). Lamps emit downwards with a cosine lobe; a lamp's `lux` is what
// it alone gives on the floor straight below it.
#ifndef AIBO_HOST_SIM_LIGHTING_H
#define AIBO_HOST_SIM_LIGHTING_H

#include <vector>

#include "host_sim/world.h"

namespace aibo::sim {

Rgb light_tint(double temperature_k);

// Intensity scale of each lamp (and of the ambient light, the last entry) at time t_ms, from the
// world's light script; every scale starts at 1.
std::vector<double> light_scales_at(const Lighting& lighting, double t_ms);

// Unshadowed illuminance (lux, green-channel) on the floor at (x, y) with the given scales.
double floor_lux_at(const Lighting& lighting, const std::vector<double>& scales, double x_mm,
                    double y_mm);

// A lamp as the renderer samples it: tubes are split into kTubeSamples points.
inline constexpr int kTubeSamples = 4;
struct LampSample {
  double x_mm, y_mm, z_mm;
  double intensity;  // lux * mm^2 per sample: E = intensity * cos_emit * cos_recv / r^2
};
void lamp_samples(const Lamp& lamp, LampSample out[kTubeSamples], int* count);

}  // namespace aibo::sim

#endif
