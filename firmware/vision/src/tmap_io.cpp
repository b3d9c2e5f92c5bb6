#include "firmware/vision/tmap_io.h"

namespace aibo::vision {

const char* tmap_status_name(TmapStatus s) {
  switch (s) {
    case TmapStatus::kOk:
      return "ok";
    case TmapStatus::kBadMagic:
      return "not a TMAP file";
    case TmapStatus::kUnsupportedColourSpace:
      return "colour space line is not YUV'8";
    case TmapStatus::kBadDimensions:
      return "bad table dimensions";
    case TmapStatus::kTruncated:
      return "table truncated";
    case TmapStatus::kTrailingBytes:
      return "bytes after the table";
    case TmapStatus::kBadColFile:
      return "malformed .col file";
    case TmapStatus::kUndeclaredClass:
      return "table uses a class the .col file does not declare";
    case TmapStatus::kBadMapping:
      return "mapping names an unknown class";
    case TmapStatus::kBufferTooSmall:
      return "output buffer too small";
    case TmapStatus::kCubeTooSmall:
      return "cube capacity too small for the map";
  }
  return "unknown status";
}

namespace {

struct Reader {
  const char* p;
  const char* end;
  bool at_end() const { return p >= end; }
  void skip_blanks() {
    while (p < end && (*p == ' ' || *p == '\t' || *p == '\r')) ++p;
  }
  bool expect(char c) {
    skip_blanks();
    if (p < end && *p == c) {
      ++p;
      return true;
    }
    return false;
  }
  // A decimal number 0..limit.
  bool number(std::uint32_t limit, std::uint32_t* v) {
    skip_blanks();
    if (p >= end || *p < '0' || *p > '9') return false;
    std::uint32_t x = 0;
    while (p < end && *p >= '0' && *p <= '9') {
      x = x * 10u + static_cast<std::uint32_t>(*p - '0');
      if (x > limit) return false;
      ++p;
    }
    *v = x;
    return true;
  }
  void skip_line() {
    while (p < end && *p != '\n') ++p;
    if (p < end) ++p;
  }
};

bool streq(const char* a, const char* b) {
  while (*a != '\0' && *a == *b) {
    ++a;
    ++b;
  }
  return *a == *b;
}

// log2 of a power of two in 1..256, or -1.
int log2_exact(std::uint32_t n) {
  for (int k = 0; k <= 8; ++k)
    if (n == (1u << k)) return k;
  return -1;
}

}  // namespace

TmapStatus parse_col(const char* text, std::size_t len, TmapClasses& out) {
  for (auto& c : out.classes) {
    c.declared = false;
    c.r = c.g = c.b = 0;
    c.name[0] = '\0';
  }
  out.count = 0;
  if (text == nullptr) return TmapStatus::kBadColFile;
  Reader rd{text, text + len};
  while (!rd.at_end()) {
    rd.skip_blanks();
    if (rd.at_end()) break;
    if (*rd.p == '\n') {
      ++rd.p;
      continue;
    }
    std::uint32_t idx = 0, r = 0, g = 0, b = 0;
    if (!rd.number(kMaxTmapClasses - 1, &idx) || !rd.expect('(') || !rd.number(255, &r) ||
        !rd.number(255, &g) || !rd.number(255, &b) || !rd.expect(')') || !rd.expect('"'))
      return TmapStatus::kBadColFile;
    TmapClass& c = out.classes[idx];
    if (c.declared) return TmapStatus::kBadColFile;
    int n = 0;
    while (!rd.at_end() && *rd.p != '"' && *rd.p != '\n') {
      if (n >= kMaxTmapNameChars) return TmapStatus::kBadColFile;
      c.name[n++] = *rd.p++;
    }
    if (rd.at_end() || *rd.p != '"' || n == 0) return TmapStatus::kBadColFile;
    ++rd.p;
    c.name[n] = '\0';
    c.declared = true;
    c.r = static_cast<std::uint8_t>(r);
    c.g = static_cast<std::uint8_t>(g);
    c.b = static_cast<std::uint8_t>(b);
    if (static_cast<int>(idx) + 1 > out.count) out.count = static_cast<int>(idx) + 1;
    rd.skip_line();  // the rest (merge threshold, colour weight) is CMVision's, not ours
  }
  return out.count > 0 ? TmapStatus::kOk : TmapStatus::kBadColFile;
}

TmapStatus parse_tmap(const std::uint8_t* data, std::size_t len, TmapView& out) {
  if (data == nullptr) return TmapStatus::kBadMagic;
  const char* text = reinterpret_cast<const char*>(data);
  constexpr char kMagic[] = "TMAP\n";
  constexpr char kSpace[] = "YUV'8\n";
  if (len < 5 || std::memcmp(text, kMagic, 5) != 0) return TmapStatus::kBadMagic;
  if (len < 11 || std::memcmp(text + 5, kSpace, 6) != 0) return TmapStatus::kUnsupportedColourSpace;
  Reader rd{text + 11, text + (len < 64 ? len : 64)};  // the size line is short
  std::uint32_t n[3];
  for (auto& v : n)
    if (!rd.number(256, &v)) return TmapStatus::kBadDimensions;
  if (rd.at_end() || *rd.p != '\n') return TmapStatus::kBadDimensions;
  ++rd.p;
  int shifts[3];
  for (int k = 0; k < 3; ++k) {
    const int lg = log2_exact(n[k]);
    if (lg < 0) return TmapStatus::kBadDimensions;
    shifts[k] = 8 - lg;
  }
  const std::size_t header = static_cast<std::size_t>(rd.p - text);
  const std::size_t cells = static_cast<std::size_t>(n[0]) * n[1] * n[2];
  if (len - header < cells) return TmapStatus::kTruncated;
  if (len - header > cells) return TmapStatus::kTrailingBytes;
  out.cells = data + header;
  out.ny = static_cast<std::uint16_t>(n[0]);
  out.nu = static_cast<std::uint16_t>(n[1]);
  out.nv = static_cast<std::uint16_t>(n[2]);
  out.y_shift = static_cast<std::uint8_t>(shifts[0]);
  out.u_shift = static_cast<std::uint8_t>(shifts[1]);
  out.v_shift = static_cast<std::uint8_t>(shifts[2]);
  return TmapStatus::kOk;
}

TmapStatus resolve_tmap_mapping(const TmapView& tm, const TmapClasses& classes,
                                const TmapClassMapping* mapping, std::size_t n_mapping,
                                Label (&class_to_label)[kMaxTmapClasses]) {
  for (auto& l : class_to_label) l = Label::kUnknown;
  for (std::size_t m = 0; m < n_mapping; ++m) {
    if (mapping[m].class_name == nullptr || !is_valid_label(label_index(mapping[m].label)))
      return TmapStatus::kBadMapping;
    bool found = false;
    for (int c = 0; c < kMaxTmapClasses; ++c) {
      if (classes.classes[c].declared && streq(classes.classes[c].name, mapping[m].class_name)) {
        class_to_label[c] = mapping[m].label;
        found = true;
      }
    }
    if (!found) return TmapStatus::kBadMapping;
  }
  const std::size_t cells = static_cast<std::size_t>(tm.ny) * tm.nu * tm.nv;
  for (std::size_t i = 0; i < cells; ++i) {
    const std::uint8_t c = tm.cells[i];
    if (c >= kMaxTmapClasses || !classes.classes[c].declared) return TmapStatus::kUndeclaredClass;
  }
  return TmapStatus::kOk;
}

void write_tmap_export_header(std::uint8_t* out) {
  constexpr char kHeader[] = "TMAP\nYUV'8\n16 64 64\n";
  static_assert(sizeof(kHeader) - 1 == kTmapExportHeaderBytes, "header length");
  std::memcpy(out, kHeader, kTmapExportHeaderBytes);
}

TmapStatus export_col(char* out, std::size_t capacity, std::size_t* written) {
  if (written != nullptr) *written = 0;
  std::size_t n = 0;
  auto put = [&](char ch) {
    if (out != nullptr && n < capacity) out[n] = ch;
    ++n;
  };
  auto put_num = [&](std::uint32_t v) {
    char d[4];
    int k = 0;
    do {
      d[k++] = static_cast<char>('0' + v % 10u);
      v /= 10u;
    } while (v != 0 && k < 4);
    while (k > 0) put(d[--k]);
  };
  for (int l = 0; l < kLabelCount; ++l) {
    const Label label = label_from_index(static_cast<std::uint32_t>(l));
    const std::uint32_t rgb = label_display_rgb(label);
    put_num(static_cast<std::uint32_t>(l));
    put(' ');
    put('(');
    put_num(rgb >> 16);
    put(' ');
    put_num((rgb >> 8) & 0xffu);
    put(' ');
    put_num(rgb & 0xffu);
    put(')');
    put(' ');
    put('"');
    for (const char* s = label_name(label); *s != '\0'; ++s) put(*s);
    put('"');
    for (const char* s = " 8 0.75\n"; *s != '\0'; ++s) put(*s);
  }
  if (out == nullptr || n > capacity) return TmapStatus::kBufferTooSmall;
  if (written != nullptr) *written = n;
  return TmapStatus::kOk;
}

}  // namespace aibo::vision
