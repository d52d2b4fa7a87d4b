// Checks across keys of a case file: geometry, bodies and what refers to them, waves,
// reference data and files on disk, each refused at the offending key and line.
#include <gtest/gtest.h>

#include "coupling/case_reader.h"
#include "tests/coupling/case_test_support.h"

namespace isphbs {
namespace {

using namespace case_test;

// ---- PPE solver ----

TEST(CaseSolver, BoomeramgIsRefusedWhereThisBuildCannotProvideIt) {
  // hypre's BoomerAMG is optional (ISPHBS_WITH_HYPRE): a build without it names the missing
  // library at the key instead of failing when the run sets up its solver.
  const std::string amg = kMinimal + "  solver: {preconditioner: boomeramg}\n";
#ifdef ISPHBS_HAVE_HYPRE
  EXPECT_NO_THROW(load_case_from_string(amg, "case.yaml", {}));
#else
  EXPECT_TRUE(refused(amg, "fluid.solver.preconditioner", 7, "isphbs was built without hypre (libhypre-dev)"));
#endif
  EXPECT_TRUE(refused(kMinimal + "  solver: {method: cg, preconditioner: boomeramg}\n", "fluid.solver.preconditioner",
                      7, "not available with cg"));
}

TEST(CaseSolver, EveryPairTheRunCannotSolveIsRefusedAtThePreconditionerAndNoOther) {
  // The run solves with PressureSolver::effective of the pair as written; check_case asks
  // unavailable() of that same pair, so a case that loads is a case whose solver the run
  // can set up. Both keys are written on line 7.
  const auto pair = [](const std::string& method, const std::string& preconditioner) {
    return kMinimal + "  solver: {method: " + method + ", preconditioner: " + preconditioner + "}\n";
  };
  for (const char* p : {"ilu0", "jacobi", "ilu", "none"})
    EXPECT_NO_THROW(load_case_from_string(pair("bicgstab", p), "case.yaml", {})) << "bicgstab + " << p;
  for (const char* p : {"ilu0", "jacobi", "ilu", "none", "boomeramg"})  // a direct solver has none
    EXPECT_NO_THROW(load_case_from_string(pair("umfpack", p), "case.yaml", {})) << "umfpack + " << p;
  for (const char* p : {"ilu0", "jacobi", "none"})  // ilu0, the default, is remapped to jacobi
    EXPECT_NO_THROW(load_case_from_string(pair("cg", p), "case.yaml", {})) << "cg + " << p;
  EXPECT_EQ(load_case_from_string(pair("cg", "ilu0"), "case.yaml", {}).config.fluid.solver.preconditioner, "ilu0");
  EXPECT_TRUE(refused(pair("cg", "ilu"), "fluid.solver.preconditioner", 7,
                      "preconditioner 'ilu' is not available with cg (jacobi | none)"));
  // A method changed by --set is refused at the preconditioner the file wrote.
  EXPECT_TRUE(refused(pair("bicgstab", "ilu"), "fluid.solver.preconditioner", 7, "not available with cg",
                      {"fluid.solver.method=cg"}));
}

// ---- geometry ----

TEST(CaseGeometry, InvertedBoxIsRefused) {
  EXPECT_TRUE(
      refused("name: t\ntime: {end: 1}\nfluid:\n  dx: 0.01\n  blocks:\n    - box: {min: [1, 0], "
              "max: [0, 1]}\n",
              "fluid.blocks.0.box", 6, "min.x = 1 is not below max.x = 0"));
}
TEST(CaseGeometry, ClockwisePolygonIsRefusedAsClockwise) {
  EXPECT_TRUE(refused(kMinimal + "    - polygon: [[0, 0], [0, 1], [1, 0]]\n",
                      "fluid.blocks.1.polygon", 7, "list the vertices counter-clockwise"));
}
TEST(CaseGeometry, PolygonWithTwoVerticesIsRefused) {
  EXPECT_TRUE(refused(kMinimal + "    - polygon: [[0, 0], [1, 0]]\n", "fluid.blocks.1.polygon", 7,
                      "needs at least 3 points"));
}
TEST(CaseGeometry, SelfIntersectingPolygonIsRefused) {
  EXPECT_TRUE(refused(kMinimal + "    - polygon: [[0, 0], [1, 0], [0, 1], [1, 1]]\n",
                      "fluid.blocks.1.polygon", 7, "must not intersect itself"));
}
TEST(CaseGeometry, BlockWithBoxAndPolygonIsRefused) {
  EXPECT_TRUE(refused(kMinimal + "      polygon: [[0, 0], [1, 0], [0, 1]]\n",
                      "fluid.blocks.0.polygon", 7, "cannot be given together with 'box'"));
}
TEST(CaseGeometry, CosineAmplitudeAsLargeAsTheBoxIsRefused) {
  EXPECT_TRUE(refused(kMinimal + "      surface: {amplitude: 0.5, wavenumber: 6.28}\n",
                      "fluid.blocks.0.surface.amplitude", 7,
                      "must be smaller than the box height 0.5"));
}
TEST(CaseGeometry, WallWithZeroLengthSegmentIsRefused) {
  EXPECT_TRUE(refused(kMinimal + "walls:\n  - polyline: [[0, 1], [0, 0], [0, 0], [1, 0]]\n",
                      "walls.0.polyline", 8, "zero-length segment"));
}
TEST(CaseGeometry, WallWithOnePointIsRefused) {
  EXPECT_TRUE(refused(kMinimal + "walls:\n  - polyline: [[0, 1]]\n", "walls.0.polyline", 8,
                      "needs at least 2 points"));
}
TEST(CaseGeometry, WallVisitingAPointTwiceIsRefused) {
  EXPECT_TRUE(refused(kMinimal + "walls:\n  - polyline: [[0, 1], [0, 0], [1, 0], [0, 0]]\n",
                      "walls.0.polyline", 8, "point 3 repeats point 1"));
}
TEST(CaseGeometry, BodyBoxOfZeroWidthIsRefused) {
  EXPECT_TRUE(refused(kMinimal + "bodies:\n  - {name: b, shape: {box: {width: 0, height: 1}}, "
                                 "mass: 1, position: [0, 0]}\n",
                      "bodies.0.shape.box.width", 8, "must be > 0"));
}
TEST(CaseGeometry, CircleOfNegativeRadiusIsRefused) {
  EXPECT_TRUE(refused(
      kMinimal +
          "bodies:\n  - {name: b, shape: {circle: {radius: -1}}, mass: 1, position: [0, 0]}\n",
      "bodies.0.shape.circle.radius", 8, "must be > 0"));
}

TEST(CaseGeometry, SurfaceOnAPolygonBlockIsRefused) {
  EXPECT_TRUE(refused(kMinimal + "    - polygon: [[0, 0], [1, 0], [0, 1]]\n"
                                 "      surface: {amplitude: 0.1, wavenumber: 1}\n",
                      "fluid.blocks.1.surface", 8, "applies only together with 'box'"));
}
TEST(CaseGeometry, UniformPolygonBodyMustBeCentredOnItsCentroid) {
  EXPECT_TRUE(refused(
      kMinimal + "bodies:\n  - {name: b, shape: {polygon: [[0, 0], [1, 0], [1, 1], [0, 1]]},\n"
                 "     density: 500, position: [0, 0]}\n",
      "bodies.0.shape.polygon", 8, "centroid [0.5, 0.5]"));
}

// ---- bodies and what refers to them ----

TEST(CaseBodies, BodyWithNeitherDensityNorMassIsRefused) {
  EXPECT_TRUE(
      refused(kMinimal + "bodies:\n  - {name: b, shape: {circle: {radius: 1}}, position: [0, 0]}\n",
              "bodies.0", 8, "needs one of 'density' or 'mass'"));
}
TEST(CaseBodies, BodyWithDensityAndMassIsRefusedSayingWhichToKeep) {
  EXPECT_TRUE(refused(kBody + "    mass: 10\n", "bodies.0.mass", 12,
                      "keep density to derive mass and inertia from the shape, or mass"));
}
// A body entry of kBody's layout (entry at line 8) with its own mass or density lines
// (line 10).
std::string body_with(const std::string& lines) {
  return kMinimal + "bodies:\n  - name: box\n    shape: {box: {width: 0.2, height: 0.1}}\n" + lines +
         "    position: [0.5, 0.5]\n";
}
TEST(CaseBodies, ZeroDensityInTheFileIsRefusedAtItsLineAndColumn) {
  EXPECT_TRUE(refused(body_with("    density: 0\n"), "bodies.0.density", 10, "must be > 0, got 0"));
  try {
    load_case_from_string(body_with("    density: 0\n"), "case.yaml", {});
  } catch (const CaseError& e) {
    EXPECT_EQ(e.column, 5) << e.what();
    EXPECT_EQ(std::string(e.what()).rfind("case.yaml:10:5: bodies.0.density: ", 0), 0u) << e.what();
  }
}
TEST(CaseBodies, NegativeDensityIsRefused) {
  EXPECT_TRUE(refused(body_with("    density: -500\n"), "bodies.0.density", 10, "must be > 0, got -500"));
}
TEST(CaseBodies, NonPositiveMassIsRefused) {
  EXPECT_TRUE(refused(body_with("    mass: 0\n"), "bodies.0.mass", 10, "must be > 0, got 0"));
  EXPECT_TRUE(refused(body_with("    mass: -2.5\n"), "bodies.0.mass", 10, "must be > 0, got -2.5"));
}
TEST(CaseBodies, UnknownModelListsTheModelsWithSuggestion) {
  EXPECT_TRUE(refused(kBody + "    model: rigd\n", "bodies.0.model", 12,
                      "unknown value 'rigd'; allowed: rigid, prescribed, fixed (did you mean 'rigid'?)"));
}
TEST(CaseBodies, RepeatedDegreeOfFreedomIsRefused) {
  EXPECT_TRUE(refused(kBody + "    dofs: [y, y]\n", "bodies.0.dofs.1", 12, "'y' is listed twice"));
}
TEST(CaseBodies, NonPositiveInertiaIsRefused) {
  EXPECT_TRUE(refused(kBody + "    inertia: 0\n", "bodies.0.inertia", 12, "must be > 0"));
}
TEST(CaseBodies, DuplicateBodyNamesAreRefused) {
  EXPECT_TRUE(refused(
      kBody + "  - {name: box, shape: {circle: {radius: 0.1}}, mass: 1, position: [0, 0]}\n",
      "bodies.1.name", 12, "already used by bodies.0"));
}
TEST(CaseBodies, PrescribedBodyWithoutMotionIsRefused) {
  EXPECT_TRUE(refused(kBody + "    model: prescribed\n", "bodies.0.model", 12,
                      "a prescribed body needs a motion"));
}
TEST(CaseBodies, MotionOfARigidBodyIsRefused) {
  EXPECT_TRUE(refused(kBody + "    motion: {y: {amplitude: 0.1}}\n", "bodies.0.motion", 12,
                      "motion applies only to prescribed bodies"));
}
TEST(CaseBodies, MotionTableAndSinesTogetherAreRefused) {
  EXPECT_TRUE(
      refused(kBody + "    model: prescribed\n    motion: {y: {amplitude: 0.1}, table: m.csv}\n",
              "bodies.0.motion.table", 13, "keep either the table or the sines"));
}
TEST(CaseBodies, MissingMotionTableIsRefused) {
  TempDir dir;
  EXPECT_TRUE(refused(kBody + "    model: prescribed\n    motion: {table: " +
                          (dir.path() / "none.csv").string() + "}\n",
                      "bodies.0.motion.table", 13, "does not exist"));
}
TEST(CaseBodies, MotionTableIsFoundBesideTheCaseFile) {
  TempDir dir;
  dir.write("run1/bodies.csv", "time,body,x,y,angle\n");
  const fs::path file = dir.write(
      "case.yaml", kBody + "    model: prescribed\n    motion: {table: run1/bodies.csv}\n");
  EXPECT_EQ(load_case(file, {}).config.bodies[0].motion.table,
            (dir.path() / "run1/bodies.csv").string());
}
TEST(CaseBodies, DuplicateMooringNamesAreRefused) {
  const std::string line = "  - {name: m, body: box, fairlead: [0, 0], anchor: [1, 0]}\n";
  EXPECT_TRUE(refused(kBody + "moorings:\n" + line + line, "moorings.1.name", 14,
                      "already used by moorings.0"));
}
TEST(CaseBodies, MooringToAnUnknownBodyIsRefusedWithSuggestion) {
  EXPECT_TRUE(
      refused(kBody + "moorings:\n  - {name: m, body: bx, fairlead: [0, 0], anchor: [1, 0]}\n",
              "moorings.0.body", 13, "no body named 'bx' (did you mean 'box'?)"));
}
TEST(CaseBodies, CatenaryWithoutAxialStiffnessIsRefused) {
  EXPECT_TRUE(refused(
      kBody +
          "moorings:\n  - {name: m, type: catenary, body: box, fairlead: [0, 0], anchor: [1, 0],\n"
          "     length: 2, mass_per_length: 1}\n",
      "moorings.0.EA", 13, "a catenary line needs EA > 0"));
}
TEST(CaseBodies, LumpedLineOfZeroLengthIsRefused) {
  EXPECT_TRUE(refused(
      kBody +
          "moorings:\n  - {name: m, type: lumped, body: box, fairlead: [0, 0], anchor: [1, 0],\n"
          "     length: 0, EA: 1e5, mass_per_length: 1}\n",
      "moorings.0.length", 14, "a lumped line needs length > 0"));
}
TEST(CaseBodies, JointWithAnUnknownBodyIsRefused) {
  EXPECT_TRUE(refused(kBody + "joints:\n  - {bodies: [box, lid], point: [0, 0]}\n",
                      "joints.0.bodies.1", 13, "no body named 'lid'"));
}
TEST(CaseBodies, JointOfABodyToItselfIsRefused) {
  EXPECT_TRUE(refused(kBody + "joints:\n  - {bodies: [box, box], point: [0, 0]}\n",
                      "joints.0.bodies.1", 13, "two different bodies"));
}
TEST(CaseBodies, JointOfThreeBodiesIsRefused) {
  EXPECT_TRUE(refused(kBody + "joints:\n  - {bodies: [box, a, b], point: [0, 0]}\n",
                      "joints.0.bodies", 13, "needs exactly 2 entries, got 3"));
}
TEST(CaseBodies, SpringWithNeitherStiffnessNorDampingIsRefused) {
  EXPECT_TRUE(refused(kBody + "moorings:\n  - {name: m, body: box, fairlead: [0, 0], anchor: [1, 0], length: 1}\n",
                      "moorings.0.stiffness", 13, "a spring line needs stiffness > 0"));
}
TEST(CaseBodies, LockWithStiffnessIsRefused) {
  EXPECT_TRUE(refused(kBody + "  - {name: lid, shape: {circle: {radius: 0.1}}, density: 500, position: [0.8, 0.5]}\n"
                              "joints:\n  - {type: lock, bodies: [box, lid], point: [0.65, 0.5], stiffness: 3}\n",
                      "joints.0.stiffness", 14, "a lock is rigid"));
}
TEST(CaseBodies, JointBetweenTwoHeldBodiesIsRefused) {
  EXPECT_TRUE(refused(kBody + "    model: fixed\n"
                              "  - {name: lid, shape: {circle: {radius: 0.1}}, density: 500, position: [0.8, 0.5],\n"
                              "     model: fixed}\n"
                              "joints:\n  - {type: hinge, bodies: [box, lid], point: [0.65, 0.5]}\n",
                      "joints.0.bodies", 16, "a joint between them does nothing"));
}
TEST(CaseBodies, ProbeOnAnUnknownBodyIsRefused) {
  EXPECT_TRUE(refused(kBody + "probes:\n  - {name: p, body: lid, point: [0, 0]}\n", "probes.0.body",
                      13, "no body named 'lid'"));
}
TEST(CaseBodies, DuplicateGaugeNamesAreRefused) {
  EXPECT_TRUE(refused(kMinimal + "gauges: [{name: g, x: 1}, {name: g, x: 2}]\n", "gauges.1.name", 7,
                      "already used"));
}
TEST(CaseBodies, DuplicateProbeNamesAreRefused) {
  EXPECT_TRUE(
      refused(kMinimal + "probes:\n  - {name: p, point: [0, 0]}\n  - {name: p, point: [1, 0]}\n",
              "probes.1.name", 9, "already used by probes.0"));
}

// ---- waves and references ----

TEST(CaseWaves, RelaxationMakerNeedsItsZoneInOrder) {
  EXPECT_TRUE(refused(kMinimal + "waves:\n  maker: {type: relaxation, from: 2, to: 1, height: 0.1, "
                                 "period: 1, depth: 0.5}\n",
                      "waves.maker.to", 8, "needs from < to"));
}
TEST(CaseWaves, StokesTheoryOnAPistonIsRefused) {
  EXPECT_TRUE(refused(
      kMinimal +
          "waves:\n  maker: {type: piston, theory: stokes2, height: 0.1, period: 1, depth: 0.5}\n",
      "waves.maker.theory", 8, "stokes2 waves come from a relaxation maker"));
}
TEST(CaseWaves, BreakingWaveIsRefusedAtItsHeight) {
  // H/L = 0.3 / 1.56 = 0.19 in deep water, above Miche's 0.142.
  EXPECT_TRUE(refused(kMinimal + "waves:\n  maker: {type: piston, height: 0.3, period: 1, depth: 0.5}\n",
                      "waves.maker.height", 8, "the wave breaks: H/L = "));
}
TEST(CaseWaves, WaveBeyondStokesSecondOrderIsRefused) {
  // Shallow water: a2/a1 far above 1/4 long before the wave breaks.
  EXPECT_TRUE(refused(kMinimal + "waves:\n  maker: {type: relaxation, from: 0, to: 1, height: 0.05, period: 4, "
                                 "depth: 0.1}\n",
                      "waves.maker.height", 8, "outside Stokes second order"));
}
TEST(CaseWaves, SecondOrderPistonPastItsValidityIsRefused) {
  // d = 0.1 m, T = 4 s, H = 0.02 m: H/L = 0.005, far from breaking, but the Ursell number
  // H L^2/d^3 = 310 is far beyond Madsen's 8 pi^2/3 (and a2/a1 = 2.9 > 1/4).
  EXPECT_TRUE(refused(kMinimal + "waves:\n  maker: {type: piston, theory: second_order, height: 0.02, period: 4, "
                                 "depth: 0.1}\n",
                      "waves.maker.height", 8, "Madsen's correction needs HL²/d³ < 8π²/3"));
}
TEST(CaseWaves, FlapHingeAtOrAboveTheSurfaceIsRefused) {
  EXPECT_TRUE(refused(kMinimal + "waves:\n  maker: {type: flap, hinge_depth: 0.5, height: 0.05, period: 1, "
                                 "depth: 0.5}\n",
                      "waves.maker.hinge_depth", 8, "must lie below the still-water level"));
}
TEST(CaseWaves, SecondOrderFlapIsRefused) {
  EXPECT_TRUE(refused(kMinimal + "waves:\n  maker: {type: flap, theory: second_order, height: 0.05, period: 1, "
                                 "depth: 0.5}\n",
                      "waves.maker.theory", 8, "built for the piston only"));
}
TEST(CaseWaves, AbsorberOverlappingTheGenerationZoneIsRefused) {
  EXPECT_TRUE(refused(kMinimal + "waves:\n  maker: {type: relaxation, from: 0, to: 2, height: 0.05, period: 1, "
                                 "depth: 0.5}\n  absorber: {from: 1.5, to: 3}\n",
                      "waves.absorber.from", 9, "overlaps the generation zone"));
}
TEST(CaseWaves, AbsorberBehindThePaddleIsRefused) {
  EXPECT_TRUE(refused(kMinimal + "waves:\n  maker: {type: piston, x: 1, height: 0.05, period: 1, depth: 0.5}\n"
                                 "  absorber: {from: 0, to: 0.5}\n",
                      "waves.absorber.from", 9, "must lie ahead of the paddle"));
}
// The list form of waves.absorber: every zone is checked as the single map is, and errors
// name the list entry (lines 7 waves, 8 absorber, entries from line 9).
const std::string kTwoAbsorbers = kMinimal + "waves:\n  absorber:\n    - {from: 0, to: 0.2}\n";

TEST(CaseWaves, AbsorberListZoneWithFromNotBelowToIsRefusedAtItsEntry) {
  EXPECT_TRUE(refused(kTwoAbsorbers + "    - {from: 0.9, to: 0.7}\n", "waves.absorber.1.to", 10,
                      "the absorbing zone needs from < to, got from = 0.9, to = 0.7"));
  EXPECT_TRUE(refused(kMinimal + "waves:\n  absorber:\n    - {from: 0.5, to: 0.5}\n", "waves.absorber.0.to", 9,
                      "needs from < to"));
}
TEST(CaseWaves, AbsorberListZonesOverlappingEachOtherAreRefused) {
  EXPECT_TRUE(refused(kTwoAbsorbers + "    - {from: 0.1, to: 1}\n", "waves.absorber.1.from", 10,
                      "the absorbing zone [0.1, 1] overlaps waves.absorber.0 [0, 0.2]: absorbing zones must not overlap"));
  // Zones that only touch leave no particle in both.
  EXPECT_NO_THROW(load_case_from_string(kTwoAbsorbers + "    - {from: 0.2, to: 1}\n", "case.yaml", {}));
}
TEST(CaseWaves, AbsorberListZoneOverlappingTheGenerationZoneIsRefused) {
  EXPECT_TRUE(refused(kMinimal + "waves:\n  maker: {type: relaxation, from: 0.3, to: 0.6, height: 0.02, period: 1, "
                                 "depth: 0.5}\n  absorber:\n    - {from: 0.8, to: 1}\n    - {from: 0, to: 0.4}\n",
                      "waves.absorber.1.from", 11, "the absorbing zone [0, 0.4] overlaps the generation zone [0.3, 0.6]"));
}
TEST(CaseWaves, PaddleInsideAnAbsorberIsRefused) {
  EXPECT_TRUE(refused(kMinimal + "waves:\n  maker: {type: piston, x: 0.3, height: 0.02, period: 1, depth: 0.5}\n"
                                 "  absorber:\n    - {from: 0.8, to: 1}\n    - {from: 0.1, to: 0.5}\n",
                      "waves.absorber.1.from", 11,
                      "the paddle at x = 0.3 lies inside the absorbing zone [0.1, 0.5]; the absorbing zone must lie "
                      "ahead of the paddle (x > 0.3)"));
  // The single map says the same about a zone over the paddle.
  EXPECT_TRUE(refused(kMinimal + "waves:\n  maker: {type: piston, x: 0.3, height: 0.02, period: 1, depth: 0.5}\n"
                                 "  absorber: {from: 0.2, to: 1}\n",
                      "waves.absorber.from", 9, "the paddle at x = 0.3 lies inside the absorbing zone [0.2, 1]"));
}
TEST(CaseWaves, AbsorberEndIsLeftOrRight) {
  EXPECT_TRUE(refused(kTwoAbsorbers + "    - {from: 0.8, to: 1, end: top}\n", "waves.absorber.1.end", 10,
                      "unknown value 'top'; allowed: left, right"));
  EXPECT_TRUE(refused(kMinimal + "waves:\n  absorber: {from: 0.8, to: 1, end: rihgt}\n", "waves.absorber.end", 8,
                      "did you mean 'right'?"));
}
TEST(CaseWaves, AbsorberThatIsNeitherAMapNorAListOfMapsIsRefused) {
  EXPECT_TRUE(refused(kMinimal + "waves:\n  absorber: 0.8\n", "waves.absorber", 8,
                      "expected a map of keys or a list of maps, got '0.8'"));
  EXPECT_TRUE(refused(kMinimal + "waves:\n  absorber: [0.8, 1]\n", "waves.absorber.0", 8,
                      "expected a map of keys, got '0.8'"));
  EXPECT_TRUE(refused(kTwoAbsorbers + "    - {from: 0.8, too: 1}\n", "waves.absorber.1.too", 10,
                      "unknown key (did you mean 'to'?)"));
}
TEST(CaseReference, MissingReferenceFileIsRefused) {
  EXPECT_TRUE(refused(
      kMinimal + "reference:\n  - {name: r, quantity: front, file: /nonexistent/front.csv}\n",
      "reference.0.file", 8, "does not exist"));
}
TEST(CaseReference, QuantityOfAnUnknownGaugeIsRefused) {
  EXPECT_TRUE(refused(kMinimal + "reference:\n  - {name: r, quantity: period.g9, value: 1}\n",
                      "reference.0.quantity", 8, "no gauge named 'g9' (the case has none)"));
}

TEST(CaseReference, FileAndValueTogetherAreRefused) {
  EXPECT_TRUE(
      refused(kMinimal + "reference:\n  - {name: r, quantity: front, value: 1, file: f.csv}\n",
              "reference.0.value", 8, "a time series or a single value"));
}
TEST(CaseReference, EmptyTimeWindowIsRefused) {
  EXPECT_TRUE(
      refused(kMinimal + "reference:\n  - {name: r, quantity: hydrostatic, t_min: 2, t_max: 1}\n",
              "reference.0.t_max", 8, "needs t_min < t_max"));
}
TEST(CaseReference, UnknownQuantityListsTheForms) {
  EXPECT_TRUE(refused(kMinimal + "reference:\n  - {name: r, quantity: speed, value: 1}\n",
                      "reference.0.quantity", 8, "allowed: front, column_height"));
}

}  // namespace
}  // namespace isphbs
