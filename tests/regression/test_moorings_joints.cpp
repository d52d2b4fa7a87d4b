// Moorings, joints and bad input of issue #4, end to end through the `isphbs` executable:
//  - a quasi-static catenary and a lumped-mass line in cases/moored_box_still against the
//    elastic catenary with seabed contact, solved here independently of bodies/;
//  - two pontoons with a locked hinge (cases/locked_pontoons) against the single body they
//    form;
//  - bad moorings, joints and waves refused with exit code 2 and one message naming the
//    file, the line and the key path, or run with an explicit warning.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <limits>
#include <numbers>
#include <string>
#include <vector>
#include <sys/wait.h>

#include "tests/regression/regression_support.h"

namespace isphbs::regression {
namespace {

using nlohmann::json;

// ---- the elastic catenary, independently of bodies/elastic_catenary.cpp ----

/// A line on a frictionless seabed at the anchor's height, in the touchdown regime: it
/// leaves the floor horizontally at the touchdown point, a length L_s hangs from there to
/// the fairlead, L − L_s rests on the floor (Irvine 1981 ch. 2; Jonkman 2007 eqs. 2-3 with
/// C_B = 0). With T₀ = H at touchdown and V = w L_s at the fairlead, the hanging part's
/// elastic catenary gives
///   Z = (H/w)(√(1 + (w L_s/H)²) − 1) + w L_s²/(2 EA)                       (height)
///   X = L − L_s + (H/w) asinh(w L_s/H) + H L/EA                              (span)
/// Solved as two nested bisections — for a trial H, L_s from the height (Z grows with L_s),
/// then H from the span (X grows with H) — a different route from the library's damped
/// Newton on (H, V), and each bisection brackets its root, so it cannot wander.
struct Touchdown {
  double H = 0.0, V = 0.0, hanging = 0.0, fairlead = 0.0;
  bool valid = false;  ///< false: the line is suspended or slack at this geometry
};

double bisect(const std::function<double(double)>& f, double lo, double hi) {
  for (int k = 0; k < 200 && hi - lo > 1e-15 * std::max(1.0, std::abs(hi)); ++k) {
    const double mid = 0.5 * (lo + hi);
    (f(mid) < 0.0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

Touchdown touchdown_catenary(double L, double w, double EA, double X, double Z) {
  const auto hanging_for = [&](double H) {
    return bisect([&](double s) { return (H / w) * (std::sqrt(1.0 + std::pow(w * s / H, 2)) - 1.0) +
                                         w * s * s / (2.0 * EA) - Z; },
                  0.0, L);
  };
  const auto span_for = [&](double H) {
    const double s = hanging_for(H);
    return L - s + (H / w) * std::asinh(w * s / H) + H * L / EA;
  };
  Touchdown t;
  // H from 1e-9 w L (nearly slack) to 10 w L (far beyond this geometry's), bisected on a
  // log scale.
  const double lo = std::log(1e-9 * w * L), hi = std::log(10.0 * w * L);
  if (span_for(std::exp(lo)) > X || span_for(std::exp(hi)) < X) return t;
  t.H = std::exp(bisect([&](double logH) { return span_for(std::exp(logH)) - X; }, lo, hi));
  t.hanging = hanging_for(t.H);
  t.V = w * t.hanging;
  t.fairlead = std::hypot(t.H, t.V);
  t.valid = t.hanging < L;  // some of it on the floor
  return t;
}

TEST(ElasticCatenaryReference, TheIndependentSolutionClosesOnTheLinesEquilibrium) {
  // The reference itself, checked against what any solution of the line's statics must
  // satisfy, not against its own equations:
  //  - integrating the elastic line's equilibrium from the touchdown point, dx/ds = H/T +
  //    H/EA, dz/ds = v/T + v/EA with v(s) = w s, T = √(H² + v²) (Simpson, 4000 intervals;
  //    its error here is below 1e-12 m), plus the resting length stretched by H/EA, reaches
  //    the fairlead (X, Z) to 1e-9 m;
  //  - the tension identity of an elastic catenary: dT = w dz/(1 + T/EA) along the line,
  //    so (T_f − T₀) + (T_f² − T₀²)/(2 EA) = w Z with T₀ = H at touchdown, to 1e-9 relative;
  //  - in the inextensible limit the hanging part is the textbook catenary leaving the
  //    floor horizontally, L_s = √(Z² + 2 a Z), a = H/w.
  const double L = 0.45, EA = 2.9e3, X = 0.2, Z = 0.35;
  const double w = (0.0607 - 1000.0 * std::numbers::pi * 3.656e-3 * 3.656e-3 / 4.0) * 9.81;
  const Touchdown t = touchdown_catenary(L, w, EA, X, Z);
  ASSERT_TRUE(t.valid);
  const int n = 4000;
  const double ds = t.hanging / n;
  auto slope = [&](double s) {
    const double v = w * s, T = std::hypot(t.H, v);
    return std::pair{t.H / T + t.H / EA, v / T + v / EA};
  };
  double sx = slope(0).first + slope(t.hanging).first, sz = slope(0).second + slope(t.hanging).second;
  for (int k = 1; k < n; ++k) {
    const auto [a, b] = slope(k * ds);
    sx += (k % 2 ? 4.0 : 2.0) * a;
    sz += (k % 2 ? 4.0 : 2.0) * b;
  }
  EXPECT_NEAR((L - t.hanging) * (1.0 + t.H / EA) + sx * ds / 3.0, X, 1e-9);
  EXPECT_NEAR(sz * ds / 3.0, Z, 1e-9);
  const double Tf = t.fairlead, T0 = t.H;
  EXPECT_NEAR((Tf - T0) + (Tf * Tf - T0 * T0) / (2.0 * EA), w * Z, 1e-9 * w * Z);
  const double inf = std::numeric_limits<double>::infinity();
  const Touchdown rigid = touchdown_catenary(L, w, inf, X, Z);
  ASSERT_TRUE(rigid.valid);
  const double a = rigid.H / w;
  EXPECT_NEAR(rigid.hanging, std::sqrt(Z * Z + 2.0 * a * Z), 1e-9 * L);
  std::printf("elastic catenary, L = %.3f m, w = %.6f N/m, EA = %.0f N, X = %.3f m, Z = %.3f m: H = %.6f N, "
              "V = %.6f N, fairlead tension %.6f N, on the seabed %.4f m\n",
              L, w, EA, X, Z, t.H, t.V, t.fairlead, L - t.hanging);
}

TEST(MooringLines, CatenaryAndLumpedLineTensionsMatchTheElasticCatenaryOnTheSeabed) {
  // Issue #4: "Catenary fairlead tension within 2 % of the analytic elastic catenary for a
  // slack line partly on the seabed; a lumped-mass line's settled tension within 5 % of
  // it." cases/moored_box_still: the box is fixed, both lines hang from fairleads 0.35 m
  // above anchors 0.2 m away (X = 0.2 m, Z = 0.35 m), the line of references.md §5.
  //  - catenary: every output row within 2 % (the quasi-static line is solved at every
  //    substep to 1e-11 L; any error here is in the wiring — submerged weight, gravity,
  //    fairlead frame, anchor — not in the solve);
  //  - lumped: released straight along the chord, it falls and settles under its drag and
  //    axial damping; the mean over the last second of the 20 s (15 pendulum periods)
  //    within 5 %. A 20-segment chain's static tension differs from the continuous line by
  //    O((l₀/L)²) ≈ 0.25 %; the unit test measured −0.17 % for this line and geometry.
  //    It must also be settled: its tension varies by less than 1 % over that second.
  //  - both anchors: the frictionless seabed carries H to the anchor; the same tolerances
  //    relative to the fairlead tension (the lumped line reports its first segment's
  //    mean tension, within w l₀/2 of the anchor's value; w l₀/2 = 2.7 % of T_f).
  const json s = run_case("cases/moored_box_still/moored_box_still.yaml", "moored_box_still", "--threads 1");
  ASSERT_FALSE(s.is_discarded());
  ASSERT_EQ(s["status"], "ok");
  const double L = 0.45, EA = 2.9e3, X = 0.2, Z = 0.35;
  const double w = (0.0607 - 1000.0 * std::numbers::pi * 3.656e-3 * 3.656e-3 / 4.0) * 9.81;
  const Touchdown exact = touchdown_catenary(L, w, EA, X, Z);
  ASSERT_TRUE(exact.valid);
  ASSERT_GT(L - exact.hanging, 0.02) << "the test geometry must leave part of the line on the seabed";

  // The box stayed where the geometry above assumes.
  const BodySeries box = read_body_series(run_dir("moored_box_still") / "bodies.csv", "box");
  ASSERT_GT(box.rows(), 0u);
  EXPECT_LE(max_difference(box["x"], std::vector<double>(box.rows(), 0.6)).value, 1e-12);
  EXPECT_LE(max_difference(box["y"], std::vector<double>(box.rows(), 0.45)).value, 1e-12);

  const fs::path csv = run_dir("moored_box_still") / "moorings.csv";
  const LineSeries cat = read_line_series(csv, "catenary");
  ASSERT_GT(cat.time.size(), 100u);
  double worst = 0.0, worst_anchor = 0.0;
  for (std::size_t r = 0; r < cat.time.size(); ++r) {
    worst = std::max(worst, std::abs(cat.fairlead[r] / exact.fairlead - 1.0));
    worst_anchor = std::max(worst_anchor, std::abs(cat.anchor[r] - exact.H) / exact.fairlead);
  }
  EXPECT_LT(worst, 0.02) << "catenary fairlead tension, worst row";
  EXPECT_LT(worst_anchor, 0.02) << "catenary anchor tension, worst row";

  const LineSeries lumped = read_line_series(csv, "lumped");
  ASSERT_EQ(lumped.time.size(), cat.time.size());
  const double t_end = lumped.time.back();
  ASSERT_NEAR(t_end, 20.0, 1e-9);
  double mean = 0.0, mean_anchor = 0.0, lo = 1e300, hi = -1e300;
  int n = 0;
  for (std::size_t r = 0; r < lumped.time.size(); ++r) {
    if (lumped.time[r] < t_end - 1.0 - 1e-9) continue;
    mean += lumped.fairlead[r];
    mean_anchor += lumped.anchor[r];
    lo = std::min(lo, lumped.fairlead[r]);
    hi = std::max(hi, lumped.fairlead[r]);
    ++n;
  }
  ASSERT_GE(n, 10);
  mean /= n;
  mean_anchor /= n;
  EXPECT_NEAR(mean, exact.fairlead, 0.05 * exact.fairlead) << "lumped line's settled fairlead tension";
  EXPECT_LT(hi - lo, 0.01 * exact.fairlead) << "the lumped line has not settled";
  EXPECT_NEAR(mean_anchor, exact.H, 0.05 * exact.fairlead) << "lumped line's settled anchor tension";
  std::printf("analytic: fairlead %.6f N/m, anchor %.6f N/m; catenary worst row %+.2e (anchor %.2e of T_f); "
              "lumped last second: fairlead %.6f N/m (%+.3f %%, range %.2e of T_f), anchor %.6f N/m; "
              "wall time %.1f s\n",
              exact.fairlead, exact.H, worst, worst_anchor, mean, 100.0 * (mean / exact.fairlead - 1.0),
              (hi - lo) / exact.fairlead, mean_anchor, s.value("wall_time_s", 0.0));
}

// ---- locked pontoons ----

/// Largest |a − b| over rows, relative to the range of b.
double deviation_over_range(const std::vector<double>& a, const std::vector<double>& b) {
  return max_difference(a, b).value / range_of(b);
}

TEST(LockedPontoons, MoveLikeTheSingleBodyTheyForm) {
  // Issue #4: "Two pontoons with a locked hinge move like the single box they form (heave
  // and roll within 10 % of the motion range)." cases/locked_pontoons: the pair, and the
  // single rigid body of the same outline (the two hulls joined by a dry deck), mass and
  // inertia, both released 0.015 m high and heeled 0.1 rad and followed for 4 s with the
  // moving-body fluid settings. The hulls stand 0.10 m apart with water between them, since
  // touching hulls cannot be represented by wall particles (the case file says why). Heave
  // of the pair is its centre of mass (the pontoons' mean, equal masses), roll the
  // pontoons' mean angle; the lock must also hold them together (relative angle below
  // 1e-3 rad, centres 0.25 m apart to 1e-4 m). The motion range is max − min of the single
  // body's own heave and roll over the run. Measured: 7.1 % and 2.6 %. The 10 % bound is
  // the issue's; the margin is not the lock's error but the fluid's: the single body run
  // twice with different output intervals (a different step sequence) parts from itself by
  // 9.6 % in heave and 2.9 % in roll over the same 4 s (docs/validation.md), while the lock
  // holds the hulls together to 1e-8.
  const json pair = run_case("cases/locked_pontoons/locked_pontoons.yaml", "locked_pontoons", "--threads 1");
  const json single = run_case("cases/locked_pontoons/single_body.yaml", "single_body", "--threads 1");
  ASSERT_FALSE(pair.is_discarded());
  ASSERT_FALSE(single.is_discarded());
  ASSERT_EQ(pair["status"], "ok");
  ASSERT_EQ(single["status"], "ok");
  const BodySeries a = read_body_series(run_dir("locked_pontoons") / "bodies.csv", "port");
  const BodySeries b = read_body_series(run_dir("locked_pontoons") / "bodies.csv", "starboard");
  const BodySeries box = read_body_series(run_dir("single_body") / "bodies.csv", "hull");
  ASSERT_EQ(a.rows(), box.rows());
  ASSERT_EQ(b.rows(), box.rows());
  ASSERT_GT(box.rows(), 30u);
  std::vector<double> heave, roll, surge;
  double relative_angle = 0.0, spacing_error = 0.0;
  for (std::size_t r = 0; r < box.rows(); ++r) {
    ASSERT_NEAR(a["time"][r], box["time"][r], 1e-9);
    heave.push_back(0.5 * (a["y"][r] + b["y"][r]));
    surge.push_back(0.5 * (a["x"][r] + b["x"][r]));
    roll.push_back(0.5 * (a["angle"][r] + b["angle"][r]));
    relative_angle = std::max(relative_angle, std::abs(a["angle"][r] - b["angle"][r]));
    spacing_error = std::max(spacing_error, std::abs(std::hypot(a["x"][r] - b["x"][r], a["y"][r] - b["y"][r]) - 0.25));
  }
  EXPECT_LT(relative_angle, 1e-3);
  EXPECT_LT(spacing_error, 1e-4);
  const double heave_range = range_of(box["y"]), roll_range = range_of(box["angle"]);
  EXPECT_GT(heave_range, 0.01) << "the single body hardly heaved; the comparison would prove nothing";
  EXPECT_GT(roll_range, 0.1) << "the single body hardly rolled; the comparison would prove nothing";
  const double heave_dev = deviation_over_range(heave, box["y"]);
  const double roll_dev = deviation_over_range(roll, box["angle"]);
  EXPECT_LT(heave_dev, 0.10) << "heave of the locked pair vs the single body";
  EXPECT_LT(roll_dev, 0.10) << "roll of the locked pair vs the single body";
  std::printf("locked pair vs single body: heave max dev %.3g m of range %.3g m (%.3f %%), roll max dev %.3g rad "
              "of range %.3g rad (%.3f %%), surge max dev %.3g m; lock: relative angle %.2e rad, spacing %.2e m; "
              "wall time %.1f s (pair), %.1f s (single body)\n",
              max_difference(heave, box["y"]).value, heave_range, 100.0 * heave_dev,
              max_difference(roll, box["angle"]).value, roll_range, 100.0 * roll_dev,
              max_difference(surge, box["x"]).value, relative_angle, spacing_error,
              pair.value("wall_time_s", 0.0), single.value("wall_time_s", 0.0));
}

// ---- bad input ----

// A 2 m tank, 0.4 m of water, two boxes; moorings, joints or waves are appended from line 12.
const std::string kBadBase = R"(name: bad_input
time: {end: 0.01}
fluid:
  dx: 0.04
  blocks:
    - box: {min: [0.0, 0.0], max: [2.0, 0.4]}
walls:
  - polyline: [[0.0, 0.8], [0.0, 0.0], [2.0, 0.0], [2.0, 0.8]]
bodies:
  - {name: box, shape: {box: {width: 0.3, height: 0.2}}, density: 500, position: [1.0, 0.4]}
  - {name: lid, shape: {box: {width: 0.3, height: 0.2}}, density: 500, position: [1.4, 0.4]}
)";

struct Outcome {
  int exit_code = -1;
  std::string stderr_text;
};

/// Writes `yaml` as `dir/name.yaml` and runs `isphbs VERB` on it (run: into dir/name_out).
Outcome run_cli(const std::string& verb, const fs::path& dir, const std::string& name, const std::string& yaml) {
  const fs::path file = dir / (name + ".yaml"), err = dir / (name + ".stderr");
  std::ofstream(file) << yaml;
  std::string cmd = std::string(ISPHBS_BINARY) + " " + verb + " " + file.string();
  if (verb == "run") cmd += " --quiet --threads 1 --out " + (dir / (name + "_out")).string();
  const int rc = std::system((cmd + " 2> " + err.string() + " > /dev/null").c_str());
  Outcome o;
  o.exit_code = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  o.stderr_text = read_text(err);
  return o;
}

TEST(BadInput, MooringsJointsAndWavesAreRefusedNamingFileLineAndKeyWithExitCode2) {
  // Issue #4: mooring to an unknown body, anchors outside the tank, non-positive EA or
  // length, joints between unknown or identical bodies, wave parameters outside the
  // maker's theory. Each through `isphbs run`: exit code 2, one message starting
  // FILE:LINE:COLUMN: KEY.PATH: and saying what is wrong, and no run output.
  const fs::path dir = run_dir("bad_moorings_joints_waves");
  fs::remove_all(dir);
  fs::create_directories(dir);
  struct Probe {
    std::string name, appended, key;
    int line;
    std::string text;
  };
  const std::string catenary = "moorings:\n  - {name: m, type: catenary, body: box, fairlead: [-0.15, -0.1], ";
  const std::string lumped = "moorings:\n  - {name: m, type: lumped, body: box, fairlead: [-0.15, -0.1], ";
  const std::vector<Probe> probes{
      {"unknown_body", "moorings:\n  - {name: m, body: bx, fairlead: [0, 0], anchor: [0.5, 0.0], stiffness: 10, length: 1}\n",
       "moorings.0.body", 13, "no body named 'bx' (did you mean 'box'?)"},
      {"anchor_outside", "moorings:\n  - {name: m, body: box, fairlead: [0, 0], anchor: [0.5, -0.3], stiffness: 10, length: 1}\n",
       "moorings.0.anchor", 13, "lies outside the tank"},
      {"anchor_beyond_wall", catenary + "anchor: [2.3, 0.0], length: 1.5, EA: 1e4, mass_per_length: 0.1}\n",
       "moorings.0.anchor", 13, "lies outside the tank"},
      {"zero_EA", catenary + "anchor: [0.5, 0.0], length: 1, EA: 0, mass_per_length: 0.1}\n",
       "moorings.0.EA", 13, "a catenary line needs EA > 0, got 0"},
      {"negative_EA", lumped + "anchor: [0.5, 0.0], length: 1, EA: -2.9e3, mass_per_length: 0.1}\n",
       "moorings.0.EA", 13, "must be >= 0"},
      {"zero_length", lumped + "anchor: [0.5, 0.0], length: 0, EA: 2.9e3, mass_per_length: 0.1}\n",
       "moorings.0.length", 13, "a lumped line needs length > 0, got 0"},
      {"negative_length", catenary + "anchor: [0.5, 0.0], length: -1, EA: 2.9e3, mass_per_length: 0.1}\n",
       "moorings.0.length", 13, "must be >= 0"},
      {"fairlead_below_seabed", catenary + "anchor: [0.5, 0.35], length: 1, EA: 2.9e3, mass_per_length: 0.1}\n",
       "moorings.0", 13, "the fairlead is below the seabed"},
      {"joint_unknown_body", "joints:\n  - {type: hinge, bodies: [box, lit], point: [1.2, 0.4]}\n", "joints.0.bodies.1",
       13, "no body named 'lit' (did you mean 'lid'?)"},
      {"joint_same_body", "joints:\n  - {type: lock, bodies: [box, box], point: [1.0, 0.4]}\n", "joints.0.bodies.1", 13,
       "a joint needs two different bodies, got 'box' twice"},
      {"breaking_wave", "waves:\n  maker: {type: piston, x: 0.2, height: 0.3, period: 1.0, depth: 0.4}\n",
       "waves.maker.height", 13, "the wave breaks: H/L = "},
      {"second_order_past_validity",
       "waves:\n  maker: {type: piston, x: 0.2, theory: second_order, height: 0.06, period: 6.0, depth: 0.4}\n",
       "waves.maker.height", 13, "Madsen's correction needs HL²/d³ < 8π²/3"},
      {"stokes2_past_validity",
       "waves:\n  maker: {type: relaxation, from: 0.0, to: 1.0, theory: stokes2, height: 0.06, period: 6.0, depth: 0.4}\n",
       "waves.maker.height", 13, "outside Stokes second order"},
  };
  for (const Probe& p : probes) {
    const Outcome o = run_cli("run", dir, p.name, kBadBase + p.appended);
    const std::string file = (dir / (p.name + ".yaml")).string();
    EXPECT_EQ(o.exit_code, 2) << p.name << ": " << o.stderr_text;
    const std::string where = "isphbs: " + file + ":" + std::to_string(p.line) + ":";
    const std::size_t at = o.stderr_text.find(file + ":" + std::to_string(p.line) + ":");
    EXPECT_NE(at, std::string::npos) << p.name << " (want " << where << "): " << o.stderr_text;
    EXPECT_NE(o.stderr_text.find(": " + p.key + ": "), std::string::npos) << p.name << ": " << o.stderr_text;
    EXPECT_NE(o.stderr_text.find(p.text), std::string::npos) << p.name << ": " << o.stderr_text;
    EXPECT_FALSE(fs::exists(dir / (p.name + "_out") / "summary.json")) << p.name;
  }
}

TEST(BadInput, QuestionableMooringsAndJointsAreWarnedAboutByCheck) {
  // Input that may be meant but usually is a mistake: `isphbs check` builds the scene,
  // exits 0 and prints one warning naming the key.
  const fs::path dir = run_dir("warned_moorings_joints");
  fs::remove_all(dir);
  fs::create_directories(dir);
  struct Probe {
    std::string name, appended, warning;
  };
  const std::vector<Probe> probes{
      // Anchor (0.4, 0) to fairlead (0.85, 0.3): chord 0.5408 m over 0.45 m, 20.19 % strain.
      {"stretched", "moorings:\n  - {name: m, type: lumped, body: box, fairlead: [-0.15, -0.1], anchor: [0.4, 0.0], "
                    "length: 0.45, EA: 2.9e3, mass_per_length: 0.0607, diameter: 0.003656}\n",
       "isphbs: warning: moorings.0.length: the chord from anchor to fairlead is 20.19 % longer"},
      {"seabed_in_midwater", "moorings:\n  - {name: m, type: catenary, body: box, fairlead: [-0.15, -0.1], "
                             "anchor: [0.4, 0.15], length: 0.6, EA: 2.9e3, mass_per_length: 0.0607}\n",
       "isphbs: warning: moorings.0.anchor: line 'm' has seabed: true"},
      {"fairlead_off_the_body", "moorings:\n  - {name: m, body: box, fairlead: [-0.5, -0.1], anchor: [0.3, 0.0], "
                                "stiffness: 10, length: 0.3}\n",
       "isphbs: warning: moorings.0.fairlead: [-0.5, -0.1] lies 0.35 m outside body 'box'"},
      {"hinge_far_away", "joints:\n  - {type: hinge, bodies: [box, lid], point: [1.2, 0.75]}\n",
       "isphbs: warning: joints.0.point: [1.2, 0.75] lies 0.255 m outside both 'box' and 'lid'"},
  };
  for (const Probe& p : probes) {
    const Outcome o = run_cli("check", dir, p.name, kBadBase + p.appended);
    EXPECT_EQ(o.exit_code, 0) << p.name << ": " << o.stderr_text;
    EXPECT_NE(o.stderr_text.find(p.warning), std::string::npos) << p.name << ": " << o.stderr_text;
  }
}

}  // namespace
}  // namespace isphbs::regression
