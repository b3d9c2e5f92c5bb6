#include "host_sim/world.h"

#include "host_sim/det_math.h"

namespace aibo::sim {
namespace {

constexpr const char* kLabelNames[kLabelCount] = {"unknown", "pink",   "yellow",
                                                  "blue",    "orange", "red",
                                                  "dark_blue", "white", "green"};

int add_object(World* w, const std::string& name, ObjectKind kind, double x, double y, double z,
               double top) {
  Object o;
  o.name = name;
  o.kind = kind;
  o.x_mm = x;
  o.y_mm = y;
  o.z_mm = z;
  o.top_mm = top;
  w->objects.push_back(o);
  return static_cast<int>(w->objects.size()) - 1;
}

void add_box_primitive(World* w, int object, double x, double y, double z, double yaw, double sx,
                       double sy, double sz, int material) {
  Primitive p;
  p.shape = ShapeKind::kBox;
  p.x_mm = x;
  p.y_mm = y;
  p.z_mm = z;
  p.yaw_rad = yaw;
  p.sx_mm = sx;
  p.sy_mm = sy;
  p.sz_mm = sz;
  p.bands.push_back(Band{0.0, sz, material});
  p.object = object;
  w->primitives.push_back(p);
}

}  // namespace

const char* label_name(Label l) {
  const int i = static_cast<int>(l);
  return i >= 0 && i < kLabelCount ? kLabelNames[i] : "unknown";
}

bool label_from_name(const std::string& name, Label* out) {
  for (int i = 0; i < kLabelCount; ++i) {
    if (name == kLabelNames[i]) {
      *out = static_cast<Label>(i);
      return true;
    }
  }
  if (name == "black") {
    *out = Label::kUnknown;
    return true;
  }
  return false;
}

const char* object_kind_name(ObjectKind k) {
  switch (k) {
    case ObjectKind::kBeacon: return "beacon";
    case ObjectKind::kGoal: return "goal";
    case ObjectKind::kBall: return "ball";
    case ObjectKind::kRobot: return "robot";
    case ObjectKind::kWall: return "wall";
    case ObjectKind::kBox: return "box";
    case ObjectKind::kCylinder: return "cylinder";
  }
  return "box";
}

int add_material(World* w, const std::string& name, Rgb reflectance, Label label, double gloss,
                 int shininess) {
  Material m;
  m.name = name;
  m.reflectance = reflectance;
  m.label = label;
  m.gloss = gloss;
  m.shininess = shininess;
  w->materials.push_back(m);
  return static_cast<int>(w->materials.size()) - 1;
}

int find_material(const World& w, const std::string& name) {
  for (std::size_t i = 0; i < w.materials.size(); ++i) {
    if (w.materials[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

int add_beacon(World* w, const std::string& name, double x_mm, double y_mm, double radius_mm,
               const std::vector<Band>& bands_bottom_up) {
  const double top = bands_bottom_up.empty() ? 0.0 : bands_bottom_up.back().z1_mm;
  // Ground truth refers to the centre of the two colour bands (what a detector measures).
  double ref_z = top * 0.5;
  if (bands_bottom_up.size() >= 2) {
    ref_z = bands_bottom_up[bands_bottom_up.size() - 2].z0_mm * 0.5 + top * 0.5;
  }
  const int id = add_object(w, name, ObjectKind::kBeacon, x_mm, y_mm, ref_z, top);
  Primitive p;
  p.shape = ShapeKind::kCylinder;
  p.x_mm = x_mm;
  p.y_mm = y_mm;
  p.z_mm = 0.0;
  p.radius_mm = radius_mm;
  p.sx_mm = radius_mm;
  p.sz_mm = top;
  p.bands = bands_bottom_up;
  p.object = id;
  w->primitives.push_back(p);
  return id;
}

int add_goal(World* w, const std::string& name, double x_mm, double y_mm, double yaw_rad,
             double width_mm, double height_mm, double depth_mm, int material) {
  // Open towards +u (yaw points from the goal into the field): back wall, two sides, a roof.
  constexpr double kThick = 20.0;
  const int id = add_object(w, name, ObjectKind::kGoal, x_mm, y_mm, height_mm * 0.5, height_mm);
  double s = 0.0, c = 0.0;
  dm::sincos(yaw_rad, &s, &c);
  auto place = [&](double u, double v, double z, double su, double sv, double sz) {
    add_box_primitive(w, id, x_mm + c * u - s * v, y_mm + s * u + c * v, z, yaw_rad, su, sv, sz,
                      material);
  };
  place(-depth_mm - kThick * 0.5, 0.0, 0.0, kThick, width_mm + 2.0 * kThick, height_mm);
  place(-depth_mm * 0.5, width_mm * 0.5 + kThick * 0.5, 0.0, depth_mm, kThick, height_mm);
  place(-depth_mm * 0.5, -width_mm * 0.5 - kThick * 0.5, 0.0, depth_mm, kThick, height_mm);
  place(-depth_mm * 0.5, 0.0, height_mm, depth_mm + kThick, width_mm + 2.0 * kThick, kThick);
  return id;
}

int add_ball(World* w, const std::string& name, double x_mm, double y_mm, double radius_mm,
             int material) {
  const int id = add_object(w, name, ObjectKind::kBall, x_mm, y_mm, radius_mm, 2.0 * radius_mm);
  Primitive p;
  p.shape = ShapeKind::kSphere;
  p.x_mm = x_mm;
  p.y_mm = y_mm;
  p.z_mm = radius_mm;
  p.radius_mm = radius_mm;
  p.bands.push_back(Band{0.0, 2.0 * radius_mm, material});
  p.object = id;
  w->primitives.push_back(p);
  return id;
}

int add_robot(World* w, const std::string& name, double x_mm, double y_mm, double yaw_rad,
              int material) {
  // An ERS-7-sized stand-in: body, head and four legs, all in the team colour.
  const int id = add_object(w, name, ObjectKind::kRobot, x_mm, y_mm, 150.0, 280.0);
  double s = 0.0, c = 0.0;
  dm::sincos(yaw_rad, &s, &c);
  auto place = [&](double u, double v, double z, double su, double sv, double sz) {
    add_box_primitive(w, id, x_mm + c * u - s * v, y_mm + s * u + c * v, z, yaw_rad, su, sv, sz,
                      material);
  };
  place(0.0, 0.0, 100.0, 260.0, 150.0, 100.0);   // body
  place(150.0, 0.0, 190.0, 100.0, 90.0, 90.0);   // head
  const double lu[4] = {95.0, 95.0, -95.0, -95.0};
  const double lv[4] = {55.0, -55.0, 55.0, -55.0};
  for (int i = 0; i < 4; ++i) place(lu[i], lv[i], 0.0, 40.0, 35.0, 100.0);
  return id;
}

int add_wall(World* w, const std::string& name, double x0_mm, double y0_mm, double x1_mm,
             double y1_mm, double height_mm, double thickness_mm, int material) {
  const double dx = x1_mm - x0_mm;
  const double dy = y1_mm - y0_mm;
  const double cx = (x0_mm + x1_mm) * 0.5;
  const double cy = (y0_mm + y1_mm) * 0.5;
  const int id = add_object(w, name, ObjectKind::kWall, cx, cy, height_mm * 0.5, height_mm);
  add_box_primitive(w, id, cx, cy, 0.0, dm::atan2(dy, dx), dm::sqrt(dx * dx + dy * dy),
                    thickness_mm, height_mm, material);
  return id;
}

int add_box(World* w, const std::string& name, double x_mm, double y_mm, double z_mm,
            double yaw_rad, double sx_mm, double sy_mm, double sz_mm, int material) {
  const int id =
      add_object(w, name, ObjectKind::kBox, x_mm, y_mm, z_mm + sz_mm * 0.5, z_mm + sz_mm);
  add_box_primitive(w, id, x_mm, y_mm, z_mm, yaw_rad, sx_mm, sy_mm, sz_mm, material);
  return id;
}

int add_cylinder(World* w, const std::string& name, double x_mm, double y_mm, double z_mm,
                 double radius_mm, double height_mm, int material) {
  const int id = add_object(w, name, ObjectKind::kCylinder, x_mm, y_mm, z_mm + height_mm * 0.5,
                            z_mm + height_mm);
  Primitive p;
  p.shape = ShapeKind::kCylinder;
  p.x_mm = x_mm;
  p.y_mm = y_mm;
  p.z_mm = z_mm;
  p.radius_mm = radius_mm;
  p.sx_mm = radius_mm;
  p.sz_mm = height_mm;
  p.bands.push_back(Band{0.0, height_mm, material});
  p.object = id;
  w->primitives.push_back(p);
  return id;
}

}  // namespace aibo::sim
