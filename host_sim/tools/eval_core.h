// `aibo-sim eval` and `aibo-sim demo` share this: labelled frames of a scenario (standing at
// varied poses and head angles under small illumination changes, or walking with the simulator's
// gait model: motion blur and body bob), a colour cube trained from the ground-truth label images
// through firmware/vision's training, the firmware pipeline on a frame (whole, or stage by stage
// with host wall-clock times), and the conversion of ground truth and results into the scoring
// types of eval_metrics.h. Host tool: doubles, std::vector, std::chrono are fine here.
#ifndef AIBO_HOST_SIM_TOOLS_EVAL_CORE_H
#define AIBO_HOST_SIM_TOOLS_EVAL_CORE_H

#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "eval_metrics.h"
#include "firmware/vision/cube_training.h"
#include "firmware/vision/vision_frame.h"
#include "host_sim/renderer.h"
#include "host_sim/world.h"

namespace aibo::eval {

struct SimFrame {
  std::vector<std::uint8_t> openr;  // hal::openr::kFrameBytes
  sim::GroundTruth truth;
  bool walking = false;
  double lux = 0;
};

struct Scene {
  sim::World world;
  std::unique_ptr<sim::Renderer> renderer;
};
bool load_scene(const std::string& scenario, const std::string& scenario_dir, Scene* out,
                std::string* err);

// Illumination of a frame: uniform in [lux * (1 - spread), lux * (1 + spread)] at the world's
// reference point; lux 0 means the world file's own level.
struct LightRange {
  double lux = 0;
  double spread = 0.1;
};
std::vector<SimFrame> standing_frames(Scene& s, int n, std::uint64_t seed, LightRange light);
std::vector<SimFrame> walking_frames(Scene& s, int n, std::uint64_t seed, LightRange light);

struct TrainedCube {
  std::unique_ptr<vision::DefaultCube> cube;
  std::uint32_t labelled_cells = 0;
  std::size_t samples = 0;
};
// Samples: every pixel whose 3x3 neighbourhood has one ground-truth label (the optics blur mixes
// the colours at boundaries; a person labelling images marks region interiors too).
bool train_cube(const std::vector<SimFrame>& frames, vision::TrainSpace space, TrainedCube* out,
                std::string* err);

// Pipeline parameters for a world: the simulated robot's standing height and the world's object
// sizes (ball diameter, beacon colour bands, goal height) - the "known sizes" of objects.h.
vision::VisionParams params_for(const sim::World& w);
// The camera pose the firmware gets: joint angles and body tilt/roll of the frame (perfect
// proprioception: the ground truth's, no accelerometer noise).
vision::CameraPose pose_of(const sim::GroundTruth& t);

struct StageTimes {
  double segment_us = 0, regions_us = 0, pose_us = 0, objects_us = 0, lines_us = 0;
  double total() const { return segment_us + regions_us + pose_us + objects_us + lines_us; }
};
// process_frame() itself (times: none).
vision::FrameStatus run_pipeline(const SimFrame& f, const vision::DefaultCube& cube,
                                 const vision::VisionParams& p, vision::VisionWorkspace& ws,
                                 vision::FrameResult& out);
// The same stages one by one, each timed with std::chrono over `repeats` runs (mean per run).
vision::FrameStatus run_pipeline_timed(const SimFrame& f, const vision::DefaultCube& cube,
                                       const vision::VisionParams& p, vision::VisionWorkspace& ws,
                                       vision::FrameResult& out, int repeats, StageTimes* t);

std::vector<std::uint8_t> segmented_labels(const vision::VisionWorkspace& ws);

// Ground-truth object types of a world's objects (-1: not an object the pipeline knows).
int world_object_type(const sim::World& w, int object);
std::vector<TruthObject> truth_objects(const sim::World& w, const sim::GroundTruth& t);
std::vector<ReportedObject> reported_objects(const vision::FrameResult& r);
void truth_lines(const Scene& s, const sim::GroundTruth& t, std::vector<TruthLinePiece>* pieces,
                 std::vector<TruthJunction>* junctions);
void reported_lines(const vision::FrameResult& r, const sim::GroundTruth& t,
                    std::vector<ReportedLine>* lines, std::vector<ReportedJunction>* junctions);

// ---- the evaluation --------------------------------------------------------------------------

struct EvalConfig {
  std::string scenario = "lab";
  std::string scenario_dir;
  int train_frames = 25;
  int test_frames = 100;   // standing
  int walk_frames = 100;   // walking
  std::uint64_t seed = 1;
  vision::TrainSpace space = vision::TrainSpace::kLab;  // the cube objects and lines use
  double lux = 0;
  double train_spread = 0.1, test_spread = 0.2;
};

struct SegStats {
  PixelScore total;
  double mean = 0, std = 0;  // per-frame accuracy over frames
  std::uint32_t labelled_cells = 0;
  std::size_t samples = 0;
};

struct ObjectErrors {
  std::vector<double> distance_abs_mm, distance_rel, bearing_abs_deg;
};

enum MissCause { kMissSegmentation = 0, kMissRecognition = 1, kMissCauses = 2 };
enum LineMissCause {
  kLineBehindNearer = 0,  // a nearer white line lies below it on the scan columns
  kLineSteep = 1,         // more than 60 degrees from the image horizontal: few scan lines cross it
  kLineSegmentation = 2,  // less than 30 % of its pixels segmented white
  kLineOther = 3,         // edges there, no accepted fit
  kLineMissCauses = 4
};

struct FalsePositive {
  int frame = 0;
  int type = 0;
  Box box;
  std::string under;  // what the ground truth shows in the box
};

struct ConditionStats {
  int frames = 0;
  std::array<int, kObjectTypes> visible{}, detected{}, false_pos{}, duplicates{}, ignored{};
  std::array<std::array<int, kMissCauses>, kObjectTypes> miss_cause{};
  std::array<ObjectErrors, kObjectTypes> errors;
  int frames_with_false_pos = 0;
  std::vector<FalsePositive> false_positives;
  std::vector<std::string> object_miss_notes;  // one per missed visible object
  LineScore lines;  // summed
  std::array<int, kLineMissCauses> line_miss{};
  // Detectable pieces hidden behind a nearer line on at least half their columns (the paper's
  // scan stops at the first edge, so it cannot see them by design), and how many were detected.
  int lines_hidden = 0, lines_hidden_detected = 0;
  int line_frames_with_false_pos = 0;
  int line_false_pos_floor_edge = 0;  // field-line reports along the floor's edge
  std::vector<std::string> line_false_pos_notes;
  PixelScore pixels;
  std::vector<double> frame_accuracy;
};

struct EvalReport {
  EvalConfig cfg;
  std::string world;
  SegStats seg_lab, seg_ycbcr;          // standing test frames, each cube
  ConditionStats standing, walking;     // with cfg.space's cube
  double seconds = 0;
};

bool run_eval(const EvalConfig& cfg, EvalReport* out, std::string* err);
void print_report(const EvalReport& r, std::FILE* f);
std::string report_json(const EvalReport& r);

// Scores one frame into a condition (used by eval and demo).
void score_frame(const Scene& s, const SimFrame& f, const vision::VisionWorkspace& ws,
                 const vision::FrameResult& res, int frame_index, ConditionStats* c);

double mean_of(const std::vector<double>& v);
double std_of(const std::vector<double>& v);

}  // namespace aibo::eval

#endif
