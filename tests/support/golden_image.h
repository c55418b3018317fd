// golden_image.h: the golden-image assertion for render and UI tests.
//
//   EXPECT_TRUE(qv::matches_golden(image, QUATVIEW_GOLDEN_DIR "/duck_front.png", renderer));
//
// The image is compared with compare_images (image/image_compare.h, default CompareTolerance). On a
// mismatch the message gives the metrics, their thresholds and both sizes, and `<name>_actual.png` and
// `<name>_diff.png` (name = the golden's file name without .png) are written to the output folder:
// $QUATVIEW_TEST_OUTPUT if set, else <build dir>/test-output. A missing golden fails with the command
// that creates it.
//
// With QUATVIEW_UPDATE_GOLDENS=1 in the environment the assertion instead writes `actual` as the golden
// (creating its folder) plus `<golden>.renderer.txt` holding renderer_string (e.g. GL_RENDERER and
// GL_VERSION), and succeeds. When a stored renderer string differs from this run's, a failure says so.
#pragma once

#include <string>

#include <gtest/gtest.h>

#include "image/image.h"

namespace qv {

::testing::AssertionResult matches_golden(const qv::Image& actual, const std::string& golden_path,
                                          const std::string& renderer_string = "");

// The folder failure artefacts go to (see above); created on first use by matches_golden.
std::string test_output_dir();

}  // namespace qv
