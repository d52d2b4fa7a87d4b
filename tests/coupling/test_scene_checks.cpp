// Bad bodies that only the scene builder can see (issue #3, bad input): a body outside the
// tank, two bodies overlapping or closer than dx/2, a motion table that exists but cannot be
// read as one. Each is refused with one CaseError whose what() starts FILE:LINE:COL: KEY.PATH.
#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "coupling/case_reader.h"
#include "coupling/scene.h"
#include "tests/coupling/case_test_support.h"

namespace isphbs {
namespace {

using namespace case_test;

// A 1 m x 0.4 m tank with walls to y = 0.6; bodies are appended from line 11 on.
const std::string kTank = R"(name: t
time: {end: 0.1}
fluid:
  dx: 0.02
  blocks:
    - box: {min: [0, 0], max: [1, 0.4]}
walls:
  - polyline: [[0, 0.6], [0, 0], [1, 0], [1, 0.6]]
coupling: {scheme: implicit}
bodies:
)";

/// The CaseError of building the scene of `yaml` (written as case.yaml in `dir`), or a
/// failure when the scene builds.
::testing::AssertionResult scene_refused(const TempDir& dir, const std::string& yaml,
                                         const std::string& key_path, int line,
                                         const std::string& text) {
  const fs::path file = dir.write("case.yaml", yaml);
  try {
    const LoadedCase loaded = load_case(file, {});
    build_scene(loaded);
  } catch (const CaseError& e) {
    const std::string what = e.what();
    const std::string where = file.string() + ":" + std::to_string(line) + ":";
    if (e.key_path != key_path || e.line != line || e.column <= 0 || what.rfind(where, 0) != 0 ||
        what.find(key_path + ": ") == std::string::npos || what.find(text) == std::string::npos)
      return ::testing::AssertionFailure() << "wrong error: " << what;
    return ::testing::AssertionSuccess() << what;
  }
  return ::testing::AssertionFailure() << "the scene was built";
}

TEST(SceneChecks, BodyOutsideTheTankIsRefusedAtItsPosition) {
  TempDir dir;
  EXPECT_TRUE(scene_refused(
      dir, kTank + "  - {name: box, shape: {box: {width: 0.2, height: 0.1}}, density: 500,\n"
                   "     position: [1.5, 0.3]}\n",
      "bodies.0.position", 12, "body 'box' lies outside the tank"));
}
TEST(SceneChecks, BodyCrossingAWallIsRefused) {
  TempDir dir;
  EXPECT_TRUE(scene_refused(
      dir, kTank + "  - {name: box, shape: {box: {width: 0.2, height: 0.1}}, density: 500,\n"
                   "     position: [0.05, 0.3]}\n",
      "bodies.0.position", 12, "within dx/2 of a wall"));
}
TEST(SceneChecks, AFixedBodyOnTheFloorIsRefusedWithTheWayToDrawIt) {
  // A submerged breakwater standing on the floor: its bottom wall particles would stand on
  // the floor's. The message says where, by how much, and that such a solid is a wall.
  TempDir dir;
  EXPECT_TRUE(scene_refused(
      dir, kTank + "  - {name: sill, shape: {box: {width: 0.1, height: 0.12}}, density: 1000,\n"
                   "     position: [0.5, 0.06], model: fixed}\n",
      "bodies.0.position", 12, "is 0 m from the nearest wall; a fixed body that rests on a wall is drawn into the walls' polyline"));
}
TEST(SceneChecks, BodiesWithinHalfASpacingOfEachOtherAreRefusedAndNarrowSlotsWarnedAbout) {
  // Two 0.2 m boxes side by side, dx = 0.02: touching, and 0.005 m (dx/4) apart, are
  // refused at the second body's position, as a body that close to a wall is (their wall
  // particles would stand on one another).
  const auto pair = [](double gap) {
    std::ostringstream s;
    s << kTank << "  - {name: a, shape: {box: {width: 0.2, height: 0.1}}, density: 500, position: [0.4, 0.4]}\n"
      << "  - {name: b, shape: {box: {width: 0.2, height: 0.1}}, density: 500,\n"
      << "     position: [" << 0.6 + gap << ", 0.4]}\n";
    return s.str();
  };
  TempDir dir;
  EXPECT_TRUE(scene_refused(dir, pair(0.0), "bodies.1.position", 13, "body 'b'"));
  EXPECT_TRUE(scene_refused(dir, pair(0.005), "bodies.1.position", 13,
                            "body 'b' comes within dx/2 of body 'a': 0.005 m apart at [0.5"));
  // Built, but a slot of water narrower than 4 dx is said to be poorly resolved (a 2.5 dx
  // slot broke a run down, docs/validation.md): 0.6 dx and 2.5 dx warned, 4.5 dx not.
  const auto slot_warnings = [&](double gap) {
    std::vector<std::string> found;
    for (const std::string& w : build_scene(load_case(dir.write("case.yaml", pair(gap)), {})).warnings)
      if (w.rfind("bodies.1.position: body 'b' and body 'a' are", 0) == 0) found.push_back(w);
    return found;
  };
  EXPECT_EQ(slot_warnings(0.012).size(), 1u);
  const std::vector<std::string> w = slot_warnings(0.05);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("0.05 m = 2.5 dx apart at [0.55, 0.35]"), std::string::npos) << w[0];
  EXPECT_NE(w[0].find("narrower than 4 dx"), std::string::npos) << w[0];
  EXPECT_TRUE(slot_warnings(0.09).empty());
}
TEST(SceneChecks, OverlappingBodiesAreRefusedNamingBoth) {
  TempDir dir;
  EXPECT_TRUE(scene_refused(
      dir, kTank + "  - {name: a, shape: {box: {width: 0.2, height: 0.1}}, density: 500, position: [0.5, 0.4]}\n"
                   "  - {name: b, shape: {circle: {radius: 0.05}}, density: 500,\n"
                   "     position: [0.6, 0.4]}\n",
      "bodies.1.position", 13, "body 'b' overlaps body 'a'"));
}
TEST(SceneChecks, BodyThinnerThanOneSpacingIsRefusedWithWallsBehindItsSurface) {
  // fluid.wall_layout: behind puts the wall particles dx/2 inside the outline (method.md
  // 15c): a plate 0.015 m thick at dx = 0.02 m has no inside to hold them.
  TempDir dir;
  std::string yaml = kTank + "  - {name: plate, shape: {box: {width: 0.3, height: 0.015}}, density: 500, position: [0.5, 0.45]}\n";
  yaml.replace(yaml.find("  dx: 0.02\n"), 11, "  dx: 0.02\n  wall_layout: behind\n");
  EXPECT_TRUE(scene_refused(dir, yaml, "bodies.0.shape", 12, "body 'plate': a segment of"));
}
TEST(SceneChecks, MotionTableWithTextWhereANumberBelongsIsRefusedNamingTableLine) {
  TempDir dir;
  dir.write("motion.csv", "time,x,y,angle\n0,0.5,0.4,0\n0.1,0.5,oops,0\n");
  const fs::path table = dir.path() / "motion.csv";
  const std::string yaml =
      kTank + "  - {name: box, shape: {box: {width: 0.2, height: 0.1}}, density: 500,\n"
              "     position: [0.5, 0.4], model: prescribed, motion: {table: motion.csv}}\n";
  EXPECT_TRUE(scene_refused(dir, yaml, "bodies.0.motion.table", 12, table.string() + ":3"));
  EXPECT_TRUE(scene_refused(dir, yaml, "bodies.0.motion.table", 12, "'oops' is not a finite number"));
}
TEST(SceneChecks, MotionTableWithoutTheBodysRowsIsRefused) {
  TempDir dir;
  dir.write("run1/bodies.csv", "time,body,x,y,angle,vx,vy,omega\n0,other,0.5,0.4,0,0,0,0\n"
                               "0.1,other,0.5,0.4,0,0,0,0\n");
  EXPECT_TRUE(scene_refused(
      dir, kTank + "  - {name: box, shape: {box: {width: 0.2, height: 0.1}}, density: 500,\n"
                   "     position: [0.5, 0.4], model: prescribed, motion: {table: run1/bodies.csv}}\n",
      "bodies.0.motion.table", 12, "box"));
}
TEST(SceneChecks, EmptyMotionTableIsRefused) {
  TempDir dir;
  dir.write("motion.csv", "");
  EXPECT_TRUE(scene_refused(
      dir, kTank + "  - {name: box, shape: {box: {width: 0.2, height: 0.1}}, density: 500,\n"
                   "     position: [0.5, 0.4], model: prescribed, motion: {table: motion.csv}}\n",
      "bodies.0.motion.table", 12, "motion.csv"));
}

// Water above every wall is held by none (a mutant of the fuzz run put a 500 m block into a
// 0.7 m tank: 7.5 M particles, most of them falling). It may be meant, a block dropped into
// the tank, so the scene says it rather than refusing it; the tank's own water is not
// warned about.
TEST(SceneChecks, WaterAboveEveryWallIsWarnedAboutAtItsBlock) {
  const auto warnings_with = [](const std::vector<std::string>& set) {
    return build_scene(load_case_from_string(kTank + "  []\n", "case.yaml", set)).warnings;
  };
  EXPECT_TRUE(warnings_with({}).empty());
  const std::vector<std::string> w = warnings_with({"fluid.blocks=[{box: {min: [0, 0], max: [1, 0.7]}}]"});
  ASSERT_EQ(w.size(), 1u);
  // Rows at y = 0.01 + 0.02 j: the five at 0.61 ... 0.69 lie above 0.6, 50 particles each
  // (x = 0.01 ... 0.99, dx/2 off the side walls, which keeps them).
  EXPECT_NE(w[0].find("fluid.blocks.0: 250 of its 1750 particles"), std::string::npos) << w[0];
  EXPECT_NE(w[0].find("above the walls' highest point (y = 0.6 m)"), std::string::npos) << w[0];
}

// docs/validation.md, "Moving bodies": on the seed's layout the fluid beside a moving body
// drifts off it within one to three periods. The scene says so once, naming the first body
// that moves; a fixed body, or the layout of method.md 15c, gives no warning.
TEST(SceneChecks, AMovingBodyWithWallParticlesOnTheSurfaceIsWarnedAbout) {
  const auto warnings_with = [](const std::string& model, const std::vector<std::string>& set) {
    const std::string bodies =
        "  - {name: pile, shape: {circle: {radius: 0.05}}, density: 500, position: [0.2, 0.3], model: fixed}\n"
        "  - {name: box, shape: {box: {width: 0.2, height: 0.1}}, density: 500, position: [0.6, 0.4], model: " +
        model + "}\n";
    return build_scene(load_case_from_string(kTank + bodies, "case.yaml", set)).warnings;
  };
  const std::vector<std::string> w = warnings_with("rigid", {});
  ASSERT_EQ(w.size(), 1u);
  EXPECT_EQ(w[0].rfind("fluid.wall_layout: body 'box' moves", 0), 0u) << w[0];
  EXPECT_NE(w[0].find("wall_layout: behind"), std::string::npos) << w[0];
  EXPECT_TRUE(warnings_with("rigid", {"fluid.wall_layout=behind"}).empty());
  EXPECT_TRUE(warnings_with("fixed", {}).empty());
}

// A spring line is not tension-only by default: started with its unstretched length longer
// than its chord, it is compressed and pushes the body. The scene says so, with the push.
TEST(SceneChecks, ASpringLineStartedCompressedIsWarnedAboutUnlessTensionOnly) {
  const auto mooring_warnings = [](const std::string& line) {
    const std::string yaml =
        kTank + "  - {name: box, shape: {box: {width: 0.2, height: 0.1}}, density: 500, position: [0.4, 0.4]}\n" +
        "moorings:\n  - {name: l, type: spring, body: box, fairlead: [0, -0.05], anchor: [0.1, 0.0], stiffness: 50, " +
        line + "}\n";
    std::vector<std::string> found;
    for (const std::string& w : build_scene(load_case_from_string(yaml, "case.yaml", {})).warnings)
      if (w.rfind("moorings.0", 0) == 0) found.push_back(w);
    return found;
  };
  // Fairlead at (0.4, 0.35), anchor at (0.1, 0): a chord of sqrt(0.09 + 0.1225) = 0.4610 m.
  const std::vector<std::string> w = mooring_warnings("length: 0.6");
  ASSERT_EQ(w.size(), 1u);
  EXPECT_EQ(w[0].rfind("moorings.0.tension_only: spring line 'l' starts compressed by 0.139 m", 0), 0u) << w[0];
  EXPECT_NE(w[0].find("pushes the body away with 6.951 N/m"), std::string::npos) << w[0];  // 50 x 0.13902
  EXPECT_TRUE(mooring_warnings("length: 0.6, tension_only: true").empty());
  EXPECT_TRUE(mooring_warnings("length: 0.45").empty());  // taut from the start
}

}  // namespace
}  // namespace isphbs
