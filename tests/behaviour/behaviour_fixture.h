// Shared inputs of the behaviour tests: a colour cube trained on vision_host's synthetic scene
// (once per process) and that scene as an OPEN-R frame behind a checked hal::FrameView.
#ifndef AIBO_TESTS_BEHAVIOUR_FIXTURE_H
#define AIBO_TESTS_BEHAVIOUR_FIXTURE_H

#include <gtest/gtest.h>

#include <memory>
#include <vector>

#include "firmware/vision/cube_training.h"
#include "hal/frame_view.h"
#include "vision_host/vision_host.h"

namespace aibo::behaviour::test_fixture {

inline const vision::DefaultCube& synthetic_cube() {
  static const std::unique_ptr<vision::DefaultCube> cube = [] {
    auto c = std::make_unique<vision::DefaultCube>();
    vision::host::SceneSpec spec;
    spec.seed = 100;
    std::vector<std::uint8_t> truth;
    const auto img = vision::host::synthetic_scene(spec, &truth);
    const auto samples = vision::host::samples_from_image(img, truth, 1);
    auto ws = std::make_unique<vision::TrainingWorkspace>();
    EXPECT_EQ(vision::train_grid(samples.data(), samples.size(), vision::TrainingParams{}, *ws),
              vision::TrainStatus::kOk);
    EXPECT_EQ(vision::derive_cube(*ws, *c), vision::TrainStatus::kOk);
    return c;
  }();
  return *cube;
}

// The synthetic scene's OPEN-R bytes; keep the vector alive while the view is used.
struct Frame {
  std::vector<std::uint8_t> bytes;
  hal::FrameView view;
};

inline Frame synthetic_frame(std::uint32_t seed) {
  vision::host::SceneSpec spec;
  spec.seed = seed;
  Frame f;
  f.bytes = vision::host::to_openr_frame(vision::host::synthetic_scene(spec, nullptr));
  EXPECT_EQ(hal::FrameView::make(f.bytes.data(), f.bytes.size(), hal::openr_high_layer_geometry(),
                                 &f.view),
            hal::Status::kOk);
  return f;
}

}  // namespace aibo::behaviour::test_fixture

#endif
