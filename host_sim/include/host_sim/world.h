// The simulated world: floor, field lines, walls, colour-coded objects, lamps and the light script.
//
// Plain data, built from a world file (world_file.h) or in code. Units: millimetres, radians,
// lux, kelvin, milliseconds. World frame: x along the field's length, y to the left, z up, origin
// at the field centre. Reflectances are linear RGB in 0..1 (what a white-balanced camera would see
// under equal-energy light), labels are the paper's nine colour classes.
#ifndef AIBO_HOST_SIM_WORLD_H
#define AIBO_HOST_SIM_WORLD_H

#include <cstdint>
#include <string>
#include <vector>

namespace aibo::sim {

// The paper's colour classes (Section III): the label image of the ground truth uses these codes.
enum class Label : std::uint8_t {
  kUnknown = 0,  // black / unknown / not a colour-coded surface
  kPink = 1,
  kYellow = 2,
  kBlue = 3,     // beacon (light) blue and the blue goal
  kOrange = 4,   // the ball
  kRed = 5,      // red robot uniforms
  kDarkBlue = 6, // dark-blue robot uniforms
  kWhite = 7,    // lines, walls, beacon bases
  kGreen = 8,    // field carpet, the ground
};
inline constexpr int kLabelCount = 9;
const char* label_name(Label l);
bool label_from_name(const std::string& name, Label* out);

struct Rgb {
  double r = 0.0, g = 0.0, b = 0.0;
};

struct Material {
  std::string name;
  Rgb reflectance;          // diffuse, linear 0..1
  Label label = Label::kUnknown;
  double gloss = 0.0;       // specular reflectance 0..1 (highlights of lamps)
  int shininess = 16;       // Blinn-Phong exponent, 1..1024
};

// Floor pattern: uniform, or a patterned carpet of several shades (square tiles with a diamond
// motif whose shades are picked by a fixed integer hash of the tile index).
struct FloorPattern {
  bool enabled = false;
  double tile_mm = 200.0;
  std::vector<int> shade_materials;  // material indices, at least 2 when enabled
};

struct Floor {
  double length_mm = 6000.0;  // extent along x, centred on the origin
  double width_mm = 4000.0;   // extent along y
  int material = 0;           // inside the extent
  int outside_material = 0;   // beyond the extent
  FloorPattern pattern;
};

// Painted lines: straight segments and circles of one width and material.
struct LineSegment {
  double x0_mm, y0_mm, x1_mm, y1_mm;
};
struct LineCircle {
  double cx_mm, cy_mm, radius_mm;
};
struct FieldLines {
  double width_mm = 25.0;
  int material = 0;
  std::vector<LineSegment> segments;
  std::vector<LineCircle> circles;
};

enum class ObjectKind : std::uint8_t { kBeacon, kGoal, kBall, kRobot, kWall, kBox, kCylinder };
const char* object_kind_name(ObjectKind k);

// A vertical band of a cylinder or a box: from z0 to z1 (mm above the object's base) it shows
// the material. Beacons are cylinders with a base band and two colour bands.
struct Band {
  double z0_mm, z1_mm;
  int material;
};

enum class ShapeKind : std::uint8_t { kBox, kCylinder, kSphere };

// One solid the renderer intersects. A world object is one or more primitives sharing its id.
struct Primitive {
  ShapeKind shape = ShapeKind::kBox;
  double x_mm = 0, y_mm = 0, z_mm = 0;  // box/cylinder: centre of the base; sphere: centre
  double yaw_rad = 0;                    // box only
  double sx_mm = 0, sy_mm = 0, sz_mm = 0;  // box: full sizes; cylinder: sx = radius, sz = height
  double radius_mm = 0;                  // sphere and cylinder
  std::vector<Band> bands;               // box and cylinder: by height; sphere: bands[0] only
  int object = 0;                        // index into World::objects
};

struct Object {
  std::string name;
  ObjectKind kind = ObjectKind::kBox;
  double x_mm = 0, y_mm = 0, z_mm = 0;  // reference point (ground truth distance and bearing)
  double top_mm = 0;                     // highest point (for ground truth)
  int source_line = 0;                   // line in the world file (0 when built in code)
};

// A lamp: a point (length 0) or a tube along its yaw, emitting downwards (cosine lobe). `lux` is
// the illuminance it alone gives on the floor straight below it.
struct Lamp {
  std::string name;
  double x_mm = 0, y_mm = 0, z_mm = 2500;
  double length_mm = 0;
  double yaw_rad = 0;
  double lux = 500;
  double temperature_k = 4000;
};

// A scripted light change: from t_ms on, lamp `lamp` (-1: all lamps and the ambient) has its
// intensity scale move to `scale` - at once (step) or linearly over duration_ms (ramp).
struct LightEvent {
  double t_ms = 0;
  double duration_ms = 0;  // 0: a step
  int lamp = -1;
  double scale = 1.0;
};

struct Lighting {
  double ambient_lux = 100;
  double ambient_temperature_k = 4000;
  double reference_x_mm = 0, reference_y_mm = 0;  // where --lux is measured
  std::vector<Lamp> lamps;
  std::vector<LightEvent> script;  // sorted by t_ms
};

struct CameraSettings {
  double white_balance_k = 5000;   // 2856, 5000 or 6500 on the robot
  double shutter_s = 0.01;         // 1/50, 1/100 or 1/200 on the robot
  double gain_db = 0;              // -6, 0 or +6 on the robot
};

struct RobotStart {
  double x_mm = 0, y_mm = 0, yaw_rad = 0;
};

struct World {
  std::string name;
  std::vector<Material> materials;
  Floor floor;
  FieldLines lines;
  std::vector<Object> objects;
  std::vector<Primitive> primitives;
  Lighting lighting;
  CameraSettings camera;
  RobotStart robot;
  double robot_radius_mm = 150;  // footprint used for collisions
};

// Builders used by the world file reader and by code that makes worlds directly. They return the
// index of what they added; geometry is expanded into primitives here, so a world built in code
// and one read from a file are the same data.
int add_material(World* w, const std::string& name, Rgb reflectance, Label label,
                 double gloss = 0.0, int shininess = 16);
int find_material(const World& w, const std::string& name);  // -1 when absent
int add_beacon(World* w, const std::string& name, double x_mm, double y_mm, double radius_mm,
               const std::vector<Band>& bands_bottom_up);
int add_goal(World* w, const std::string& name, double x_mm, double y_mm, double yaw_rad,
             double width_mm, double height_mm, double depth_mm, int material);
int add_ball(World* w, const std::string& name, double x_mm, double y_mm, double radius_mm,
             int material);
int add_robot(World* w, const std::string& name, double x_mm, double y_mm, double yaw_rad,
              int material);
int add_wall(World* w, const std::string& name, double x0_mm, double y0_mm, double x1_mm,
             double y1_mm, double height_mm, double thickness_mm, int material);
int add_box(World* w, const std::string& name, double x_mm, double y_mm, double z_mm,
            double yaw_rad, double sx_mm, double sy_mm, double sz_mm, int material);
int add_cylinder(World* w, const std::string& name, double x_mm, double y_mm, double z_mm,
                 double radius_mm, double height_mm, int material);

}  // namespace aibo::sim

#endif
