#include "host_sim/world_file.h"

#include <cstdio>
#include <functional>
#include <sstream>

#include "host_sim/det_math.h"
#include "host_sim/json.h"

namespace aibo::sim {
namespace {

using json::Type;
using json::Value;

// Plausibility bounds: far beyond any room the robot works in, tight enough to catch unit slips.
constexpr double kMaxCoordMm = 100000.0;
constexpr double kMaxSizeMm = 50000.0;
constexpr double kMinLux = 0.0;
constexpr double kMaxLux = 100000.0;
constexpr double kMinKelvin = 1500.0;
constexpr double kMaxKelvin = 12000.0;
// More lamps, materials or objects than this is a malformed file, not a scene.
constexpr std::size_t kMaxListItems = 4096;

class Reader {
 public:
  Reader(std::string file, std::string* error) : file_(std::move(file)), error_(error) {}

  bool fail(const Value& v, const std::string& path, const std::string& why) {
    if (error_ != nullptr) {
      std::ostringstream o;
      o << file_ << ":" << v.line << ": " << (path.empty() ? "(top level)" : path) << ": " << why;
      *error_ = o.str();
    }
    return false;
  }

  bool only_fields(const Value& v, const std::string& path,
                   std::initializer_list<const char*> allowed) {
    if (v.type != Type::kObject) return fail(v, path, "expected an object");
    for (const auto& f : v.fields) {
      bool ok = false;
      for (const char* a : allowed) ok = ok || f.first == a;
      if (!ok) return fail(f.second, join(path, f.first), "unknown field");
    }
    return true;
  }

  static std::string join(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
  }
  static std::string index(const std::string& path, std::size_t i) {
    return path + "[" + std::to_string(i) + "]";
  }

  const Value* require(const Value& obj, const std::string& path, const char* key) {
    const Value* v = obj.find(key);
    if (v == nullptr) fail(obj, join(path, key), "missing");
    return v;
  }

  bool number(const Value& v, const std::string& path, double lo, double hi, double* out) {
    if (v.type != Type::kNumber) return fail(v, path, "expected a number");
    if (!(v.number >= lo && v.number <= hi)) {
      std::ostringstream o;
      o << "out of range [" << lo << ", " << hi << "]: " << v.number;
      return fail(v, path, o.str());
    }
    *out = v.number;
    return true;
  }

  bool opt_number(const Value& obj, const std::string& path, const char* key, double lo, double hi,
                  double* out) {
    const Value* v = obj.find(key);
    if (v == nullptr) return true;
    return number(*v, join(path, key), lo, hi, out);
  }

  bool req_number(const Value& obj, const std::string& path, const char* key, double lo, double hi,
                  double* out) {
    const Value* v = require(obj, path, key);
    return v != nullptr && number(*v, join(path, key), lo, hi, out);
  }

  bool numbers(const Value& v, const std::string& path, std::size_t n, double lo, double hi,
               double* out) {
    if (v.type != Type::kArray || v.items.size() != n) {
      return fail(v, path, "expected an array of " + std::to_string(n) + " numbers");
    }
    for (std::size_t i = 0; i < n; ++i) {
      if (!number(v.items[i], index(path, i), lo, hi, &out[i])) return false;
    }
    return true;
  }

  bool req_numbers(const Value& obj, const std::string& path, const char* key, std::size_t n,
                   double lo, double hi, double* out) {
    const Value* v = require(obj, path, key);
    return v != nullptr && numbers(*v, join(path, key), n, lo, hi, out);
  }

  bool string(const Value& v, const std::string& path, std::string* out) {
    if (v.type != Type::kString) return fail(v, path, "expected a string");
    *out = v.string;
    return true;
  }

  bool req_string(const Value& obj, const std::string& path, const char* key, std::string* out) {
    const Value* v = require(obj, path, key);
    return v != nullptr && string(*v, join(path, key), out);
  }

  bool array(const Value& v, const std::string& path) {
    if (v.type != Type::kArray) return fail(v, path, "expected an array");
    if (v.items.size() > kMaxListItems) return fail(v, path, "too many entries");
    return true;
  }

  bool material_ref(const World& w, const Value& obj, const std::string& path, const char* key,
                    int* out) {
    std::string name;
    if (!req_string(obj, path, key, &name)) return false;
    *out = find_material(w, name);
    if (*out < 0) return fail(*obj.find(key), join(path, key), "no material named '" + name + "'");
    return true;
  }

 private:
  std::string file_;
  std::string* error_;
};

bool read_materials(Reader& r, const Value& root, World* w) {
  const Value* mats = r.require(root, "", "materials");
  if (mats == nullptr) return false;
  if (mats->type != Type::kObject) return r.fail(*mats, "materials", "expected an object");
  for (const auto& f : mats->fields) {
    const std::string path = "materials." + f.first;
    const Value& m = f.second;
    if (!r.only_fields(m, path, {"rgb", "label", "gloss", "shininess"})) return false;
    double rgb[3] = {0, 0, 0};
    if (!r.req_numbers(m, path, "rgb", 3, 0.0, 1.0, rgb)) return false;
    std::string label_text;
    if (!r.req_string(m, path, "label", &label_text)) return false;
    Label label = Label::kUnknown;
    if (!label_from_name(label_text, &label)) {
      return r.fail(*m.find("label"), path + ".label",
                    "unknown label '" + label_text +
                        "' (pink, yellow, blue, orange, red, dark_blue, white, green, unknown)");
    }
    double gloss = 0.0, shininess = 16.0;
    if (!r.opt_number(m, path, "gloss", 0.0, 1.0, &gloss)) return false;
    if (!r.opt_number(m, path, "shininess", 1.0, 1024.0, &shininess)) return false;
    if (find_material(*w, f.first) >= 0) return r.fail(m, path, "duplicate material");
    add_material(w, f.first, Rgb{rgb[0], rgb[1], rgb[2]}, label, gloss,
                 static_cast<int>(shininess));
  }
  if (w->materials.empty()) return r.fail(*mats, "materials", "at least one material is needed");
  return true;
}

bool read_floor(Reader& r, const Value& root, World* w) {
  const Value* f = r.require(root, "", "floor");
  if (f == nullptr) return false;
  if (!r.only_fields(*f, "floor", {"size_mm", "material", "outside_material", "pattern"})) {
    return false;
  }
  double size[2] = {0, 0};
  if (!r.req_numbers(*f, "floor", "size_mm", 2, 100.0, kMaxSizeMm, size)) return false;
  w->floor.length_mm = size[0];
  w->floor.width_mm = size[1];
  if (!r.material_ref(*w, *f, "floor", "material", &w->floor.material)) return false;
  w->floor.outside_material = w->floor.material;
  if (f->find("outside_material") != nullptr &&
      !r.material_ref(*w, *f, "floor", "outside_material", &w->floor.outside_material)) {
    return false;
  }
  if (const Value* p = f->find("pattern")) {
    if (!r.only_fields(*p, "floor.pattern", {"tile_mm", "shades"})) return false;
    if (!r.req_number(*p, "floor.pattern", "tile_mm", 20.0, 5000.0, &w->floor.pattern.tile_mm)) {
      return false;
    }
    const Value* shades = r.require(*p, "floor.pattern", "shades");
    if (shades == nullptr || !r.array(*shades, "floor.pattern.shades")) return false;
    if (shades->items.size() < 2 || shades->items.size() > 16) {
      return r.fail(*shades, "floor.pattern.shades", "expected 2 to 16 material names");
    }
    for (std::size_t i = 0; i < shades->items.size(); ++i) {
      std::string name;
      const std::string path = Reader::index("floor.pattern.shades", i);
      if (!r.string(shades->items[i], path, &name)) return false;
      const int m = find_material(*w, name);
      if (m < 0) return r.fail(shades->items[i], path, "no material named '" + name + "'");
      w->floor.pattern.shade_materials.push_back(m);
    }
    w->floor.pattern.enabled = true;
  }
  return true;
}

bool read_lines(Reader& r, const Value& root, World* w) {
  const Value* l = root.find("lines");
  if (l == nullptr) return true;
  if (!r.only_fields(*l, "lines", {"width_mm", "material", "segments", "circles"})) return false;
  if (!r.req_number(*l, "lines", "width_mm", 1.0, 1000.0, &w->lines.width_mm)) return false;
  if (!r.material_ref(*w, *l, "lines", "material", &w->lines.material)) return false;
  if (const Value* s = l->find("segments")) {
    if (!r.array(*s, "lines.segments")) return false;
    for (std::size_t i = 0; i < s->items.size(); ++i) {
      double v[4];
      if (!r.numbers(s->items[i], Reader::index("lines.segments", i), 4, -kMaxCoordMm,
                     kMaxCoordMm, v)) {
        return false;
      }
      if (v[0] == v[2] && v[1] == v[3]) {
        return r.fail(s->items[i], Reader::index("lines.segments", i), "segment has zero length");
      }
      w->lines.segments.push_back(LineSegment{v[0], v[1], v[2], v[3]});
    }
  }
  if (const Value* c = l->find("circles")) {
    if (!r.array(*c, "lines.circles")) return false;
    for (std::size_t i = 0; i < c->items.size(); ++i) {
      double v[3];
      const std::string path = Reader::index("lines.circles", i);
      if (!r.numbers(c->items[i], path, 3, -kMaxCoordMm, kMaxCoordMm, v)) return false;
      if (!(v[2] > w->lines.width_mm)) return r.fail(c->items[i], path, "radius must exceed the line width");
      w->lines.circles.push_back(LineCircle{v[0], v[1], v[2]});
    }
  }
  return true;
}

bool read_object(Reader& r, const Value& o, const std::string& path, World* w) {
  if (o.type != Type::kObject) return r.fail(o, path, "expected an object");
  std::string type, name;
  if (!r.req_string(o, path, "type", &type)) return false;
  if (!r.req_string(o, path, "name", &name)) return false;
  for (const Object& existing : w->objects) {
    if (existing.name == name) return r.fail(*o.find("name"), path + ".name", "duplicate name '" + name + "'");
  }
  const std::size_t before = w->objects.size();
  double pos[3] = {0, 0, 0};
  double yaw_deg = 0.0;
  if (type == "beacon") {
    if (!r.only_fields(o, path, {"type", "name", "pos_mm", "radius_mm", "bands"})) return false;
    double radius = 0;
    if (!r.req_numbers(o, path, "pos_mm", 2, -kMaxCoordMm, kMaxCoordMm, pos)) return false;
    if (!r.req_number(o, path, "radius_mm", 5.0, 5000.0, &radius)) return false;
    const Value* bands = r.require(o, path, "bands");
    if (bands == nullptr || !r.array(*bands, path + ".bands")) return false;
    if (bands->items.empty()) return r.fail(*bands, path + ".bands", "at least one band");
    std::vector<Band> list;
    double z = 0.0;
    for (std::size_t i = 0; i < bands->items.size(); ++i) {
      const std::string bp = Reader::index(path + ".bands", i);
      const Value& b = bands->items[i];
      if (!r.only_fields(b, bp, {"material", "height_mm"})) return false;
      double h = 0;
      int m = 0;
      if (!r.req_number(b, bp, "height_mm", 1.0, kMaxSizeMm, &h)) return false;
      if (!r.material_ref(*w, b, bp, "material", &m)) return false;
      list.push_back(Band{z, z + h, m});
      z += h;
    }
    add_beacon(w, name, pos[0], pos[1], radius, list);
  } else if (type == "goal") {
    if (!r.only_fields(o, path, {"type", "name", "pos_mm", "yaw_deg", "width_mm", "height_mm",
                                 "depth_mm", "material"})) {
      return false;
    }
    double width = 0, height = 0, depth = 0;
    int m = 0;
    if (!r.req_numbers(o, path, "pos_mm", 2, -kMaxCoordMm, kMaxCoordMm, pos)) return false;
    if (!r.opt_number(o, path, "yaw_deg", -360.0, 360.0, &yaw_deg)) return false;
    if (!r.req_number(o, path, "width_mm", 50.0, kMaxSizeMm, &width)) return false;
    if (!r.req_number(o, path, "height_mm", 20.0, kMaxSizeMm, &height)) return false;
    if (!r.req_number(o, path, "depth_mm", 20.0, kMaxSizeMm, &depth)) return false;
    if (!r.material_ref(*w, o, path, "material", &m)) return false;
    add_goal(w, name, pos[0], pos[1], dm::deg_to_rad(yaw_deg), width, height, depth, m);
  } else if (type == "ball") {
    if (!r.only_fields(o, path, {"type", "name", "pos_mm", "radius_mm", "material"})) return false;
    double radius = 0;
    int m = 0;
    if (!r.req_numbers(o, path, "pos_mm", 2, -kMaxCoordMm, kMaxCoordMm, pos)) return false;
    if (!r.req_number(o, path, "radius_mm", 5.0, 5000.0, &radius)) return false;
    if (!r.material_ref(*w, o, path, "material", &m)) return false;
    add_ball(w, name, pos[0], pos[1], radius, m);
  } else if (type == "robot") {
    if (!r.only_fields(o, path, {"type", "name", "pos_mm", "yaw_deg", "material"})) return false;
    int m = 0;
    if (!r.req_numbers(o, path, "pos_mm", 2, -kMaxCoordMm, kMaxCoordMm, pos)) return false;
    if (!r.opt_number(o, path, "yaw_deg", -360.0, 360.0, &yaw_deg)) return false;
    if (!r.material_ref(*w, o, path, "material", &m)) return false;
    add_robot(w, name, pos[0], pos[1], dm::deg_to_rad(yaw_deg), m);
  } else if (type == "wall") {
    if (!r.only_fields(o, path, {"type", "name", "from_mm", "to_mm", "height_mm", "thickness_mm",
                                 "material"})) {
      return false;
    }
    double a[2], b[2], height = 0, thick = 0;
    int m = 0;
    if (!r.req_numbers(o, path, "from_mm", 2, -kMaxCoordMm, kMaxCoordMm, a)) return false;
    if (!r.req_numbers(o, path, "to_mm", 2, -kMaxCoordMm, kMaxCoordMm, b)) return false;
    if (a[0] == b[0] && a[1] == b[1]) return r.fail(*o.find("to_mm"), path + ".to_mm", "wall has zero length");
    if (!r.req_number(o, path, "height_mm", 10.0, kMaxSizeMm, &height)) return false;
    if (!r.req_number(o, path, "thickness_mm", 1.0, kMaxSizeMm, &thick)) return false;
    if (!r.material_ref(*w, o, path, "material", &m)) return false;
    add_wall(w, name, a[0], a[1], b[0], b[1], height, thick, m);
  } else if (type == "box") {
    if (!r.only_fields(o, path, {"type", "name", "pos_mm", "yaw_deg", "size_mm", "material"})) {
      return false;
    }
    double size[3];
    int m = 0;
    if (!r.req_numbers(o, path, "pos_mm", 3, -kMaxCoordMm, kMaxCoordMm, pos)) return false;
    if (!r.opt_number(o, path, "yaw_deg", -360.0, 360.0, &yaw_deg)) return false;
    if (!r.req_numbers(o, path, "size_mm", 3, 1.0, kMaxSizeMm, size)) return false;
    if (!r.material_ref(*w, o, path, "material", &m)) return false;
    add_box(w, name, pos[0], pos[1], pos[2], dm::deg_to_rad(yaw_deg), size[0], size[1], size[2], m);
  } else if (type == "cylinder") {
    if (!r.only_fields(o, path, {"type", "name", "pos_mm", "radius_mm", "height_mm", "material"})) {
      return false;
    }
    double radius = 0, height = 0;
    int m = 0;
    if (!r.req_numbers(o, path, "pos_mm", 3, -kMaxCoordMm, kMaxCoordMm, pos)) return false;
    if (!r.req_number(o, path, "radius_mm", 1.0, kMaxSizeMm, &radius)) return false;
    if (!r.req_number(o, path, "height_mm", 1.0, kMaxSizeMm, &height)) return false;
    if (!r.material_ref(*w, o, path, "material", &m)) return false;
    add_cylinder(w, name, pos[0], pos[1], pos[2], radius, height, m);
  } else {
    return r.fail(*o.find("type"), path + ".type",
                  "unknown object type '" + type +
                      "' (beacon, goal, ball, robot, wall, box, cylinder)");
  }
  for (std::size_t i = before; i < w->objects.size(); ++i) w->objects[i].source_line = o.line;
  return true;
}

bool read_objects(Reader& r, const Value& root, World* w) {
  const Value* objs = root.find("objects");
  if (objs == nullptr) return true;
  if (!r.array(*objs, "objects")) return false;
  // Object ids are stored in a byte per pixel of the ground truth (0 none, 254 floor, 255 line).
  constexpr std::size_t kMaxObjects = 253;
  if (objs->items.size() > kMaxObjects) return r.fail(*objs, "objects", "more than 253 objects");
  for (std::size_t i = 0; i < objs->items.size(); ++i) {
    if (!read_object(r, objs->items[i], Reader::index("objects", i), w)) return false;
  }
  return true;
}

bool read_lighting(Reader& r, const Value& root, World* w) {
  const Value* l = r.require(root, "", "lighting");
  if (l == nullptr) return false;
  if (!r.only_fields(*l, "lighting", {"ambient_lux", "ambient_temperature_k", "reference_mm",
                                      "lamps", "script"})) {
    return false;
  }
  Lighting& li = w->lighting;
  if (!r.req_number(*l, "lighting", "ambient_lux", kMinLux, kMaxLux, &li.ambient_lux)) return false;
  if (!r.opt_number(*l, "lighting", "ambient_temperature_k", kMinKelvin, kMaxKelvin,
                    &li.ambient_temperature_k)) {
    return false;
  }
  if (const Value* ref = l->find("reference_mm")) {
    double v[2];
    if (!r.numbers(*ref, "lighting.reference_mm", 2, -kMaxCoordMm, kMaxCoordMm, v)) return false;
    li.reference_x_mm = v[0];
    li.reference_y_mm = v[1];
  }
  const Value* lamps = r.require(*l, "lighting", "lamps");
  if (lamps == nullptr || !r.array(*lamps, "lighting.lamps")) return false;
  // Lamp indices are bytes in the renderer's per-lamp light maps.
  constexpr std::size_t kMaxLamps = 64;
  if (lamps->items.size() > kMaxLamps) return r.fail(*lamps, "lighting.lamps", "more than 64 lamps");
  for (std::size_t i = 0; i < lamps->items.size(); ++i) {
    const std::string path = Reader::index("lighting.lamps", i);
    const Value& lv = lamps->items[i];
    if (!r.only_fields(lv, path, {"name", "pos_mm", "length_mm", "yaw_deg", "lux",
                                  "temperature_k"})) {
      return false;
    }
    Lamp lamp;
    double pos[3], yaw_deg = 0;
    if (!r.req_string(lv, path, "name", &lamp.name)) return false;
    if (!r.req_numbers(lv, path, "pos_mm", 3, -kMaxCoordMm, kMaxCoordMm, pos)) return false;
    if (!(pos[2] > 100.0)) return r.fail(*lv.find("pos_mm"), path + ".pos_mm[2]", "lamp must hang above 100 mm");
    if (!r.opt_number(lv, path, "length_mm", 0.0, 10000.0, &lamp.length_mm)) return false;
    if (!r.opt_number(lv, path, "yaw_deg", -360.0, 360.0, &yaw_deg)) return false;
    if (!r.req_number(lv, path, "lux", kMinLux, kMaxLux, &lamp.lux)) return false;
    if (!r.opt_number(lv, path, "temperature_k", kMinKelvin, kMaxKelvin, &lamp.temperature_k)) {
      return false;
    }
    lamp.x_mm = pos[0];
    lamp.y_mm = pos[1];
    lamp.z_mm = pos[2];
    lamp.yaw_rad = dm::deg_to_rad(yaw_deg);
    li.lamps.push_back(lamp);
  }
  if (const Value* script = l->find("script")) {
    if (!r.array(*script, "lighting.script")) return false;
    double last_t = -1.0;
    for (std::size_t i = 0; i < script->items.size(); ++i) {
      const std::string path = Reader::index("lighting.script", i);
      const Value& ev = script->items[i];
      if (!r.only_fields(ev, path, {"t_ms", "type", "lamp", "scale", "duration_ms"})) return false;
      LightEvent e;
      std::string type;
      if (!r.req_number(ev, path, "t_ms", 0.0, 1e9, &e.t_ms)) return false;
      if (e.t_ms < last_t) return r.fail(ev, path + ".t_ms", "events must be in time order");
      last_t = e.t_ms;
      if (!r.req_string(ev, path, "type", &type)) return false;
      if (type == "ramp") {
        if (!r.req_number(ev, path, "duration_ms", 1.0, 1e9, &e.duration_ms)) return false;
      } else if (type == "step") {
        if (ev.find("duration_ms") != nullptr) return r.fail(*ev.find("duration_ms"), path + ".duration_ms", "a step has no duration");
      } else {
        return r.fail(*ev.find("type"), path + ".type", "unknown event type '" + type + "' (step, ramp)");
      }
      if (!r.req_number(ev, path, "scale", 0.0, 100.0, &e.scale)) return false;
      std::string lamp = "all";
      if (ev.find("lamp") != nullptr && !r.req_string(ev, path, "lamp", &lamp)) return false;
      e.lamp = -1;
      if (lamp != "all") {
        for (std::size_t k = 0; k < li.lamps.size(); ++k) {
          if (li.lamps[k].name == lamp) e.lamp = static_cast<int>(k);
        }
        if (e.lamp < 0) return r.fail(*ev.find("lamp"), path + ".lamp", "no lamp named '" + lamp + "'");
      }
      li.script.push_back(e);
    }
  }
  return true;
}

bool read_camera_and_robot(Reader& r, const Value& root, World* w) {
  if (const Value* c = root.find("camera")) {
    if (!r.only_fields(*c, "camera", {"white_balance_k", "shutter_s", "gain_db"})) return false;
    if (!r.opt_number(*c, "camera", "white_balance_k", kMinKelvin, kMaxKelvin,
                      &w->camera.white_balance_k)) {
      return false;
    }
    if (!r.opt_number(*c, "camera", "shutter_s", 1e-4, 0.1, &w->camera.shutter_s)) return false;
    if (!r.opt_number(*c, "camera", "gain_db", -12.0, 24.0, &w->camera.gain_db)) return false;
  }
  if (const Value* rb = root.find("robot")) {
    if (!r.only_fields(*rb, "robot", {"start_mm", "start_yaw_deg", "radius_mm"})) return false;
    double p[2] = {0, 0}, yaw_deg = 0;
    if (rb->find("start_mm") != nullptr &&
        !r.req_numbers(*rb, "robot", "start_mm", 2, -kMaxCoordMm, kMaxCoordMm, p)) {
      return false;
    }
    if (!r.opt_number(*rb, "robot", "start_yaw_deg", -360.0, 360.0, &yaw_deg)) return false;
    if (!r.opt_number(*rb, "robot", "radius_mm", 50.0, 1000.0, &w->robot_radius_mm)) return false;
    w->robot.x_mm = p[0];
    w->robot.y_mm = p[1];
    w->robot.yaw_rad = dm::deg_to_rad(yaw_deg);
  }
  return true;
}

}  // namespace

bool load_world_text(const std::string& text, const std::string& file_name, World* out,
                     std::string* error) {
  json::Value root;
  json::Error jerr;
  if (!json::parse(text, &root, &jerr)) {
    if (error != nullptr) {
      *error = file_name + ":" + std::to_string(jerr.line) + ":" + std::to_string(jerr.column) +
               ": syntax: " + jerr.message;
    }
    return false;
  }
  Reader r(file_name, error);
  if (!r.only_fields(root, "", {"name", "description", "materials", "floor", "lines",
                                           "objects", "lighting", "camera", "robot"})) {
    return false;
  }
  World w;
  if (!r.req_string(root, "", "name", &w.name)) return false;
  if (const Value* d = root.find("description")) {
    std::string ignored;
    if (!r.string(*d, "description", &ignored)) return false;
  }
  if (!read_materials(r, root, &w) || !read_floor(r, root, &w) || !read_lines(r, root, &w) ||
      !read_objects(r, root, &w) || !read_lighting(r, root, &w) ||
      !read_camera_and_robot(r, root, &w)) {
    return false;
  }
  *out = std::move(w);
  return true;
}

bool load_world_file(const std::string& path, World* out, std::string* error) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) {
    if (error != nullptr) *error = path + ": cannot open the world file";
    return false;
  }
  std::string text;
  char buf[8192];
  std::size_t n = 0;
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) {
    text.append(buf, n);
    if (static_cast<long>(text.size()) > kMaxWorldFileBytes) {
      std::fclose(f);
      if (error != nullptr) *error = path + ": world file larger than 4 MiB";
      return false;
    }
  }
  const bool read_error = std::ferror(f) != 0;
  std::fclose(f);
  if (read_error) {
    if (error != nullptr) *error = path + ": cannot read the world file";
    return false;
  }
  return load_world_text(text, path, out, error);
}

bool is_scenario_name(const std::string& name) {
  return name == "lab" || name == "corridor-plain" || name == "corridor-carpet";
}

std::string scenario_path(const std::string& scenario_dir, const std::string& name) {
  return scenario_dir + "/" + name + ".json";
}

}  // namespace aibo::sim
