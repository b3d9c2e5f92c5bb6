#include "vision_host/vision_host.h"

#include <cstdio>
#include <fstream>
#include <iterator>
#include <sstream>

namespace aibo::vision::host {

int Rng::normal(int std_q6) {
  // Sum of 12 uniforms in [0, 4096): mean 24576, std 4096 * 1 (Irwin-Hall: sqrt(12/12)).
  std::int64_t sum = 0;
  for (int i = 0; i < 12; ++i) sum += next() & 4095u;
  const std::int64_t dev = sum - 24576;      // std 4096*sqrt(1)... = 4096
  const std::int64_t scaled = dev * std_q6;  // std = 4096 * std_q6
  // divide by 4096*64 with rounding to nearest (symmetric)
  const std::int64_t d = 4096 * 64;
  return static_cast<int>(scaled >= 0 ? (scaled + d / 2) / d : -((-scaled + d / 2) / d));
}

int Rng::uniform(int lo, int hi) {
  return lo + static_cast<int>(next() % static_cast<std::uint32_t>(hi - lo + 1));
}

bool label_from_name(const std::string& name, Label* out) {
  for (int i = 0; i < kLabelCount; ++i) {
    const Label l = label_from_index(static_cast<std::uint32_t>(i));
    if (name == label_name(l)) {
      *out = l;
      return true;
    }
  }
  if (name == "black") {
    *out = Label::kUnknown;
    return true;
  }
  return false;
}

bool parse_samples_csv(const std::string& text, std::vector<LabelledSample>* out,
                       std::string* error) {
  std::istringstream in(text);
  std::string line;
  int line_no = 0;
  bool first_content = true;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> f;
    std::stringstream ls(line);
    std::string cell;
    while (std::getline(ls, cell, ',')) {
      const auto b = cell.find_first_not_of(" \t");
      const auto e = cell.find_last_not_of(" \t");
      f.push_back(b == std::string::npos ? "" : cell.substr(b, e - b + 1));
    }
    auto is_num = [](const std::string& s) {
      if (s.empty()) return false;
      for (char c : s)
        if (c < '0' || c > '9') return false;
      return s.size() <= 3;
    };
    if (first_content && f.size() == 4 && !is_num(f[0])) {  // header line
      first_content = false;
      continue;
    }
    first_content = false;
    if (f.size() != 4 || !is_num(f[0]) || !is_num(f[1]) || !is_num(f[2])) {
      if (error) *error = "line " + std::to_string(line_no) + ": expected Y,Cb,Cr,label";
      return false;
    }
    const int v[3] = {std::stoi(f[0]), std::stoi(f[1]), std::stoi(f[2])};
    if (v[0] > 255 || v[1] > 255 || v[2] > 255) {
      if (error) *error = "line " + std::to_string(line_no) + ": value above 255";
      return false;
    }
    Label l;
    if (is_num(f[3]) && std::stoi(f[3]) < kLabelCount) {
      l = label_from_index(static_cast<std::uint32_t>(std::stoi(f[3])));
    } else if (!label_from_name(f[3], &l)) {
      if (error) *error = "line " + std::to_string(line_no) + ": unknown label '" + f[3] + "'";
      return false;
    }
    out->push_back(LabelledSample{static_cast<std::uint8_t>(v[0]), static_cast<std::uint8_t>(v[1]),
                                  static_cast<std::uint8_t>(v[2]), l});
  }
  return true;
}

std::vector<LabelledSample> samples_from_image(const HostImage& img,
                                               const std::vector<std::uint8_t>& mask, int step) {
  std::vector<LabelledSample> s;
  const std::size_t n = static_cast<std::size_t>(img.width) * static_cast<std::size_t>(img.height);
  for (std::size_t i = 0; i < n && i < mask.size(); i += static_cast<std::size_t>(step)) {
    if (mask[i] >= kLabelCount) continue;
    s.push_back(LabelledSample{img.y[i], img.cb[i], img.cr[i], label_from_index(mask[i])});
  }
  return s;
}

std::vector<std::uint8_t> to_openr_frame(const HostImage& img) {
  const int w = img.width;
  std::vector<std::uint8_t> f(static_cast<std::size_t>(6 * w * img.height), 128);
  for (int y = 0; y < img.height; ++y) {
    std::uint8_t* row = &f[static_cast<std::size_t>(6 * w * y)];
    for (int x = 0; x < w; ++x) {
      const std::size_t i = static_cast<std::size_t>(y * w + x);
      row[x] = img.y[i];
      row[w + x] = img.cr[i];
      row[2 * w + x] = img.cb[i];
    }
  }
  return f;
}

namespace {
// Mean, within-patch std, spread std (x64 for the std columns), from ers7-target.md.
struct StatRow {
  Label label;
  int mean[3];
  int within[3];  // std x10
  int spread[3];  // std x10
};
constexpr StatRow kStats[] = {
    {Label::kGreen, {53, 123, 100}, {20, 43, 19}, {33, 33, 19}},
    {Label::kBlue, {78, 151, 92}, {18, 30, 21}, {37, 15, 16}},
    {Label::kDarkBlue, {21, 130, 127}, {11, 28, 17}, {12, 14, 4}},
    {Label::kPink, {113, 118, 201}, {26, 42, 21}, {34, 26, 28}},
    {Label::kRed, {47, 113, 178}, {9, 20, 17}, {23, 20, 38}},
    {Label::kWhite, {150, 104, 141}, {19, 34, 18}, {53, 29, 38}},
    {Label::kYellow, {142, 57, 162}, {15, 24, 15}, {39, 27, 29}},
    // Orange is not in the measured table: an assumed ball patch between yellow and red, with
    // pink's noise figures.
    {Label::kOrange, {105, 78, 188}, {26, 42, 21}, {34, 26, 28}},
};
std::uint8_t clamp8(int v) { return static_cast<std::uint8_t>(v < 0 ? 0 : v > 255 ? 255 : v); }
}  // namespace

bool ers7_patch_stats(Label l, PatchStats* out) {
  for (const auto& r : kStats) {
    if (r.label != l) continue;
    for (int k = 0; k < 3; ++k) {
      out->mean[k] = r.mean[k];
      out->within_std_q6[k] = (r.within[k] * 64 + 5) / 10;
      out->spread_std_q6[k] = (r.spread[k] * 64 + 5) / 10;
    }
    return true;
  }
  return false;
}

std::vector<LabelledSample> synthetic_patch_samples(std::uint32_t seed, int per_label,
                                                    int pixels_per_patch) {
  Rng rng(seed);
  std::vector<LabelledSample> out;
  for (int li = 1; li < kLabelCount; ++li) {
    const Label l = label_from_index(static_cast<std::uint32_t>(li));
    PatchStats st;
    if (!ers7_patch_stats(l, &st)) continue;
    int made = 0;
    while (made < per_label) {
      int m[3];
      for (int k = 0; k < 3; ++k) m[k] = st.mean[k] + rng.normal(st.spread_std_q6[k]);
      for (int p = 0; p < pixels_per_patch && made < per_label; ++p, ++made) {
        out.push_back(LabelledSample{clamp8(m[0] + rng.normal(st.within_std_q6[0])),
                                     clamp8(m[1] + rng.normal(st.within_std_q6[1])),
                                     clamp8(m[2] + rng.normal(st.within_std_q6[2])), l});
      }
    }
  }
  return out;
}

HostImage synthetic_scene(const SceneSpec& spec, std::vector<std::uint8_t>* truth) {
  constexpr int w = 208, h = 160;
  HostImage img;
  img.width = w;
  img.height = h;
  std::vector<std::uint8_t> lab(static_cast<std::size_t>(w * h), 0);
  auto set = [&](int x, int y, Label l) {
    if (x >= 0 && x < w && y >= 0 && y < h)
      lab[static_cast<std::size_t>(y * w + x)] = label_index(l);
  };
  // Background above the wall stays unknown; the wall is white, 12 rows above the horizon.
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      if (y >= spec.horizon_row)
        set(x, y, Label::kGreen);
      else if (y >= spec.horizon_row - 12)
        set(x, y, Label::kWhite);
    }
  if (spec.draw_lines) {
    // Two field lines on the carpet: a near one crossing the image, and a slanted one.
    for (int x = 0; x < w; ++x) {
      const int yc = spec.horizon_row + 40 + (x * 12) / w;  // slight slope
      for (int t = -2; t <= 2; ++t) set(x, yc + t, Label::kWhite);
    }
    for (int y = spec.horizon_row + 5; y < h; ++y) {
      const int xc = 30 + ((y - spec.horizon_row) * 3) / 4;
      for (int t = -2; t <= 2; ++t) set(xc + t, y, Label::kWhite);
    }
  }
  if (spec.draw_objects) {
    // Beacon: pink over yellow, each 12 wide and 12 high, bottom above the horizon.
    for (int y = spec.horizon_row - 40; y < spec.horizon_row - 16; ++y)
      for (int x = 160; x < 172; ++x)
        set(x, y, y < spec.horizon_row - 28 ? Label::kPink : Label::kYellow);
    // Goal: blue, 50 wide and 24 high, on the horizon.
    for (int y = spec.horizon_row - 22; y < spec.horizon_row + 2; ++y)
      for (int x = 60; x < 110; ++x) set(x, y, Label::kBlue);
    // A red robot patch on the carpet.
    for (int y = spec.horizon_row + 8; y < spec.horizon_row + 20; ++y)
      for (int x = 175; x < 200; ++x) set(x, y, Label::kRed);
    // The ball.
    const int r = spec.ball_r;
    for (int dy = -r; dy <= r; ++dy)
      for (int dx = -r; dx <= r; ++dx)
        if (dx * dx + dy * dy <= r * r) set(spec.ball_x + dx, spec.ball_y + dy, Label::kOrange);
  }
  Rng rng(spec.seed);
  img.y.resize(lab.size());
  img.cb.resize(lab.size());
  img.cr.resize(lab.size());
  for (std::size_t i = 0; i < lab.size(); ++i) {
    PatchStats st;
    int m[3] = {90, 128, 128};
    int sd[3] = {64 * 2, 64 * 2, 64 * 2};
    if (ers7_patch_stats(label_from_index(lab[i]), &st)) {
      for (int k = 0; k < 3; ++k) {
        m[k] = st.mean[k];
        sd[k] = st.within_std_q6[k];
      }
    }
    img.y[i] = clamp8(m[0] + rng.normal(sd[0]));
    img.cb[i] = clamp8(m[1] + rng.normal(sd[1]));
    img.cr[i] = clamp8(m[2] + rng.normal(sd[2]));
  }
  if (truth) *truth = lab;
  return img;
}

bool read_file(const std::string& path, std::vector<std::uint8_t>* out) {
  std::ifstream f(path, std::ios::binary);
  if (!f) return false;
  out->assign(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
  return true;
}

}  // namespace aibo::vision::host
