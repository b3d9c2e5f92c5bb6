#include "host_sim/firmware_cube.h"

#include <memory>
#include <vector>

#include "hal/openr_image_layout.h"
#include "host_sim/det_math.h"
#include "host_sim/lighting.h"
#include "host_sim/renderer.h"

namespace aibo::sim {
namespace {

namespace openr = aibo::hal::openr;

// Camera height of the standing robot with the head level: body 95 + neck joint 19.5 + neck 80 +
// camera 14.6 mm (camera.h); good enough to aim at an object.
constexpr double kCameraHeightMm = 209.0;

// The ground truth's label codes are the vision pipeline's (both follow the paper's list).
static_assert(static_cast<int>(Label::kPink) == static_cast<int>(vision::Label::kPink) &&
              static_cast<int>(Label::kOrange) == static_cast<int>(vision::Label::kOrange) &&
              static_cast<int>(Label::kDarkBlue) == static_cast<int>(vision::Label::kDarkBlue) &&
              static_cast<int>(Label::kGreen) == static_cast<int>(vision::Label::kGreen) &&
              kLabelCount == vision::kLabelCount,
              "host_sim and vision label codes differ");

struct View {
  BodyPose body;
  HeadAngles head;
};

double clampd(double v, double lo, double hi) { return v < lo ? lo : (v > hi ? hi : v); }

// The robot `distance_mm` from (x, y), on the side of the field centre, facing it, the head aimed
// at height z_mm (pan 0).
View view_of(const World& w, double x, double y, double z_mm, double distance_mm) {
  double dx = -x, dy = -y;
  double n = dm::sqrt(dx * dx + dy * dy);
  if (n < 1.0) {
    dx = -1.0;
    dy = 0.0;
    n = 1.0;
  }
  View v;
  const double hx = w.floor.length_mm * 0.5 - 200.0, hy = w.floor.width_mm * 0.5 - 200.0;
  v.body.x_mm = clampd(x + dx / n * distance_mm, -hx, hx);
  v.body.y_mm = clampd(y + dy / n * distance_mm, -hy, hy);
  const double ex = x - v.body.x_mm, ey = y - v.body.y_mm;
  v.body.yaw_rad = dm::atan2(ey, ex);
  const double elevation = dm::atan2(z_mm - kCameraHeightMm, dm::sqrt(ex * ex + ey * ey));
  // Tilt looks down, nod looks up; the clamp applies the joint limits and the coupling.
  v.head.tilt_rad = elevation < 0.0 ? elevation : 0.0;
  v.head.nod_rad = elevation > 0.0 ? elevation : dm::deg_to_rad(5.0);
  v.head = clamp_head_angles(v.head);
  return v;
}

}  // namespace

vision::TrainStatus train_cube_for_world(const World& world, std::uint64_t seed, double lux,
                                         vision::DefaultCube* cube, CubeTrainingReport* report) {
  std::vector<View> views;
  View start;
  start.body.x_mm = world.robot.x_mm;
  start.body.y_mm = world.robot.y_mm;
  start.body.yaw_rad = world.robot.yaw_rad;
  start.head.nod_rad = dm::deg_to_rad(5.0);
  views.push_back(start);
  for (const Object& o : world.objects) {
    switch (o.kind) {
      case ObjectKind::kBeacon:
      case ObjectKind::kGoal:
        views.push_back(view_of(world, o.x_mm, o.y_mm, o.top_mm * 0.5, 900.0));
        break;
      case ObjectKind::kRobot:
        views.push_back(view_of(world, o.x_mm, o.y_mm, o.top_mm * 0.5, 700.0));
        break;
      case ObjectKind::kBall:
        views.push_back(view_of(world, o.x_mm, o.y_mm, o.z_mm, 700.0));
        views.push_back(view_of(world, o.x_mm, o.y_mm, o.z_mm, 350.0));
        break;
      default:
        break;
    }
  }

  Renderer renderer(world);
  std::vector<std::uint8_t> frame(static_cast<std::size_t>(openr::kFrameBytes));
  GroundTruth truth;
  std::vector<vision::LabelledSample> samples;
  samples.reserve(views.size() * static_cast<std::size_t>(openr::kWidth * (openr::kHeight - 1)));
  std::uint32_t n = 0;
  for (const View& v : views) {
    RenderInput in;
    in.body = v.body;
    in.head = v.head;
    in.camera = world.camera;
    in.light_scales = light_scales_at(world.lighting, 0.0);
    in.light_gain = lux > 0.0 ? renderer.light_gain_for_lux(lux) : 1.0;
    in.seed = seed + 7919u * n;
    in.frame_counter = n++;
    renderer.render(in, frame.data(), &truth);
    for (int y = 0; y < openr::kTagRow; ++y) {
      const std::uint8_t* row = frame.data() + static_cast<std::size_t>(y * openr::kRowStride);
      for (int x = 0; x < openr::kWidth; ++x) {
        vision::LabelledSample s;
        s.y = row[openr::kYOffset + x];
        s.cb = row[openr::kCbOffset + x];
        s.cr = row[openr::kCrOffset + x];
        s.label = vision::label_from_index(truth.labels[static_cast<std::size_t>(y * kImageWidth + x)]);
        samples.push_back(s);
      }
    }
  }

  auto ws = std::make_unique<vision::TrainingWorkspace>();
  vision::TrainingParams params;
  vision::TrainStatus st = vision::train_grid(samples.data(), samples.size(), params, *ws);
  if (st == vision::TrainStatus::kOk) st = vision::derive_cube(*ws, *cube);
  if (report != nullptr) {
    report->views = static_cast<int>(views.size());
    report->samples = samples.size();
    report->labelled_cells = ws->labelled_cells;
    report->status = st;
  }
  return st;
}

}  // namespace aibo::sim
