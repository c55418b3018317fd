// number_format: zero is "0" and never "-0", tiny matrix entries read as tiny, exponents stay whole, and
// every Orientation field's longest text fits its field (ImGui's CalcTextSize against the panel's field
// width, at content scale 1 and 2).
#include "ui/number_format.h"

#include <cmath>
#include <random>
#include <string>

#include <gtest/gtest.h>
#include <imgui.h>

#include "math/euler.h"
#include "ui/orientation_input.h"
#include "ui/orientation_panel.h"
#include "ui/view_layout.h"

namespace qv {
namespace {

TEST(NumberFormat, ZeroIsZeroAndNeverNegative) {
  for (NumberKind k : {NumberKind::unit, NumberKind::matrix_entry, NumberKind::matrix_cell, NumberKind::degrees,
                       NumberKind::radians, NumberKind::world, NumberKind::ratio, NumberKind::fraction}) {
    EXPECT_STREQ(format_number(0.0, k).c_str(), "0");
    EXPECT_STREQ(format_number(-0.0, k).c_str(), "0");
    EXPECT_STREQ(format_number(-9e-13, k).c_str(), "0");
    EXPECT_EQ(format_number(-1.90949e-07, k).str().rfind("-0", 0) == 0 &&
                  format_number(-1.90949e-07, k).str().find_first_of("123456789") == std::string::npos,
              false);
  }
  // Float noise that rounds to zero at the kind's precision loses its sign.
  EXPECT_STREQ(format_number(-1.90949e-07, NumberKind::unit).c_str(), "0.000000");
  EXPECT_STREQ(format_number(-4e-5, NumberKind::degrees_short).c_str(), "0.0");
}

TEST(NumberFormat, ATinyMatrixEntryReadsAsTinyNotAsOne) {
  EXPECT_STREQ(format_number(1.4195002e-08, NumberKind::matrix_entry).c_str(), "0.00000001");
  EXPECT_STREQ(format_number(-0.5, NumberKind::matrix_entry).c_str(), "-0.50000000");
  EXPECT_STREQ(format_number(1.0, NumberKind::unit).c_str(), "1.000000");
  // A table's cell: 3 decimals, the translation column's large values with an exponent.
  EXPECT_STREQ(format_number(1.4195002e-08, NumberKind::matrix_cell).c_str(), "0.000");
  EXPECT_STREQ(format_number(-0.70710678, NumberKind::matrix_cell).c_str(), "-0.707");
  EXPECT_STREQ(format_number(-123.4567, NumberKind::matrix_cell).c_str(), "-123.457");
  EXPECT_STREQ(format_number(999.9996, NumberKind::matrix_cell).c_str(), "1e+03");
  EXPECT_STREQ(format_number(-6.8e38, NumberKind::matrix_cell).c_str(), "-6.8e+38");
}

TEST(NumberFormat, ExponentsAreWhole) {
  EXPECT_STREQ(format_number(1.1e-4, NumberKind::ratio).c_str(), "1.10e-04");
  EXPECT_STREQ(format_number(123456.0, NumberKind::world).c_str(), "1.235e+05");
  EXPECT_STREQ(format_number(-0.00012346, NumberKind::world).c_str(), "-0.0001235");
}

TEST(NumberFormat, NoValueIsLongerThanItsKindsWidest) {
  std::mt19937 rng(7);
  const struct {
    NumberKind kind;
    double max;
  } ranges[] = {{NumberKind::unit, 1.0},      {NumberKind::matrix_entry, 1.0},
                {NumberKind::degrees, 720.0}, {NumberKind::degrees_short, 720.0},
                {NumberKind::radians, 12.5},  {NumberKind::world, 1e30},
                {NumberKind::ratio, 1.0},     {NumberKind::fraction, 1e4},
                {NumberKind::parameter, 1.0}, {NumberKind::matrix_cell, 6.8e38}};
  for (const auto& r : ranges) {
    const std::size_t widest = std::string(widest_number(r.kind)).size();
    for (int i = 0; i < 20000; ++i) {
      // Magnitudes spread over every order, both signs.
      double magnitude = r.max * std::pow(10.0, -std::uniform_real_distribution<double>(0.0, 14.0)(rng));
      double x = (i % 2 ? -1.0 : 1.0) * magnitude;
      EXPECT_LE(format_number(x, r.kind).str().size(), widest) << x;
    }
  }
}

// ImGui with its default font at the content scale, as the hosts set it up.
class FieldWidths : public ::testing::TestWithParam<float> {
 protected:
  void SetUp() override {
    ImGui::CreateContext();
    // No imgui.ini: ctest runs the two scales at once in one folder, and one would read the file while
    // the other writes it.
    ImGui::GetIO().IniFilename = nullptr;
    const float scale = GetParam();
    ImFontConfig font;
    font.SizePixels = 13.0f * scale;
    ImGui::GetIO().Fonts->AddFontDefault(&font);
    ImGui::GetStyle().ScaleAllSizes(scale);
    unsigned char* pixels = nullptr;
    int w = 0, h = 0;
    ImGui::GetIO().Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);
    ImGui::GetIO().DisplaySize = ImVec2(1280.0f * scale, 800.0f * scale);
    ImGui::NewFrame();
  }
  void TearDown() override {
    ImGui::EndFrame();
    ImGui::DestroyContext();
  }
};

std::string joined(NumberKind kind, int count, NumberKind last) {
  std::string out;
  for (int i = 0; i < count; ++i) out += std::string(i ? ", " : "") + widest_number(i == count - 1 ? last : kind);
  return out;
}

TEST_P(FieldWidths, EveryOrientationFieldsWorstCaseFitsItsField) {
  const float scale = GetParam();
  const float field = orientation_text_width(panel_width_for(1280.0f * scale, scale));
  // The worst cases by construction: every number at its kind's widest.
  const std::string worst[] = {
      joined(NumberKind::unit, 4, NumberKind::unit),                 // quaternion
      joined(NumberKind::unit, 4, NumberKind::degrees),              // axis and angle
      joined(NumberKind::radians, 3, NumberKind::radians),           // rotation vector
      joined(NumberKind::degrees, 3, NumberKind::degrees),           // Euler angles
      joined(NumberKind::matrix_entry, 3, NumberKind::matrix_entry)  // one matrix row
  };
  for (const std::string& text : worst) EXPECT_LE(ImGui::CalcTextSize(text.c_str()).x, field) << text;
  // And the fields of real orientations: random ones and the sign-heavy ones.
  std::mt19937 rng(11);
  std::normal_distribution<double> n;
  const EulerConvention& zyx = all_euler_conventions()[0];
  for (int i = 0; i < 2000; ++i) {
    glm::dquat q = glm::normalize(glm::dquat(n(rng), n(rng), n(rng), n(rng)));
    for (OrientationField f : {OrientationField::quaternion, OrientationField::axis_angle,
                               OrientationField::rotation_vector, OrientationField::euler}) {
      std::string text = format_orientation_field(f, q, zyx);
      EXPECT_LE(ImGui::CalcTextSize(text.c_str()).x, field) << text;
    }
    std::string matrix = format_orientation_field(OrientationField::matrix, q, zyx);
    // The panel shows the matrix a row per line.
    for (int row = 0; row < 3; ++row) {
      std::size_t start = 0;
      for (int k = 0; k < 3 * row; ++k) start = matrix.find(',', start) + 1;
      std::size_t end = start;
      for (int k = 0; k < 3; ++k) end = matrix.find(',', end + 1);
      std::string line = matrix.substr(start, end == std::string::npos ? std::string::npos : end - start);
      EXPECT_LE(ImGui::CalcTextSize(line.c_str()).x, field) << line;
    }
  }
}

// The matrix tables (the Arbitrary axis panel's 4x4 and 3x3, the Change of basis panel's 3x3) take the
// panel's whole width, whatever tree node they sit in. Measured in a window of the panel's width, with
// its scrollbar.
TEST_P(FieldWidths, EveryMatrixTablesWorstCellFitsItsColumn) {
  const float scale = GetParam();
  ImGui::SetNextWindowPos(ImVec2(0.0f, 0.0f));
  ImGui::SetNextWindowSize(ImVec2(panel_width_for(1280.0f * scale, scale), 600.0f * scale));
  ImGui::Begin("panel", nullptr, ImGuiWindowFlags_AlwaysVerticalScrollbar);
  const float widest = ImGui::CalcTextSize(widest_number(NumberKind::matrix_cell)).x;
  for (int columns : {4, 3}) {
    ASSERT_TRUE(ImGui::BeginTable(columns == 4 ? "m4" : "m3", columns,
                                  ImGuiTableFlags_Borders | ImGuiTableFlags_SizingStretchSame));
    ImGui::TableNextRow();
    for (int c = 0; c < columns; ++c) {
      ImGui::TableSetColumnIndex(c);
      EXPECT_LE(widest, ImGui::GetContentRegionAvail().x) << columns << " columns, column " << c;
    }
    ImGui::EndTable();
  }
  ImGui::End();
}

INSTANTIATE_TEST_SUITE_P(ContentScale, FieldWidths, ::testing::Values(1.0f, 2.0f));

TEST(NumberFormat, ATupleIsItsNumbersInParentheses) {
  const double q[4] = {1.0, -0.5, 1e-13, -1e-13};  // tiny values read 0, never -0
  EXPECT_EQ(format_tuple(q, 4, NumberKind::unit), "(1.000000, -0.500000, 0, 0)");
  EXPECT_EQ(format_tuple(q, 0, NumberKind::unit), "()");
}

}  // namespace
}  // namespace qv
