// The lecture's operations as `quatview rotation` shows them (G. Zachmann, "Rotationen"): the quaternion
// algebra, the sandwich q (0, v) q*, the double cover in interpolation, undefined axes and rounded text.
// Expected values are worked by hand from the slides' formulas (noted beside each), not taken from output.
#include <algorithm>
#include <cmath>
#include <regex>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "rotation_run.h"

namespace qv {
namespace {

using test::expect_one_line_exit_two;
using test::has_no_nan;
using test::numbers;
using test::quat_at;
using test::run;
using test::run_json;

const double kPi = 3.141592653589793;
const double kDeg = kPi / 180;
const double kHalfRoot2 = 0.70710678118654752;

void expect_numbers(const JsonValue* v, const std::vector<double>& expected, double tolerance, const char* what) {
  std::vector<double> got = numbers(v);
  ASSERT_EQ(got.size(), expected.size()) << what;
  for (size_t n = 0; n < got.size(); ++n) EXPECT_NEAR(got[n], expected[n], tolerance) << what << "[" << n << "]";
}

// --- quat OP ---

TEST(RotationQuat, TheSlidesProductsOfUnits) {
  expect_numbers(run_json({"quat", "mul", "i", "j", "k"}).find("result"), {-1, 0, 0, 0}, 0, "ijk");
  expect_numbers(run_json({"quat", "mul", "i", "j"}).find("result"), {0, 0, 0, 1}, 0, "ij = k");
  expect_numbers(run_json({"quat", "mul", "j", "i"}).find("result"), {0, 0, 0, -1}, 0, "ji = -k");
  expect_numbers(run_json({"quat", "mul", "k", "k"}).find("result"), {-1, 0, 0, 0}, 0, "k^2");
  expect_numbers(run_json({"quat", "mul", "-i", "-j"}).find("result"), {0, 0, 0, 1}, 0, "(-i)(-j)");
  JsonValue ijk = run_json({"quat", "mul", "i", "j", "k"});
  ASSERT_TRUE(ijk.find("partial_products"));
  expect_numbers(&ijk.find("partial_products")->array[1], {0, 0, 0, 1}, 0, "the running product i j");
  test::CommandRun text = run({"quat", "mul", "i", "j", "k"});
  EXPECT_EQ(text.code, 0);
  EXPECT_NE(text.out.find("q1 q2        k\n"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("result       -1   "), std::string::npos) << text.out;
}

TEST(RotationQuat, ConjugateNormInverseSumScaleByHand) {
  // (1 + 2i + 3j + 4k)(5 + 6i + 7j + 8k) = -60 + 12i + 30j + 24k by the slide's formula.
  expect_numbers(run_json({"quat", "mul", "quat:1,2,3,4", "quat:5,6,7,8"}).find("result"), {-60, 12, 30, 24}, 0,
                 "product");
  expect_numbers(run_json({"quat", "conjugate", "quat:1,2,3,4"}).find("result"), {1, -2, -3, -4}, 0, "conjugate");
  JsonValue norm = run_json({"quat", "norm", "quat:1,2,3,4"});
  expect_numbers(norm.find("result"), {std::sqrt(30.0), 0, 0, 0}, 1e-15, "norm");
  EXPECT_TRUE(norm.find("is_scalar")->boolean);
  expect_numbers(run_json({"quat", "inverse", "quat:1,2,3,4"}).find("result"),
                 {1 / 30.0, -2 / 30.0, -3 / 30.0, -4 / 30.0}, 3e-17, "inverse = q* / |q|^2");
  expect_numbers(run_json({"quat", "sum", "quat:1,2,3,4", "k"}).find("result"), {1, 2, 3, 5}, 0, "sum");
  expect_numbers(run_json({"quat", "scale", "-0.5", "quat:1,2,3,4"}).find("result"), {-0.5, -1, -1.5, -2}, 0, "scale");
  EXPECT_NE(run({"quat", "mul", "quat:1,2,3,4", "quat:5,6,7,8"}).out.find("-60 + 12i + 30j + 24k"), std::string::npos);
}

TEST(RotationQuat, BadOperandsAreOneLineNamingTheArgument) {
  for (const std::vector<std::string>& args : std::vector<std::vector<std::string>>{
           {"quat", "inverse", "quat:0,0,0,0"},
           {"quat", "mul", "i", "quat:1,2"},
           {"quat", "mul", "i", "l"},
           {"quat", "mul", "quat:nan,0,0,0", "i"},
           {"quat", "mul", "quat:1e308,1e308,0,0", "quat:1e308,0,0,0"},
           {"quat", "norm", "quat:1e308,1e308,1e308,1e308"},
           {"quat", "scale", "x", "i"},
           {"quat", "conjugate", "i", "j"},
           {"quat", "sum", "i"},
           {"quat", "divide", "i", "j"},
           {"quat"},
           {"quat", "mul", "i", "--explain"},
       }) {
    expect_one_line_exit_two(args);
  }
  EXPECT_NE(run({"quat", "inverse", "quat:0,0,0,0"}).err.find("argument 1 is the zero quaternion"), std::string::npos);
  EXPECT_NE(run({"quat", "mul", "i", "quat:1,2"}).err.find("argument 2 \"quat:1,2\""), std::string::npos);
}

// --- apply --explain ---

TEST(RotationApplyExplain, TheSlidesSandwichForAQuarterTurn) {
  // 90 degrees about z, v = x: q = (s, 0, 0, s), s = 1/sqrt 2. By hand: q (0, x) = (0, s, s, 0), then
  // (0, s, s, 0)(s, 0, 0, -s) = (0, 0, 1, 0): v' = y with scalar part 0.
  JsonValue v = run_json({"apply", "axis:0,0,1:90", "1,0,0", "--explain"});
  const JsonValue* e = v.find("explain");
  ASSERT_TRUE(e);
  expect_numbers(e->find("pure"), {0, 1, 0, 0}, 0, "(0, v)");
  expect_numbers(e->find("q_pure"), {0, kHalfRoot2, kHalfRoot2, 0}, 3e-16, "q (0, v)");
  expect_numbers(e->find("q_pure_q_conj"), {0, 0, 1, 0}, 3e-16, "q (0, v) q*");
  EXPECT_NEAR(e->find("scalar_part")->number, 0.0, 3e-16);
  expect_numbers(e->find("split")->find("m"), {0, 0, 0}, 3e-16, "m: x has no part along z");
  expect_numbers(e->find("split")->find("sin_term"), {0, 1, 0}, 3e-16, "sin 90 z x x");
  expect_numbers(e->find("split")->find("sum"), {0, 1, 0}, 3e-16, "v'");
}

TEST(RotationApplyExplain, TheSplitNamesEachTerm) {
  // 60 degrees about z, v = (1, 0, 1): m = (0, 0, 1), r x v = (0, 1, 0), -r x (r x v) = (1, 0, 0);
  // v' = m + sin 60 (0, 1, 0) + cos 60 (1, 0, 0) = (0.5, sqrt(3)/2, 1).
  const JsonValue v = run_json({"apply", "axis:0,0,1:60", "1,0,1", "--explain"});
  const JsonValue* split = v.find("explain")->find("split");
  expect_numbers(split->find("m"), {0, 0, 1}, 3e-16, "m");
  expect_numbers(split->find("r_cross_v"), {0, 1, 0}, 3e-16, "r x v");
  expect_numbers(split->find("across"), {1, 0, 0}, 3e-16, "-r x (r x v)");
  expect_numbers(split->find("sin_term"), {0, std::sqrt(3.0) / 2, 0}, 1e-15, "sin term");
  expect_numbers(split->find("cos_term"), {0.5, 0, 0}, 1e-15, "cos term");
  expect_numbers(split->find("sum"), {0.5, std::sqrt(3.0) / 2, 1}, 1e-15, "v'");
}

TEST(RotationApplyExplain, MinusQTurnsTheSameAndTheIdentityHasNoAxis) {
  // -k and k: (0,0,0,-1)(0,1,0,0)(0,0,0,1) = (0,-1,0,0) by hand, as for k.
  JsonValue minus_k = run_json({"apply", "quat:0,0,0,-1", "1,0,0", "--explain"});
  expect_numbers(minus_k.find("explain")->find("q_pure_q_conj"), {0, -1, 0, 0}, 3e-16, "-k x -k*");
  expect_numbers(minus_k.find("explain")->find("q"), {0, 0, 0, -1}, 0, "q as typed");
  JsonValue identity = run_json({"apply", "quat:-1,0,0,0", "1,2,3", "--explain"});
  const JsonValue* e = identity.find("explain");
  EXPECT_FALSE(e->find("axis_defined")->boolean);
  EXPECT_TRUE(e->find("axis")->is_null());
  EXPECT_TRUE(e->find("split")->find("m")->is_null());
  expect_numbers(e->find("split")->find("sum"), {1, 2, 3}, 0, "v' = v");
  EXPECT_NE(run({"apply", "quat:1,0,0,0", "1,2,3", "--explain"}).out.find("  m                  undefined"),
            std::string::npos);
}

// --- interpolate: the double cover ---

TEST(RotationInterpolate, SlerpSamplesStayOnOneSideAndEndAtMinusTo) {
  // -100 -> 100 about z: q1 . q2 = cos 100 < 0; the short way turns 160 degrees through 180, reached as
  // (0, 0, 0, -1), so z stays negative and the path ends at -TO = (-cos 50, 0, 0, -sin 50).
  JsonValue v = run_json({"interpolate", "axis:0,0,1:-100", "axis:0,0,1:100", "--method", "slerp", "--steps", "4"});
  const JsonValue* samples = v.find("samples");
  ASSERT_TRUE(samples && samples->array.size() == 5);
  for (const JsonValue& s : samples->array) EXPECT_LT(numbers(s.find("quat_wxyz"))[3], 0.0);
  expect_numbers(samples->array[2].find("quat_wxyz"), {0, 0, 0, -1}, 1e-15, "midpoint");
  expect_numbers(samples->array[4].find("quat_wxyz"), {-std::cos(50 * kDeg), 0, 0, -std::sin(50 * kDeg)}, 1e-15, "-TO");
  EXPECT_EQ(v.find("arc")->find("taken")->string, "shortest");
  EXPECT_TRUE(v.find("arc")->find("negated_to")->boolean);
  EXPECT_NEAR(v.find("arc")->find("turn_deg")->number, 160, 1e-12);
}

TEST(RotationInterpolate, LongWayTakesTheLiteralArcAndSaysSo) {
  JsonValue v =
      run_json({"interpolate", "axis:0,0,1:-100", "axis:0,0,1:100", "--method", "slerp", "--steps", "4", "--long-way"});
  EXPECT_EQ(v.find("arc")->find("taken")->string, "long way");
  EXPECT_NEAR(v.find("arc")->find("turn_deg")->number, 200, 1e-12);
  // The other way round: through the identity, 50 degrees per step.
  expect_numbers(v.find("samples")->array[2].find("quat_wxyz"), {1, 0, 0, 0}, 1e-15, "midpoint");
  expect_numbers(v.find("samples")->array[4].find("quat_wxyz"), {std::cos(50 * kDeg), 0, 0, std::sin(50 * kDeg)}, 1e-15,
                 "TO as typed");
  test::CommandRun text =
      run({"interpolate", "axis:0,0,1:-100", "axis:0,0,1:100", "--method", "slerp", "--steps", "4", "--long-way"});
  EXPECT_NE(text.out.find("arc          long way"), std::string::npos) << text.out;
  // With q1 . q2 > 0 the literal arc is the short one, and the output says shortest.
  JsonValue near = run_json({"interpolate", "axis:0,0,1:10", "axis:0,0,1:30", "--method", "slerp", "--long-way"});
  EXPECT_EQ(near.find("arc")->find("taken")->string, "shortest");
}

TEST(RotationInterpolate, ExplainShowsTheDotThetaAndTheWeights) {
  // Identity -> 160 about z, q2 = (cos 80, 0, 0, sin 80): q1 . q2 = cos 80, theta = 80 degrees = half of 160;
  // at t = 1/2 each weight is sin 40 / sin 80 (by hand).
  JsonValue v =
      run_json({"interpolate", "quat:1,0,0,0", "axis:0,0,1:160", "--method", "slerp", "--steps", "2", "--explain"});
  const JsonValue* e = v.find("explain");
  ASSERT_TRUE(e);
  EXPECT_NEAR(e->find("dot")->number, std::cos(80 * kDeg), 1e-15);
  EXPECT_NEAR(e->find("theta_deg")->number, 80, 1e-12);
  EXPECT_NEAR(e->find("rotation_angle_deg")->number, 160, 1e-12);
  expect_numbers(e->find("samples")->array[1].find("slerp_weights"),
                 {std::sin(40 * kDeg) / std::sin(80 * kDeg), std::sin(40 * kDeg) / std::sin(80 * kDeg)}, 1e-15,
                 "weights at 1/2");
  // nlerp: |(q1 + q2) / 2| = cos(theta / 2) for unit q1, q2 theta apart; 90 degrees about x: theta = 45.
  JsonValue n =
      run_json({"interpolate", "quat:1,0,0,0", "axis:1,0,0:90", "--method", "nlerp", "--steps", "2", "--explain"});
  const JsonValue* lengths = n.find("explain")->find("samples");
  EXPECT_NEAR(lengths->array[0].find("lerp_length")->number, 1.0, 1e-15);
  EXPECT_NEAR(lengths->array[1].find("lerp_length")->number, std::cos(22.5 * kDeg), 1e-15);
  test::CommandRun text = run({"interpolate", "quat:1,0,0,0", "axis:0,0,1:160", "--method", "slerp", "--explain"});
  EXPECT_NE(text.out.find("half the 160-degree rotation between them"), std::string::npos) << text.out;
}

TEST(RotationInterpolate, MatrixAndEulerSamplesNeverJumpSign) {
  for (const char* method : {"matrix", "nlerp", "euler:ZYX"}) {
    JsonValue v = run_json({"interpolate", "ypr:170,0,0", "ypr:-170,0,0", "--method", method, "--steps", "8"});
    const JsonValue* samples = v.find("samples");
    ASSERT_TRUE(samples) << method;
    for (size_t n = 1; n < samples->array.size(); ++n) {
      std::vector<double> a = numbers(samples->array[n - 1].find("quat_wxyz")),
                          b = numbers(samples->array[n].find("quat_wxyz"));
      ASSERT_EQ(a.size(), 4u);
      ASSERT_EQ(b.size(), 4u);
      EXPECT_GT(a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3], 0.0) << method << " sample " << n;
    }
  }
}

TEST(RotationInterpolate, BadArcAndExtremeInputAreOneLine) {
  expect_one_line_exit_two({"interpolate", "quat:1,0,0,0", "quat:-1,0,0,0", "--method", "slerp", "--long-way"});
  expect_one_line_exit_two({"interpolate", "quat:1,0,0,0", "axis:1,0,0:9", "--method", "nlerp", "--long-way"});
  expect_one_line_exit_two({"interpolate", "quat:1,0,0,0", "axis:1,0,0:9", "--method", "rpy", "--explain"});
  expect_one_line_exit_two({"interpolate", "rpy:-1e308,0,0", "rpy:1e308,0,0", "--method", "rpy"});
  EXPECT_NE(run({"interpolate", "rpy:-1e308,0,0", "rpy:1e308,0,0", "--method", "rpy"}).err.find("FROM \"rpy:-1e308"),
            std::string::npos);
  // Huge but lerpable: no NaN anywhere, in text or JSON.
  for (const char* flag : {"--steps", "--json"}) {
    std::vector<std::string> args = {"interpolate", "rpy:-1e308,0,0", "rpy:0,0,0", "--method", "rpy", "--steps", "3"};
    if (std::string(flag) == "--json") args.push_back("--json");
    test::CommandRun r = run(args);
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(has_no_nan(r.out)) << r.out;
  }
}

// --- convert: the typed sign and undefined axes ---

TEST(RotationConvert, MinusQIsShownAsTypedBesideQ) {
  JsonValue v = run_json({"convert", "quat:-1,0,0,0"});
  expect_numbers(v.find("typed_quat_wxyz"), {-1, 0, 0, 0}, 0, "typed");
  expect_numbers(v.find("quat_wxyz"), {1, 0, 0, 0}, 0, "canonical");
  EXPECT_NE(v.find("typed_note")->string.find("same rotation"), std::string::npos);
  EXPECT_FALSE(run_json({"convert", "quat:1,0,0,0"}).find("typed_quat_wxyz"));
  EXPECT_FALSE(run_json({"convert", "axis:0,0,1:270"}).find("typed_quat_wxyz"));  // not typed as a quaternion
  EXPECT_NE(run({"convert", "quat:0,0,0,-1"}).out.find("typed        0  0  0  -1"), std::string::npos);
}

TEST(RotationConvert, AtHalfATurnTheSkewAxisIsUndefined) {
  // matrix:0,1,0,1,0,0,0,0,-1 is symmetric: R - R^T = 0, so only the adjugate gives the axis (1, 1, 0)/sqrt 2.
  JsonValue v = run_json({"convert", "matrix:0,1,0,1,0,0,0,0,-1", "--explain"});
  const JsonValue* e = v.find("explain");
  EXPECT_TRUE(e->find("skew_axis")->is_null());
  EXPECT_FALSE(e->find("skew_axis_defined")->boolean);
  EXPECT_TRUE(e->find("adjugate_axis_defined")->boolean);
  expect_numbers(e->find("axis"), {kHalfRoot2, kHalfRoot2, 0}, 2e-16, "axis");
  test::CommandRun text = run({"convert", "matrix:0,1,0,1,0,0,0,0,-1", "--explain"});
  EXPECT_NE(text.out.find("skew axis    undefined"), std::string::npos) << text.out;
  test::CommandRun identity = run({"convert", "matrix:1,0,0,0,1,0,0,0,1", "--explain"});
  EXPECT_NE(identity.out.find("\naxis         undefined"), std::string::npos) << identity.out;
  EXPECT_EQ(identity.out.find("1  0  0   (the"), std::string::npos) << identity.out;
}

// --- text rounding (one function for every printer) ---

TEST(RotationText, RoundsToWhatTheDataSupports) {
  // 90 about z then 90 about y is 120 degrees about (1, 1, 1)/sqrt 3 (the slide's example).
  test::CommandRun compose = run({"compose", "axis:0,0,1:90", "axis:0,1,0:90"});
  EXPECT_NE(compose.out.find("angle_deg    120\n"), std::string::npos) << compose.out;
  EXPECT_NE(compose.out.find("axis         0.57735026919  0.57735026919  0.57735026919\n"), std::string::npos);
  EXPECT_NEAR(run_json({"compose", "axis:0,0,1:90", "axis:0,1,0:90"}).find("angle_deg")->number, 120, 1e-12);
  // R^T x for 90 about z is (0, -1, 0): cos 90 = 6e-17 prints as 0.
  EXPECT_NE(run({"change-basis", "axis:0,0,1:90", "1,0,0"}).out.find("point_uvw    0  -1  0 "), std::string::npos);
  // Every number in every table: at most 12 significant digits, no -0, nothing below 1e-12 but 0.
  const std::regex number(R"((^|[\s,(=])(-?)(\d+(\.\d+)?(e[-+]\d+)?)(?=$|[\s,)]))");
  const std::vector<std::vector<std::string>> commands = {
      {"convert", "euler:ZXY:30,20,10"},
      {"convert", "matrix:0,1,0,1,0,0,0,0,-1", "--explain"},
      {"compose", "axis:0,0,1:90", "axis:0,1,0:90", "--explain"},
      {"apply", "axis:1,2,3:77", "1,-2,0.5", "--explain"},
      {"change-basis", "axis:0,0,1:90", "1,0,0"},
      {"interpolate", "quat:1,0,0,0", "axis:1,1,0:170", "--method", "slerp", "--explain"},
      {"interpolate", "quat:1,0,0,0", "axis:1,1,0:170", "--method", "matrix"},
      {"about-axis", "--axis", "0,0,1", "--angle", "90", "--point", "1,1,0"},
      {"quat", "inverse", "quat:0.1,0.2,0.3,0.4"},
  };
  for (const std::vector<std::string>& args : commands) {
    test::CommandRun r = run(args);
    ASSERT_EQ(r.code, 0) << args[0] << ": " << r.err;
    int seen = 0;
    for (std::sregex_iterator it(r.out.begin(), r.out.end(), number), end; it != end; ++it) {
      const std::string sign = (*it)[2], digits = (*it)[3];
      const double value = std::stod(digits);
      std::string mantissa = digits.substr(0, digits.find('e'));
      mantissa.erase(std::remove(mantissa.begin(), mantissa.end(), '.'), mantissa.end());
      mantissa.erase(0, std::min(mantissa.find_first_not_of('0'), mantissa.size()));
      EXPECT_LE(mantissa.size(), 12u) << args[0] << ": " << it->str();
      EXPECT_FALSE(value != 0 && value < 1e-12) << args[0] << ": " << it->str();
      EXPECT_FALSE(sign == "-" && value == 0) << args[0] << ": -0 in " << it->str();
      ++seen;
    }
    EXPECT_GT(seen, 8) << args[0] << ": the pattern found the numbers";
  }
}

// --- flops: the storage row ---

TEST(RotationFlops, TheStorageRowOfTheSlide) {
  // The slide: matrix 16 floats (perhaps 12), Euler angles 3, quaternion 4, axis + angle 3.
  const JsonValue flops = run_json({"flops"});
  const JsonValue* storage = flops.find("storage");
  ASSERT_TRUE(storage);
  auto floats = [&](const char* key) { return static_cast<int>(storage->find(key)->find("floats")->number); };
  EXPECT_EQ(floats("matrix_4x4"), 16);
  EXPECT_EQ(floats("matrix_3x4"), 12);
  EXPECT_EQ(floats("euler"), 3);
  EXPECT_EQ(floats("quaternion"), 4);
  EXPECT_EQ(floats("rotation_vector"), 3);
  EXPECT_EQ(floats("axis_angle"), 4);  // a unit axis and an angle; the slide's 3 is the rotation vector
  EXPECT_EQ(storage->find("axis_angle")->find("lecture")->number, 3);
  EXPECT_NE(run({"flops"}).out.find("the slide's 40 is given without a derivation"), std::string::npos);
}

}  // namespace
}  // namespace qv
