// Random and adversarial label images for the run-length and region tests (test code).
#ifndef AIBO_TESTS_VISION_LABEL_IMAGES_H
#define AIBO_TESTS_VISION_LABEL_IMAGES_H

#include <memory>
#include <string>
#include <vector>

#include "firmware/vision/frame_view.h"
#include "vision_host/vision_host.h"

namespace aibo::vision {

inline std::unique_ptr<LabelImage> blank_image(int w = 208, int h = 160) {
  auto img = std::make_unique<LabelImage>();
  std::memset(img->px, 0, sizeof img->px);
  img->width = static_cast<std::int16_t>(w);
  img->height = static_cast<std::int16_t>(h);
  return img;
}

inline std::unique_ptr<LabelImage> make_uniform(Label l) {
  auto img = blank_image();
  std::memset(img->px, label_index(l), sizeof img->px);
  return img;
}

inline std::unique_ptr<LabelImage> make_checkerboard(int cell, Label a = Label::kPink,
                                                     Label b = Label::kBlue) {
  auto img = blank_image();
  for (int y = 0; y < img->height; ++y)
    for (int x = 0; x < img->width; ++x)
      img->px[y][x] = label_index(((x / cell + y / cell) & 1) ? b : a);
  return img;
}

// Blobs of a few colours on a random background; density controls noise.
inline std::unique_ptr<LabelImage> make_random(std::uint32_t seed, int noise_per_mille, int w = 208,
                                               int h = 160) {
  host::Rng rng(seed);
  auto img = blank_image(w, h);
  const Label palette[] = {Label::kGreen, Label::kOrange, Label::kPink, Label::kYellow,
                           Label::kWhite, Label::kBlue,   Label::kRed};
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) img->px[y][x] = label_index(Label::kGreen);
  for (int b = 0; b < 40; ++b) {
    const Label l = palette[rng.uniform(0, 6)];
    const int cx = rng.uniform(0, w - 1), cy = rng.uniform(0, h - 1), r = rng.uniform(1, 20);
    for (int y = cy - r; y <= cy + r; ++y)
      for (int x = cx - r; x <= cx + r; ++x)
        if (x >= 0 && y >= 0 && x < w && y < h &&
            (x - cx) * (x - cx) + (y - cy) * (y - cy) <= r * r)
          img->px[y][x] = label_index(l);
  }
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      if (rng.uniform(0, 999) < noise_per_mille)
        img->px[y][x] =
            label_index(label_from_index(static_cast<std::uint32_t>(rng.uniform(0, 8))));
  return img;
}

struct NamedImage {
  std::string name;
  std::unique_ptr<LabelImage> img;
};

inline std::vector<NamedImage> test_label_images() {
  std::vector<NamedImage> v;
  v.push_back({"checkerboard", make_checkerboard(1)});
  v.push_back({"checkerboard3", make_checkerboard(3)});
  v.push_back({"uniform_pink", make_uniform(Label::kPink)});
  v.push_back({"uniform_green", make_uniform(Label::kGreen)});
  auto h = blank_image();
  auto vs = blank_image();
  auto diag = blank_image();
  auto comb = blank_image();
  auto spiral = blank_image();
  for (int y = 0; y < 160; ++y)
    for (int x = 0; x < 208; ++x) {
      h->px[y][x] = label_index((y & 1) ? Label::kOrange : Label::kYellow);
      vs->px[y][x] = label_index(((x / 2) & 1) ? Label::kOrange : Label::kGreen);
      diag->px[y][x] = label_index((((x + y) / 3) & 1) ? Label::kPink : Label::kBlue);
      // Comb: teeth joined only at the bottom, so merges happen late and chain far.
      comb->px[y][x] = label_index((y == 159 || (x & 1) == 0) ? Label::kRed : Label::kWhite);
    }
  // Spiral of one colour: one region whose runs join in a long chain.
  {
    int x0 = 0, y0 = 0, x1 = 207, y1 = 159;
    while (x0 <= x1 && y0 <= y1) {
      for (int x = x0; x <= x1; ++x) spiral->px[y0][x] = label_index(Label::kOrange);
      for (int y = y0; y <= y1; ++y) spiral->px[y][x1] = label_index(Label::kOrange);
      for (int x = x0; x <= x1; ++x) spiral->px[y1][x] = label_index(Label::kOrange);
      for (int y = y0 + 2; y <= y1; ++y) spiral->px[y][x0] = label_index(Label::kOrange);
      if (x0 + 2 <= x1) spiral->px[y0 + 2][x0 + 1] = label_index(Label::kOrange);
      x0 += 2;
      y0 += 2;
      x1 -= 2;
      y1 -= 2;
    }
  }
  v.push_back({"stripes_h", std::move(h)});
  v.push_back({"stripes_v", std::move(vs)});
  v.push_back({"stripes_diag", std::move(diag)});
  v.push_back({"comb", std::move(comb)});
  v.push_back({"spiral", std::move(spiral)});
  v.push_back({"random_clean", make_random(7, 0)});
  v.push_back({"random_noisy", make_random(8, 30)});
  v.push_back({"random_small", make_random(9, 100, 37, 23)});
  return v;
}

}  // namespace aibo::vision

#endif
