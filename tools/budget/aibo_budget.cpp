// aibo_budget: host tool of the budget machinery (docs/budget.md).
//
//   aibo_budget stagemap --nm <nm output> --rules <rules> --out <stage map>
//       Function ranges -> stages for tools/qemu_plugin/budget_plugin.so (stage_rules.h).
//   aibo_budget png2yuv --out <raw> <png>...
//       YUV-in-PNG frames (R = Y, G = Cb, B = Cr, 208 x 160) -> concatenated planar Y, Cb, Cr.
//   aibo_budget report --counts <plugin counts> [--stats <workload output>] [--size <size md>]
//                      --md <out.md> --json <out.json> [--title <text>]
//                      [--gate <name>=<stage>[+<stage>...]:<ms>]...
//                      [--calibrate <stage>[+<stage>...]:<measured ms>:<tolerance %>]
//                      [--min-frames <n>] [--funcs <plugin funcs file> --map <stage map>]
//                      [--sum <label>=<stage>[+<stage>...]]...
//       Per-stage counts and low/central/high estimates (cost_model.h) per frame and in the
//       mean (stages that executed nothing are left out; --sum adds a row for a group of
//       stages), the frame total against 33.3 ms, static memory; gates on the per-frame HIGH
//       estimate (the worst frame must pass). `*` as a stage list means every budget stage.
//       With --funcs/--map, also the costliest functions per budget stage (where the
//       instructions and misses go). Exit status 1 when a gate or the calibration fails, 2 on
//       bad input.
//
// Host code: the standard library, libpng; built with the host compiler in every build
// (tools/budget/CMakeLists.txt), including the ERS-7 cross build.
#include <png.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "cost_model.h"
#include "stage_rules.h"

namespace {

using aibo::budget::Counts;
using aibo::budget::Estimate;

using aibo::budget::kPrefTimelyInsns;

std::string read_text(const std::string& path, bool* ok) {
  std::ifstream f(path, std::ios::binary);
  *ok = static_cast<bool>(f);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

bool write_text(const std::string& path, const std::string& text) {
  std::ofstream f(path, std::ios::binary);
  f << text;
  return static_cast<bool>(f);
}

int usage() {
  std::cerr << "usage: aibo_budget stagemap|png2yuv|report ... (see tools/budget/aibo_budget.cpp)\n";
  return 2;
}

// ---- stagemap ----
int cmd_stagemap(const std::vector<std::string>& args) {
  std::string nm, rules, out;
  for (std::size_t i = 0; i + 1 < args.size(); i += 2) {
    if (args[i] == "--nm") nm = args[i + 1];
    else if (args[i] == "--rules") rules = args[i + 1];
    else if (args[i] == "--out") out = args[i + 1];
    else return usage();
  }
  bool ok1 = false, ok2 = false;
  const std::string nm_text = read_text(nm, &ok1);
  const std::string rules_text = read_text(rules, &ok2);
  if (!ok1 || !ok2 || out.empty()) return usage();
  const auto ranges = aibo::budget::build_stage_map(aibo::budget::parse_nm(nm_text),
                                                    aibo::budget::parse_rules(rules_text));
  std::map<std::string, int> per_stage;
  for (const auto& r : ranges) ++per_stage[r.stage];
  if (!write_text(out, aibo::budget::format_stage_map(ranges))) return 2;
  for (const auto& [stage, n] : per_stage) {
    if (stage != "other" && stage != "-") std::cout << "stagemap: " << stage << ": " << n << " functions\n";
  }
  return 0;
}

// ---- png2yuv ----
bool read_png_planar(const std::string& path, std::vector<std::uint8_t>* planes, int* w, int* h) {
  png_image img{};
  img.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&img, path.c_str())) return false;
  img.format = PNG_FORMAT_RGB;
  std::vector<std::uint8_t> rgb(PNG_IMAGE_SIZE(img));
  if (!png_image_finish_read(&img, nullptr, rgb.data(), 0, nullptr)) return false;
  *w = static_cast<int>(img.width);
  *h = static_cast<int>(img.height);
  const std::size_t n = static_cast<std::size_t>(*w) * static_cast<std::size_t>(*h);
  planes->assign(3 * n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    (*planes)[i] = rgb[3 * i];              // R = Y
    (*planes)[n + i] = rgb[3 * i + 1];      // G = Cb
    (*planes)[2 * n + i] = rgb[3 * i + 2];  // B = Cr
  }
  return true;
}

int cmd_png2yuv(const std::vector<std::string>& args) {
  std::string out;
  std::vector<std::string> inputs;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--out" && i + 1 < args.size()) out = args[++i];
    else inputs.push_back(args[i]);
  }
  if (out.empty() || inputs.empty()) return usage();
  std::string all;
  for (const auto& in : inputs) {
    std::vector<std::uint8_t> planes;
    int w = 0, h = 0;
    if (!read_png_planar(in, &planes, &w, &h) || w != 208 || h != 160) {
      std::cerr << "png2yuv: " << in << " is not a readable 208x160 PNG\n";
      return 2;
    }
    all.append(reinterpret_cast<const char*>(planes.data()), planes.size());
  }
  return write_text(out, all) ? 0 : 2;
}

// ---- report ----
struct CountsFile {
  std::map<int, std::string> stage_names;
  std::map<int, std::map<int, Counts>> by_frame;  // frame -> stage id -> counts
};

// Version 2 of the plugin's records appends the software-prefetch counters (version 1 files
// have none: all 0).
void read_prefetch_fields(std::istringstream& ls, Counts* c) {
  Counts p;
  if (ls >> p.prefs >> p.pref_uncredited >> p.pref_fills >> p.pref_late >> p.pref_stalled) {
    c->prefs = p.prefs;
    c->pref_uncredited = p.pref_uncredited;
    c->pref_fills = p.pref_fills;
    c->pref_late = p.pref_late;
    c->pref_stalled = p.pref_stalled;
  }
}

bool parse_counts(const std::string& text, CountsFile* cf) {
  std::istringstream in(text);
  std::string line;
  bool header = false;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::string kind;
    ls >> kind;
    if (kind == "budget-counts") {
      header = true;
    } else if (kind == "stage") {
      int id;
      std::string name;
      if (ls >> id >> name) cf->stage_names[id] = name;
    } else if (kind == "count") {
      int frame, stage;
      Counts c;
      if (ls >> frame >> stage >> c.insns >> c.loads >> c.stores >> c.l1i_misses >> c.l1d_misses >>
          c.l2_misses >> c.l2_writebacks) {
        read_prefetch_fields(ls, &c);
        cf->by_frame[frame][stage] += c;
      }
    }
  }
  return header;
}

// Per-function counts from the plugin's funcs= file, named through the stage map.
struct FuncRow {
  std::string stage, name;
  Counts c;
};

std::string short_name(std::string n) {
  const std::string anon = "(anonymous namespace)";
  for (auto p = n.find(anon); p != std::string::npos; p = n.find(anon)) n.replace(p, anon.size(), "{anon}");
  const auto paren = n.find('(');
  return paren == std::string::npos ? n : n.substr(0, paren);
}

std::vector<FuncRow> parse_funcs(const std::string& funcs, const std::string& map, bool* ok) {
  std::map<std::uint64_t, std::string> names;
  {
    std::istringstream in(map);
    std::string line;
    while (std::getline(in, line)) {
      if (line.empty() || line[0] == '#') continue;
      std::istringstream ls(line);
      std::string start, end, stage, name;
      if (!(ls >> start >> end >> stage)) continue;
      std::getline(ls, name);
      names[std::stoull(start, nullptr, 16)] = short_name(aibo::budget::trim(name));
    }
  }
  std::map<int, std::string> stage_names;
  std::map<std::pair<int, std::string>, Counts> acc;
  std::istringstream in(funcs);
  std::string line;
  *ok = false;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::string kind;
    ls >> kind;
    if (kind == "budget-funcs") {
      *ok = true;
    } else if (kind == "stage") {
      int id;
      std::string name;
      if (ls >> id >> name) stage_names[id] = name;
    } else if (kind == "fn") {
      int stage;
      std::string start;
      Counts c;
      if (ls >> stage >> start >> c.insns >> c.loads >> c.stores >> c.l1i_misses >> c.l1d_misses >>
          c.l2_misses >> c.l2_writebacks) {
        read_prefetch_fields(ls, &c);
        const std::uint64_t a = std::stoull(start, nullptr, 16);
        const std::string name = a == 0 ? "(outside every function)"
                                 : names.count(a) ? names[a] : ("0x" + start);
        acc[{stage, name}] += c;  // functions with the same short name (overloads) merge
      }
    }
  }
  std::vector<FuncRow> rows;
  for (const auto& [k, c] : acc) rows.push_back(FuncRow{stage_names[k.first], k.second, c});
  return rows;
}

struct FrameStats {
  long runs = -1, regions = -1;
};

std::map<int, FrameStats> parse_stats(const std::string& text) {
  std::map<int, FrameStats> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::string k1, k2, k3;
    int frame;
    FrameStats s;
    if (ls >> k1 >> frame >> k2 >> s.runs >> k3 >> s.regions && k1 == "frame" && k2 == "runs" &&
        k3 == "regions") {
      out[frame] = s;
    }
  }
  return out;
}

struct SizeRow {
  std::string name;
  long text = 0, data = 0, bss = 0;
};

std::vector<SizeRow> parse_size_md(const std::string& text) {
  std::vector<SizeRow> rows;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (line.size() < 2 || line[0] != '|') continue;
    std::vector<std::string> cells;
    std::string cell;
    std::istringstream ls(line.substr(1));
    while (std::getline(ls, cell, '|')) cells.push_back(aibo::budget::trim(cell));
    if (cells.size() < 4) continue;
    SizeRow r;
    r.name = cells[0];
    char* end = nullptr;
    r.text = std::strtol(cells[1].c_str(), &end, 10);
    if (end == cells[1].c_str()) continue;  // header or separator
    r.data = std::strtol(cells[2].c_str(), nullptr, 10);
    r.bss = std::strtol(cells[3].c_str(), nullptr, 10);
    rows.push_back(r);
  }
  return rows;
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string part;
  std::istringstream in(s);
  while (std::getline(in, part, sep)) out.push_back(part);
  return out;
}

std::string fmt(double v, int decimals = 3) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

std::string json_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '"' || c == '\\') o += '\\';
    o += c;
  }
  return o;
}

bool is_budget_stage(const std::string& name) { return name != "other" && name != "dma"; }

struct Gate {
  std::string name;
  std::vector<std::string> stages;  // empty = every budget stage
  double limit_ms = 0;
};

int cmd_report(const std::vector<std::string>& args) {
  std::string counts_path, stats_path, size_path, md_path, json_path, title = "Budget report";
  std::vector<Gate> gates;
  std::string calibrate, funcs_path, map_path;
  std::vector<std::pair<std::string, std::vector<std::string>>> sums;  // --sum rows
  int min_frames = 1;
  for (std::size_t i = 0; i + 1 < args.size(); i += 2) {
    const std::string& a = args[i];
    const std::string& v = args[i + 1];
    if (a == "--counts") counts_path = v;
    else if (a == "--stats") stats_path = v;
    else if (a == "--size") size_path = v;
    else if (a == "--md") md_path = v;
    else if (a == "--json") json_path = v;
    else if (a == "--title") title = v;
    else if (a == "--calibrate") calibrate = v;
    else if (a == "--min-frames") min_frames = std::atoi(v.c_str());
    else if (a == "--funcs") funcs_path = v;
    else if (a == "--map") map_path = v;
    else if (a == "--sum") {
      const auto eq = v.find('=');
      if (eq == std::string::npos || eq + 1 >= v.size()) return usage();
      sums.emplace_back(v.substr(0, eq), split(v.substr(eq + 1), '+'));
    } else if (a == "--gate") {
      const auto eq = v.find('=');
      const auto colon = v.rfind(':');
      if (eq == std::string::npos || colon == std::string::npos || colon < eq) return usage();
      Gate g;
      g.name = v.substr(0, eq);
      const std::string list = v.substr(eq + 1, colon - eq - 1);
      if (list != "*") g.stages = split(list, '+');
      g.limit_ms = std::atof(v.substr(colon + 1).c_str());
      gates.push_back(g);
    } else {
      return usage();
    }
  }
  bool ok = false;
  CountsFile cf;
  if (!parse_counts(read_text(counts_path, &ok), &cf) || !ok) {
    std::cerr << "report: cannot read counts " << counts_path << "\n";
    return 2;
  }
  std::map<int, FrameStats> stats;
  if (!stats_path.empty()) stats = parse_stats(read_text(stats_path, &ok));
  std::vector<SizeRow> sizes;
  if (!size_path.empty()) {
    const std::string t = read_text(size_path, &ok);
    if (ok) sizes = parse_size_md(t);
  }

  // Frames: those the workload reported, else every marked frame but the last (tear-down).
  std::vector<int> frames;
  if (!stats.empty()) {
    for (const auto& [f, s] : stats) frames.push_back(f);
  } else {
    int last = cf.by_frame.empty() ? 0 : cf.by_frame.rbegin()->first;
    for (int f = 1; f < last; ++f) frames.push_back(f);
  }
  std::vector<std::string> stages;  // budget stages, in id order
  for (const auto& [id, name] : cf.stage_names) {
    if (is_budget_stage(name)) stages.push_back(name);
  }
  auto frame_stage = [&](int frame, const std::string& stage) {
    Counts c;
    auto it = cf.by_frame.find(frame);
    if (it == cf.by_frame.end()) return c;
    for (const auto& [id, n] : it->second) {
      if (cf.stage_names[id] == stage) c += n;
    }
    return c;
  };
  // A stage of the map that executed nothing in any measured frame (e.g. encode_runs, linked
  // but not called by the fused pipeline) is left out of the tables; gates still see it (and
  // fail on an empty stage).
  {
    std::vector<std::string> ran;
    for (const auto& st : stages) {
      std::uint64_t n = 0;
      for (int f : frames) n += frame_stage(f, st).insns;
      if (n > 0) ran.push_back(st);
    }
    stages = ran;
  }
  auto frame_sum = [&](int frame, const std::vector<std::string>& list) {
    Counts c;
    for (const auto& s : (list.empty() ? stages : list)) c += frame_stage(frame, s);
    return c;
  };

  const double nf = frames.empty() ? 1.0 : static_cast<double>(frames.size());
  std::ostringstream md, js;
  md << "# " << title << "\n\n";
  md << "Counted by qemu-mipsel with tools/qemu_plugin/budget_plugin.so (RM7000 cache model); "
        "time from the cost model in docs/budget.md: low / central / high = CPI "
     << aibo::budget::kLow.cpi << " / " << aibo::budget::kCentral.cpi << " / "
     << aibo::budget::kHigh.cpi << ", L1 miss " << aibo::budget::kLow.l2_hit_cycles << " / "
     << aibo::budget::kCentral.l2_hit_cycles << " / " << aibo::budget::kHigh.l2_hit_cycles
     << " cycles, L2 miss " << aibo::budget::kLow.memory_cycles << " / "
     << aibo::budget::kCentral.memory_cycles << " / " << aibo::budget::kHigh.memory_cycles
     << " cycles, prefetch fill (bus) " << fmt(aibo::budget::kLow.bus_line_cycles, 1) << " / "
     << fmt(aibo::budget::kCentral.bus_line_cycles, 1) << " / "
     << fmt(aibo::budget::kHigh.bus_line_cycles, 1)
     << " cycles, 576 MHz. Estimates, not measurements.\n\n";
  md << "Frames: " << frames.size() << ".\n\n## Per stage, mean per frame\n\n";
  md << "| stage | instructions | loads | stores | L1 I misses | L1 D misses | L2 misses | "
        "ms low | ms central | ms high | worst frame ms high |\n";
  md << "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  js << "{\n  \"title\": \"" << json_escape(title) << "\",\n  \"cpu_hz\": " << aibo::budget::kCpuHz
     << ",\n  \"frame_ms\": " << fmt(aibo::budget::kFrameMs) << ",\n  \"models\": [";
  for (std::size_t m = 0; m < aibo::budget::kModels.size(); ++m) {
    const auto& p = aibo::budget::kModels[m];
    js << (m ? ", " : "") << "{\"name\": \"" << p.name << "\", \"cpi\": " << p.cpi
       << ", \"l2_hit_cycles\": " << p.l2_hit_cycles << ", \"memory_cycles\": " << p.memory_cycles
       << ", \"bus_line_cycles\": " << fmt(p.bus_line_cycles, 2) << "}";
  }
  js << "],\n  \"pref_timely_insns\": " << kPrefTimelyInsns << ",\n  \"frames\": "
     << frames.size() << ",\n  \"stages\": [\n";
  std::ostringstream pref_md;  // the software-prefetch table, rows only for stages that have any
  bool any_pref = false;
  auto row = [&](const std::string& label, const std::vector<std::string>& list, bool last_json) {
    Counts total;
    double worst_high = 0;
    for (int f : frames) {
      const Counts c = frame_sum(f, list);
      total += c;
      worst_high = std::max(worst_high, aibo::budget::estimate(c).high_ms);
    }
    const Estimate e = aibo::budget::estimate(total);
    auto mean = [&](std::uint64_t v) { return static_cast<double>(v) / nf; };
    md << "| " << label << " | " << fmt(mean(total.insns), 0) << " | " << fmt(mean(total.loads), 0)
       << " | " << fmt(mean(total.stores), 0) << " | " << fmt(mean(total.l1i_misses), 0) << " | "
       << fmt(mean(total.l1d_misses), 0) << " | " << fmt(mean(total.l2_misses), 0) << " | "
       << fmt(e.low_ms / nf) << " | " << fmt(e.central_ms / nf) << " | " << fmt(e.high_ms / nf)
       << " | " << fmt(worst_high) << " |\n";
    js << "    {\"stage\": \"" << json_escape(label) << "\", \"instructions\": "
       << fmt(mean(total.insns), 1) << ", \"loads\": " << fmt(mean(total.loads), 1)
       << ", \"stores\": " << fmt(mean(total.stores), 1) << ", \"l1i_misses\": "
       << fmt(mean(total.l1i_misses), 1) << ", \"l1d_misses\": " << fmt(mean(total.l1d_misses), 1)
       << ", \"l2_misses\": " << fmt(mean(total.l2_misses), 1) << ", \"l2_writebacks\": "
       << fmt(mean(total.l2_writebacks), 1) << ", \"prefs\": " << fmt(mean(total.prefs), 1)
       << ", \"pref_uncredited\": " << fmt(mean(total.pref_uncredited), 1)
       << ", \"pref_fills\": " << fmt(mean(total.pref_fills), 1) << ", \"pref_late\": "
       << fmt(mean(total.pref_late), 1) << ", \"pref_stalled\": "
       << fmt(mean(total.pref_stalled), 1)
       << ", \"ms_low\": " << fmt(e.low_ms / nf, 4)
       << ", \"ms_central\": " << fmt(e.central_ms / nf, 4) << ", \"ms_high\": "
       << fmt(e.high_ms / nf, 4) << ", \"worst_frame_ms_high\": " << fmt(worst_high, 4) << "}"
       << (last_json ? "\n" : ",\n");
    if (total.prefs + total.pref_uncredited + total.pref_fills + total.pref_late > 0) {
      any_pref = true;
      pref_md << "| " << label << " | " << fmt(mean(total.prefs), 0) << " | "
              << fmt(mean(total.pref_uncredited), 0) << " | " << fmt(mean(total.pref_fills), 0)
              << " | " << fmt(mean(total.pref_late), 0) << " | " << fmt(mean(total.pref_stalled), 0)
              << " |\n";
    }
  };
  for (const auto& s : stages) row(s, {s}, false);
  for (const auto& [label, list] : sums) row("**" + label + "**", list, false);
  row("**total**", {}, true);
  js << "  ],\n";
  md << "\n## Software prefetch, mean per frame\n\n";
  if (any_pref) {
    md << "`pref` instructions credited (prefetches issued) and not credited (no anchor load or "
          "store on the same base register in the block, or a hint the RM7000 ignores); lines "
          "prefetched from memory (charged at the bus transfer); of those, demanded fewer than "
       << kPrefTimelyInsns
       << " instructions after their pref (late: charged as demand misses, in the L2 misses "
          "above) and issued with both miss slots busy (stalled: a full memory latency). "
          "docs/budget.md, \"Software prefetch\".\n\n| stage | prefs | uncredited | fills | late "
          "| stalled |\n|---|---:|---:|---:|---:|---:|\n"
       << pref_md.str();
  } else {
    md << "No `pref` instruction executed in a budget stage.\n";
  }

  // Per frame.
  md << "\n## Per frame (all budget stages) against the " << fmt(aibo::budget::kFrameMs, 1)
     << " ms frame\n\n| frame | runs | regions | instructions | L2 misses | ms low | ms central | "
        "ms high | share of frame (high) |\n|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  js << "  \"per_frame\": [\n";
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const int f = frames[i];
    const Counts c = frame_sum(f, {});
    const Estimate e = aibo::budget::estimate(c);
    const FrameStats s = stats.count(f) ? stats[f] : FrameStats{};
    md << "| " << f << " | " << s.runs << " | " << s.regions << " | " << c.insns << " | "
       << c.l2_misses << " | " << fmt(e.low_ms) << " | " << fmt(e.central_ms) << " | "
       << fmt(e.high_ms) << " | " << fmt(100.0 * e.high_ms / aibo::budget::kFrameMs, 1)
       << " % |\n";
    js << "    {\"frame\": " << f << ", \"runs\": " << s.runs << ", \"regions\": " << s.regions
       << ", \"instructions\": " << c.insns << ", \"l2_misses\": " << c.l2_misses
       << ", \"ms_low\": " << fmt(e.low_ms, 4) << ", \"ms_central\": " << fmt(e.central_ms, 4)
       << ", \"ms_high\": " << fmt(e.high_ms, 4) << "}" << (i + 1 < frames.size() ? ",\n" : "\n");
  }
  js << "  ],\n";

  // Per function: where each stage's instructions and misses go.
  js << "  \"functions\": [";
  if (!funcs_path.empty() && !map_path.empty()) {
    bool okf = false, okm = false;
    const std::string ft = read_text(funcs_path, &okf), mt = read_text(map_path, &okm);
    bool okp = false;
    std::vector<FuncRow> fr = okf && okm ? parse_funcs(ft, mt, &okp) : std::vector<FuncRow>{};
    if (!okp) {
      std::cerr << "report: cannot read the function counts " << funcs_path << "\n";
      return 2;
    }
    std::map<std::string, double> stage_central;
    for (const auto& r : fr) stage_central[r.stage] += aibo::budget::estimate(r.c).central_ms;
    std::vector<FuncRow> shown;
    for (const auto& r : fr) {
      if (!is_budget_stage(r.stage)) continue;
      // Everything above 1 % of its stage, so the table stays short.
      if (aibo::budget::estimate(r.c).central_ms < 0.01 * stage_central[r.stage]) continue;
      shown.push_back(r);
    }
    std::sort(shown.begin(), shown.end(), [](const FuncRow& a, const FuncRow& b) {
      if (a.stage != b.stage) return a.stage < b.stage;
      return a.c.insns > b.c.insns;
    });
    md << "\n## Per function (mean per frame; functions above 1 % of their stage)\n\n"
          "Helpers count under the stage they ran for (inherited, see docs/budget.md); code "
          "inlined into a function counts for it.\n\n| stage | function | instructions | loads | "
          "stores | L1 I misses | L1 D misses | L2 misses | ms central | ms high | share of "
          "stage |\n|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    for (std::size_t i = 0; i < shown.size(); ++i) {
      const auto& r = shown[i];
      const Estimate e = aibo::budget::estimate(r.c);
      auto mean = [&](std::uint64_t v) { return static_cast<double>(v) / nf; };
      const double share = stage_central[r.stage] > 0 ? 100.0 * e.central_ms / stage_central[r.stage] : 0;
      md << "| " << r.stage << " | `" << r.name << "` | " << fmt(mean(r.c.insns), 0) << " | "
         << fmt(mean(r.c.loads), 0) << " | " << fmt(mean(r.c.stores), 0) << " | "
         << fmt(mean(r.c.l1i_misses), 0) << " | " << fmt(mean(r.c.l1d_misses), 0) << " | "
         << fmt(mean(r.c.l2_misses), 0) << " | " << fmt(e.central_ms / nf) << " | "
         << fmt(e.high_ms / nf) << " | " << fmt(share, 1) << " % |\n";
      js << (i ? ",\n    " : "\n    ") << "{\"stage\": \"" << json_escape(r.stage)
         << "\", \"function\": \"" << json_escape(r.name) << "\", \"instructions\": "
         << fmt(mean(r.c.insns), 1) << ", \"loads\": " << fmt(mean(r.c.loads), 1)
         << ", \"stores\": " << fmt(mean(r.c.stores), 1) << ", \"l1i_misses\": "
         << fmt(mean(r.c.l1i_misses), 1) << ", \"l1d_misses\": " << fmt(mean(r.c.l1d_misses), 1)
         << ", \"l2_misses\": " << fmt(mean(r.c.l2_misses), 1) << ", \"ms_central\": "
         << fmt(e.central_ms / nf, 4) << ", \"ms_high\": " << fmt(e.high_ms / nf, 4) << "}";
    }
    if (!shown.empty()) js << "\n  ";
  }
  js << "],\n";

  // Gates.
  int failures = 0;
  std::ostringstream gate_md;
  js << "  \"gates\": [\n";
  for (std::size_t gi = 0; gi < gates.size(); ++gi) {
    const Gate& g = gates[gi];
    double worst = 0;
    bool present = !frames.empty() && static_cast<int>(frames.size()) >= min_frames;
    for (const auto& s : g.stages) {
      if (std::find(stages.begin(), stages.end(), s) == stages.end()) present = false;
    }
    for (int f : frames) {
      const Counts c = frame_sum(f, g.stages);
      if (c.insns == 0) present = false;  // a stage that did not run cannot pass a gate
      worst = std::max(worst, aibo::budget::estimate(c).high_ms);
    }
    const bool pass = present && worst <= g.limit_ms;
    if (!pass) ++failures;
    const std::string what = g.stages.empty() ? std::string("all stages") : [&] {
      std::string s;
      for (const auto& x : g.stages) s += (s.empty() ? "" : " + ") + x;
      return s;
    }();
    gate_md << "| " << g.name << " | " << what << " | " << fmt(g.limit_ms, 2) << " | "
            << (present ? fmt(worst) : std::string("missing")) << " | "
            << (pass ? "pass" : "**FAIL**") << " |\n";
    std::cout << "gate " << g.name << " (" << what << "): worst frame high " << fmt(worst)
              << " ms, limit " << fmt(g.limit_ms, 2) << " ms: "
              << (pass ? "pass" : (present ? "FAIL" : "FAIL (stage missing or not run)")) << "\n";
    js << "    {\"name\": \"" << json_escape(g.name) << "\", \"limit_ms\": " << g.limit_ms
       << ", \"worst_frame_ms_high\": " << fmt(worst, 4) << ", \"pass\": "
       << (pass ? "true" : "false") << "}" << (gi + 1 < gates.size() ? ",\n" : "\n");
  }
  js << "  ],\n";
  if (!gates.empty()) {
    md << "\n## Gates (per-frame high estimate, worst frame)\n\n| gate | stages | limit ms | "
          "worst frame ms | result |\n|---|---|---:|---:|---|\n"
       << gate_md.str();
  }

  // Calibration against a measured time.
  js << "  \"calibration\": ";
  if (!calibrate.empty()) {
    const auto parts = split(calibrate, ':');
    if (parts.size() != 3) return usage();
    const std::vector<std::string> list = parts[0] == "*" ? std::vector<std::string>{}
                                                          : split(parts[0], '+');
    const double measured = std::atof(parts[1].c_str());
    const double tol = std::atof(parts[2].c_str());
    Counts total;
    for (int f : frames) total += frame_sum(f, list);
    const Estimate e = aibo::budget::estimate(total);
    const double lo = e.low_ms / nf, ce = e.central_ms / nf, hi = e.high_ms / nf;
    const double dev = measured > 0 ? 100.0 * (ce - measured) / measured : 0;
    const bool pass = !frames.empty() && total.insns > 0 && lo <= measured && measured <= hi &&
                      dev >= -tol && dev <= tol;
    if (!pass) ++failures;
    md << "\n## Calibration\n\nStages " << parts[0] << ": measured on a real ERS-7 " << fmt(measured, 2)
       << " ms; model low " << fmt(lo) << ", central " << fmt(ce) << " (" << fmt(dev, 1)
       << " %), high " << fmt(hi) << " ms per frame. Tolerance +-" << fmt(tol, 0)
       << " % on the central estimate and measured inside low..high: "
       << (pass ? "pass" : "**FAIL**") << ".\n";
    std::cout << "calibration " << parts[0] << ": measured " << fmt(measured, 2) << " ms, model "
              << fmt(lo) << " / " << fmt(ce) << " / " << fmt(hi) << " ms (central " << fmt(dev, 1)
              << " %): " << (pass ? "pass" : "FAIL") << "\n";
    js << "{\"stages\": \"" << json_escape(parts[0]) << "\", \"measured_ms\": " << measured
       << ", \"ms_low\": " << fmt(lo, 4) << ", \"ms_central\": " << fmt(ce, 4)
       << ", \"ms_high\": " << fmt(hi, 4) << ", \"central_deviation_pct\": " << fmt(dev, 2)
       << ", \"pass\": " << (pass ? "true" : "false") << "},\n";
  } else {
    js << "null,\n";
  }

  // Static memory.
  md << "\n## Static memory (bytes)\n\n";
  js << "  \"static_memory\": [";
  if (sizes.empty()) {
    md << "No size report given.\n";
  } else {
    md << "| library | text | data | bss | total |\n|---|---:|---:|---:|---:|\n";
    for (std::size_t i = 0; i < sizes.size(); ++i) {
      const auto& r = sizes[i];
      md << "| " << r.name << " | " << r.text << " | " << r.data << " | " << r.bss << " | "
         << (r.text + r.data + r.bss) << " |\n";
      js << (i ? ", " : "") << "{\"library\": \"" << json_escape(r.name) << "\", \"text\": "
         << r.text << ", \"data\": " << r.data << ", \"bss\": " << r.bss << "}";
    }
  }
  js << "]\n}\n";
  if (!md_path.empty() && !write_text(md_path, md.str())) return 2;
  if (!json_path.empty() && !write_text(json_path, js.str())) return 2;
  return failures == 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) return usage();
  const std::string cmd = argv[1];
  const std::vector<std::string> args(argv + 2, argv + argc);
  if (cmd == "stagemap") return cmd_stagemap(args);
  if (cmd == "png2yuv") return cmd_png2yuv(args);
  if (cmd == "report") return cmd_report(args);
  return usage();
}
