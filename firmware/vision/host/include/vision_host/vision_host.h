// Host-side helpers for the vision tests, benchmarks and tools (not firmware): labelled samples
// from CSV or image + mask, the ERS-7 patch statistics as a synthetic sample generator, a small
// synthetic soccer scene with its ground-truth label image, and OPEN-R frame packing. Everything
// here is integer-only where it feeds golden digests, so the same inputs arise on every target.
#ifndef AIBO_VISION_HOST_VISION_HOST_H
#define AIBO_VISION_HOST_VISION_HOST_H

#include <cstdint>
#include <string>
#include <vector>

#include "firmware/vision/colour_label.h"
#include "firmware/vision/cube_training.h"

namespace aibo::vision::host {

struct HostImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> y, cb, cr;  // planes, width*height each
};

// Parses "Y,Cb,Cr,label" lines (label by name such as "orange" or by index; '#' comments and one
// header line are allowed). Returns false and says why in *error on a bad line.
bool parse_samples_csv(const std::string& text, std::vector<LabelledSample>* out,
                       std::string* error);
// Label name (label_name() spelling) to label; false if unknown.
bool label_from_name(const std::string& name, Label* out);

// Every pixel whose mask value is a valid label (mask values >= kLabelCount are skipped).
std::vector<LabelledSample> samples_from_image(const HostImage& img,
                                               const std::vector<std::uint8_t>& mask, int step = 1);

// OPEN-R H-layer bytes (Y, Cr, Cb, then three high-frequency bands of 128 per row).
std::vector<std::uint8_t> to_openr_frame(const HostImage& img);

// Deterministic 32-bit generator (xorshift) and an integer approximately-normal deviate (sum of 12
// uniforms, in 1/64 std units), so synthetic data is identical on every target.
struct Rng {
  std::uint32_t s;
  explicit Rng(std::uint32_t seed) : s(seed ? seed : 0x9e3779b9u) {}
  std::uint32_t next() {
    s ^= s << 13;
    s ^= s >> 17;
    s ^= s << 5;
    return s;
  }
  // Normal deviate times std_q6 / 64 (std in 1/64 units), rounded.
  int normal(int std_q6);
  int uniform(int lo, int hi);  // inclusive
};

// The ERS-7 patch statistics of ../shared/docs/ers7-target.md: mean, within-patch std and spread
// of means across robots and sessions, per label (orange is not in that table: an assumed patch,
// see the .cpp). Unknown has none.
struct PatchStats {
  int mean[3];
  int within_std_q6[3];
  int spread_std_q6[3];
};
bool ers7_patch_stats(Label l, PatchStats* out);

// n samples per label, drawn patch by patch: each patch (one robot/session) gets a mean offset from
// the spread, then its pixels the within-patch noise.
std::vector<LabelledSample> synthetic_patch_samples(std::uint32_t seed, int per_label,
                                                    int pixels_per_patch = 50);

// A 208x160 test scene: wall (white border) above the horizon row, green carpet below, two white
// field lines, an orange ball, a pink-over-yellow beacon, a blue goal and a red robot patch,
// coloured from the patch statistics with noise. `truth` is its label image.
struct SceneSpec {
  std::uint32_t seed = 1;
  int horizon_row = 50;
  int ball_x = 120, ball_y = 120, ball_r = 12;
  bool draw_lines = true;
  bool draw_objects = true;
};
HostImage synthetic_scene(const SceneSpec& spec, std::vector<std::uint8_t>* truth);

// Reads a whole file; false if it cannot.
bool read_file(const std::string& path, std::vector<std::uint8_t>* out);

#if defined(AIBO_VISION_HAVE_PNG)
// 8-bit RGB PNG I/O. Tekkotsu's frames store Y, Cb, Cr in R, G, B.
bool read_png_rgb(const std::string& path, int* w, int* h, std::vector<std::uint8_t>* rgb);
bool write_png_rgb(const std::string& path, int w, int h, const std::vector<std::uint8_t>& rgb);
// A Tekkotsu-style frame PNG (Y, Cb, Cr in R, G, B) as planes; false if it cannot be read.
bool read_png_ycbcr(const std::string& path, HostImage* out);
#endif

}  // namespace aibo::vision::host

#endif
