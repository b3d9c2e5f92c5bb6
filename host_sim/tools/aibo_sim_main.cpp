// aibo-sim: the host simulator's command line (see docs/simulator.md).
//   aibo-sim render ...         one frame of a scenario plus its ground truth
//   aibo-sim run ...            a closed-loop run: the firmware drives the robot (run_closed_loop.h)
//   aibo-sim world check FILE   check a world file, report the first problem
//   aibo-sim convert IN OUT     read a frame (PNG/JPEG/YUV-in-PNG/raw), write PNG or raw
//   aibo-sim contact-sheet ...  the three scenarios at three light levels
// Bad input (unknown options, poses off the floor, unreachable joint angles, unreadable files)
// exits non-zero with one line on stderr.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "hal/openr_image_layout.h"
#include "host_sim/det_math.h"
#include "host_sim/lighting.h"
#include "host_sim/renderer.h"
#include "host_sim/simulator.h"
#include "host_sim/world_file.h"
#include "eval_cli.h"
#include "image_io.h"
#include "run_closed_loop.h"

namespace {

using namespace aibo::sim;
namespace dm = aibo::sim::dm;

int fail(const std::string& why) {
  std::fprintf(stderr, "aibo-sim: %s\n", why.c_str());
  return 1;
}

std::string default_scenario_dir() {
  const char* env = std::getenv("AIBO_SIM_SCENARIO_DIR");
  return env != nullptr && *env != '\0' ? std::string(env) : std::string(AIBO_SIM_SCENARIO_DIR);
}

bool load_scenario(const std::string& scenario, const std::string& dir, World* w, std::string* err) {
  const std::string path = is_scenario_name(scenario) ? scenario_path(dir, scenario) : scenario;
  return load_world_file(path, w, err);
}

bool parse_triple(const std::string& s, double out[3], int n) {
  std::vector<double> v;
  std::string item;
  std::istringstream in(s);
  while (std::getline(in, item, ',')) {
    char* end = nullptr;
    const double d = std::strtod(item.c_str(), &end);
    if (item.empty() || end == nullptr || *end != '\0' || !(d > -1e9 && d < 1e9)) return false;
    v.push_back(d);
  }
  if (static_cast<int>(v.size()) != n) return false;
  for (int i = 0; i < n; ++i) out[i] = v[static_cast<std::size_t>(i)];
  return true;
}

struct FrameOptions {
  std::string scenario = "lab";
  std::string scenario_dir = default_scenario_dir();
  std::string pose;  // x,y,yaw_deg
  std::string head = "-10,0,0";
  double lux = 0;
  std::uint64_t seed = 1;
  double time_ms = 0;
  double shutter_s = 0, gain_db = -100, wb_k = 0;
};

bool make_render_input(const World& w, const FrameOptions& o, const Renderer& r, RenderInput* in,
                       std::string* err) {
  in->body.x_mm = w.robot.x_mm;
  in->body.y_mm = w.robot.y_mm;
  in->body.yaw_rad = w.robot.yaw_rad;
  if (!o.pose.empty()) {
    double p[3];
    if (!parse_triple(o.pose, p, 3)) {
      *err = "--pose wants x_mm,y_mm,yaw_deg, got '" + o.pose + "'";
      return false;
    }
    const double hx = w.floor.length_mm * 0.5, hy = w.floor.width_mm * 0.5;
    if (p[0] < -hx || p[0] > hx || p[1] < -hy || p[1] > hy) {
      std::ostringstream m;
      m << "pose (" << p[0] << ", " << p[1] << ") mm is off the floor of '" << w.name
        << "' (|x| <= " << hx << ", |y| <= " << hy << ")";
      *err = m.str();
      return false;
    }
    if (p[2] < -360.0 || p[2] > 360.0) {
      *err = "pose yaw must be within -360..360 deg";
      return false;
    }
    in->body.x_mm = p[0];
    in->body.y_mm = p[1];
    in->body.yaw_rad = dm::deg_to_rad(p[2]);
  }
  double h[3];
  if (!parse_triple(o.head, h, 3)) {
    *err = "--head wants tilt_deg,pan_deg,nod_deg, got '" + o.head + "'";
    return false;
  }
  in->head = HeadAngles{dm::deg_to_rad(h[0]), dm::deg_to_rad(h[1]), dm::deg_to_rad(h[2])};
  const std::string why = check_head_angles(in->head);
  if (!why.empty()) {
    *err = why;
    return false;
  }
  in->camera = w.camera;
  if (o.shutter_s != 0) in->camera.shutter_s = o.shutter_s;
  if (o.gain_db != -100) in->camera.gain_db = o.gain_db;
  if (o.wb_k != 0) in->camera.white_balance_k = o.wb_k;
  in->light_scales = light_scales_at(w.lighting, o.time_ms);
  in->light_gain = o.lux > 0 ? r.light_gain_for_lux(o.lux) : 1.0;
  in->seed = o.seed;
  in->time_us = static_cast<std::int64_t>(o.time_ms * 1000.0);
  return true;
}

void add_frame_options(CLI::App* c, FrameOptions* o) {
  c->add_option("--scenario", o->scenario, "lab, corridor-plain, corridor-carpet or a world file")
      ->capture_default_str();
  c->add_option("--scenario-dir", o->scenario_dir, "folder of the shipped scenarios")
      ->capture_default_str();
  c->add_option("--pose", o->pose, "robot pose x_mm,y_mm,yaw_deg (default: the world's start)");
  c->add_option("--head", o->head, "head joints tilt_deg,pan_deg,nod_deg")->capture_default_str();
  c->add_option("--lux", o->lux, "illuminance at the reference point (0: as in the world file)")
      ->check(CLI::Range(0.0, 100000.0));
  c->add_option("--seed", o->seed, "noise seed")->capture_default_str();
  c->add_option("--time-ms", o->time_ms, "time in the light script")->check(CLI::Range(0.0, 1e9));
  c->add_option("--shutter", o->shutter_s, "exposure in s (ERS-7: 0.02, 0.01, 0.005)")
      ->check(CLI::Range(1e-4, 0.1));
  c->add_option("--gain-db", o->gain_db, "analogue gain (ERS-7: -6, 0, 6)")->check(CLI::Range(-12.0, 24.0));
  c->add_option("--wb", o->wb_k, "white balance in K (ERS-7: 2856, 5000, 6500)")
      ->check(CLI::Range(1500.0, 12000.0));
}

bool write_frame_files(const std::string& prefix, const World& w, const std::vector<std::uint8_t>& openr,
                       const GroundTruth& t, std::string* err) {
  io::YcbcrImage img;
  io::openr_to_image(openr.data(), &img);
  std::vector<std::uint8_t> rgb;
  io::ycbcr_to_rgb(img, &rgb);
  if (!io::write_png_rgb(prefix + ".png", img.width, img.height, rgb, err)) return false;
  io::labels_to_rgb(t.labels, &rgb);
  if (!io::write_png_rgb(prefix + "_labels.png", kImageWidth, kImageHeight, rgb, err)) return false;
  if (!io::write_file(prefix + ".openr", openr.data(), openr.size(), err)) return false;
  if (!io::write_file(prefix + "_ids.raw", t.object_ids.data(), t.object_ids.size(), err)) return false;
  if (!io::write_file(prefix + "_labels.raw", t.labels.data(), t.labels.size(), err)) return false;
  const std::string js = truth_to_json(w, t);
  return io::write_file(prefix + "_truth.json", js.data(), js.size(), err);
}

int cmd_render(const FrameOptions& o, const std::string& out) {
  World w;
  std::string err;
  if (!load_scenario(o.scenario, o.scenario_dir, &w, &err)) return fail(err);
  Renderer r(w);
  RenderInput in;
  if (!make_render_input(w, o, r, &in, &err)) return fail(err);
  std::vector<std::uint8_t> openr(static_cast<std::size_t>(aibo::hal::openr::kFrameBytes));
  GroundTruth t;
  r.render(in, openr.data(), &t);
  if (!write_frame_files(out, w, openr, t, &err)) return fail(err);
  std::printf("%s: wrote %s.png, _labels.png, .openr, _ids.raw, _labels.raw, _truth.json (%zu objects, %zu line pieces, %zu intersections visible)\n",
              w.name.c_str(), out.c_str(),
              t.objects.size(), t.lines.size(), t.intersections.size());
  return 0;
}

int cmd_world_check(const std::string& file) {
  World w;
  std::string err;
  if (!load_world_file(file, &w, &err)) return fail(err);
  std::printf("%s: ok (world '%s': %zu materials, %zu objects, %zu lamps, %zu line segments, %zu circles)\n",
              file.c_str(), w.name.c_str(), w.materials.size(), w.objects.size(),
              w.lighting.lamps.size(), w.lines.segments.size(), w.lines.circles.size());
  return 0;
}

int cmd_convert(const std::string& in_path, const std::string& in_format, const std::string& out_path) {
  io::InputFormat f = io::InputFormat::kAuto;
  if (!io::parse_input_format(in_format, &f)) return fail("--in-format must be auto, rgb, yuvpng or raw");
  io::YcbcrImage img;
  std::string err;
  if (!io::read_frame(in_path, f, &img, &err)) return fail(err);
  const bool raw = out_path.size() > 6 && (out_path.substr(out_path.size() - 6) == ".openr" ||
                                           out_path.substr(out_path.size() - 4) == ".raw");
  if (raw) {
    std::vector<std::uint8_t> openr;
    if (!io::image_to_openr(img, &openr, &err)) return fail(in_path + ": " + err);
    if (!io::write_file(out_path, openr.data(), openr.size(), &err)) return fail(err);
  } else {
    std::vector<std::uint8_t> rgb;
    io::ycbcr_to_rgb(img, &rgb);
    if (!io::write_png_rgb(out_path, img.width, img.height, rgb, &err)) return fail(err);
  }
  long sum[3] = {0, 0, 0};
  for (std::size_t i = 0; i < img.y.size(); ++i) {
    sum[0] += img.y[i];
    sum[1] += img.cb[i];
    sum[2] += img.cr[i];
  }
  const double n = static_cast<double>(img.y.size());
  std::printf("%s -> %s: %dx%d, mean Y %.1f Cb %.1f Cr %.1f\n", in_path.c_str(), out_path.c_str(),
              img.width, img.height, static_cast<double>(sum[0]) / n, static_cast<double>(sum[1]) / n,
              static_cast<double>(sum[2]) / n);
  return 0;
}

struct SheetView {
  const char* scenario;
  const char* pose;
  const char* head;
};

int cmd_contact_sheet(const std::string& dir, const std::string& out) {
  const SheetView views[3] = {{"lab", "-700,-300,28", "-12,0,5"},
                              {"corridor-plain", "-3000,-300,3", "-8,0,0"},
                              {"corridor-carpet", "-2500,200,-4", "-12,0,0"}};
  const double lux[3] = {450, 1000, 1600};
  constexpr int kCols = 4, kRows = 3, kGap = 4;
  const int sw = kCols * kImageWidth + (kCols + 1) * kGap, sh = kRows * kImageHeight + (kRows + 1) * kGap;
  std::vector<std::uint8_t> sheet(static_cast<std::size_t>(sw * sh * 3), 40);
  std::vector<std::uint8_t> openr(static_cast<std::size_t>(aibo::hal::openr::kFrameBytes));
  for (int r = 0; r < kRows; ++r) {
    World w;
    std::string err;
    if (!load_scenario(views[r].scenario, dir, &w, &err)) return fail(err);
    Renderer ren(w);
    for (int c = 0; c < kCols; ++c) {
      FrameOptions o;
      o.pose = views[r].pose;
      o.head = views[r].head;
      o.lux = lux[c < 3 ? c : 1];
      RenderInput in;
      if (!make_render_input(w, o, ren, &in, &err)) return fail(err);
      GroundTruth t;
      ren.render(in, openr.data(), &t);
      std::vector<std::uint8_t> rgb;
      if (c < 3) {
        io::YcbcrImage img;
        io::openr_to_image(openr.data(), &img);
        io::ycbcr_to_rgb(img, &rgb);
      } else {
        io::labels_to_rgb(t.labels, &rgb);
      }
      const int x0 = kGap + c * (kImageWidth + kGap), y0 = kGap + r * (kImageHeight + kGap);
      for (int y = 0; y < kImageHeight; ++y) {
        for (int x = 0; x < kImageWidth; ++x) {
          for (int k = 0; k < 3; ++k) {
            sheet[static_cast<std::size_t>(((y0 + y) * sw + x0 + x) * 3 + k)] =
                rgb[static_cast<std::size_t>((y * kImageWidth + x) * 3 + k)];
          }
        }
      }
    }
  }
  std::string err;
  if (!io::write_png_rgb(out, sw, sh, sheet, &err)) return fail(err);
  std::printf("%s: rows lab, corridor-plain, corridor-carpet; columns 450, 1000, 1600 lux, labels at 1000 lux\n",
              out.c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"aibo-sim: host simulator of the Sony ERS-7 in its world"};
  app.require_subcommand(1);

  FrameOptions render_opt;
  std::string render_out = "frame";
  CLI::App* render = app.add_subcommand("render", "render one frame plus its ground truth");
  add_frame_options(render, &render_opt);
  render->add_option("--out", render_out, "output prefix (PREFIX.png, _labels.png, .openr, _ids.raw, _labels.raw, _truth.json)")
      ->capture_default_str();

  aibo::sim::tools::RunOptions run_opt;
  CLI::App* run = aibo::sim::tools::add_run_command(&app, &run_opt, default_scenario_dir());

  CLI::App* world = app.add_subcommand("world", "world files");
  world->require_subcommand(1);
  std::string check_file;
  CLI::App* check = world->add_subcommand("check", "check a world file; report the first problem");
  check->add_option("FILE", check_file, "world file (JSON)")->required();

  std::string conv_in, conv_out, conv_format = "auto";
  CLI::App* convert = app.add_subcommand("convert", "read a frame and write it as PNG or raw OPEN-R");
  convert->add_option("IN", conv_in, "input: .png/.jpg (RGB), YUV-in-PNG, .raw/.openr")->required();
  convert->add_option("OUT", conv_out, "output: .png (RGB) or .openr/.raw (OPEN-R layer)")->required();
  convert->add_option("--in-format", conv_format, "auto, rgb, yuvpng or raw")->capture_default_str();

  std::string sheet_out = "sim_contact_sheet.png", sheet_dir = default_scenario_dir();
  CLI::App* sheet = app.add_subcommand("contact-sheet", "the three scenarios at 450, 1000 and 1600 lux");
  sheet->add_option("--out", sheet_out, "PNG to write")->capture_default_str();
  sheet->add_option("--scenario-dir", sheet_dir, "folder of the shipped scenarios")->capture_default_str();

  const aibo::eval::EvalCommands eval_cmds = aibo::eval::add_eval_commands(app, default_scenario_dir());

  if (argc > 1 && argv[1][0] != '-') {
    const std::string first = argv[1];
    if (first != "render" && first != "run" && first != "world" && first != "convert" &&
        first != "contact-sheet" && first != "eval" && first != "demo") {
      return fail("unknown command '" + first + "' (render, run, world, convert, contact-sheet, eval, demo; try --help)");
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::string msg = e.what();
    for (char& c : msg) if (c == '\n') c = ' ';
    std::fprintf(stderr, "aibo-sim: %s (try --help)\n", msg.c_str());
    return 2;
  }
  if (render->parsed()) return cmd_render(render_opt, render_out);
  if (run->parsed()) return aibo::sim::tools::run_command(run_opt);
  if (check->parsed()) return cmd_world_check(check_file);
  if (convert->parsed()) return cmd_convert(conv_in, conv_format, conv_out);
  if (sheet->parsed()) return cmd_contact_sheet(sheet_dir, sheet_out);
  if (eval_cmds.parsed()) return eval_cmds.run();
  return fail("no command (try --help)");
}
