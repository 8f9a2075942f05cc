// LINK: tsunagi_core
// Cross-checks of a whole scene that need no particles: bodies against the tanks and solid
// boxes that can hold them, and the particle-count bound behind the refusal of a scene too
// large for the job's memory (against the particles generation really makes).
#include "tsunagi/lattice.hpp"
#include "tsunagi/scene.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

using namespace tsunagi;

namespace {

// A 0.2 m tank (inner region x [0, 0.2], z [0, 0.2]) half full, and one body given by `body`.
std::string tankWith(const std::string& body, const std::string& extra = "") {
  return "dimension: 2\n"
         "spacing: 0.01\n"
         "time: {end: 0.1}\n"
         "geometry:\n"
         "  - {type: tank,  min: [0, 0], max: [0.2, 0.2]}\n"
         "  - {type: fluid, min: [0, 0], max: [0.2, 0.1]}\n" +
         extra +
         "bodies:\n"
         "  - " + body + "\n";
}

std::string errorOf(const std::string& text) {
  try {
    (void)parseScene(Config::fromString(text, "s.yaml"));
  } catch (const SceneError& e) {
    return e.what();
  }
  return "<no error>";
}

std::vector<std::string> warningsOf(const std::string& text) {
  return parseScene(Config::fromString(text, "s.yaml")).warnings;
}

}  // namespace

TEST(SceneChecks, FreeBodyOutsideEveryTankIsAnErrorWithKeyAndNumbers) {
  const std::string msg = errorOf(tankWith("{name: float, center: [5, 5], size: [0.04, 0.02], density: 500}"));
  EXPECT_EQ(msg,
            "s.yaml:8:19: key 'bodies.0.center': body 'float' lies outside every tank and solid box: it spans "
            "x [4.98, 5.02] m, z [4.99, 5.01] m; the tank geometry.0 holds x [0, 0.2] m, z >= 0 m; a free body "
            "there falls away (move its center over a tank's floor, or give motion: fixed to a structure outside "
            "the tanks)");
  // Below the floor, within the tank's footprint: it falls away as well.
  EXPECT_NE(errorOf(tankWith("{name: float, center: [0.1, -0.5], size: [0.04, 0.02], density: 500}"))
                .find("lies outside every tank and solid box"),
            std::string::npos);
}

TEST(SceneChecks, BodiesOverATankOrASolidAreHeld) {
  // Above the wall tops but over the floor: it falls into the tank.
  EXPECT_TRUE(warningsOf(tankWith("{name: b, center: [0.1, 0.5], size: [0.04, 0.02], density: 500}")).empty());
  // Resting on the floor.
  EXPECT_TRUE(warningsOf(tankWith("{name: b, center: [0.1, 0.01], size: [0.04, 0.02], density: 500}")).empty());
  // On a solid box beside the tank (land behind a seawall).
  EXPECT_EQ(errorOf(tankWith("{name: car, center: [0.5, 0.11], size: [0.04, 0.02], density: 500}",
                             "  - {type: solid, min: [0.3, 0], max: [0.7, 0.1]}\n")),
            "<no error>");
}

TEST(SceneChecks, PartlyOutsideIsAWarning) {
  const auto w = warningsOf(tankWith("{name: b, center: [0.21, 0.25], size: [0.04, 0.02], density: 500}"));
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("s.yaml:8:15: body 'b' lies partly outside every tank and solid box: it spans x [0.19, 0.23] m"),
            std::string::npos)
      << w[0];
}

TEST(SceneChecks, FixedPrescribedAndWeightlessBodiesOutsideTheTanks) {
  // A structure beside the tank is legitimate: no error, no warning.
  EXPECT_TRUE(warningsOf(tankWith("{name: house, center: [5, 5], size: [0.04, 0.02], motion: fixed}")).empty());
  // A prescribed body may be moved in by its schedule; a body without gravity does not fall.
  const auto p = warningsOf(tankWith(
      "{name: crane, center: [5, 5], size: [0.04, 0.02], density: 500, motion: prescribed, "
      "schedule: [{until: 1, velocity: [0, 0, 0]}]}"));
  ASSERT_EQ(p.size(), 1u);
  EXPECT_NE(p[0].find("a prescribed body may be moved in by its schedule"), std::string::npos) << p[0];
  const auto g = warningsOf(tankWith("{name: drift, center: [5, 5], size: [0.04, 0.02], density: 500, gravity: false}"));
  ASSERT_EQ(g.size(), 1u);
  EXPECT_NE(g[0].find("it does not fall: no gravity acts on it"), std::string::npos) << g[0];
}

TEST(SceneChecks, NoTankNoSolidNoCheck) {
  // A body alone in open space (the rigid-body kinematics scenes): nothing to fall off.
  const std::string text =
      "dimension: 2\nspacing: 0.01\ntime: {end: 0.1}\n"
      "bodies:\n  - {name: b, center: [5, 5], size: [0.04, 0.02], density: 500}\n";
  EXPECT_TRUE(warningsOf(text).empty());
}

TEST(SceneChecks, BodyOutsideTheGivenDomainNamesKeyAndExtents) {
  const std::string msg = errorOf(tankWith("{name: b, center: [0.6, 0.09], size: [0.02, 0.02], density: 500}",
                                           "domain: {min: [-0.1, -0.1], max: [0.3, 0.4]}\n"));
  EXPECT_NE(msg.find("key 'bodies.0.center': body 'b' extends outside the simulation domain: it spans "
                     "x [0.59, 0.61] m, z [0.08, 0.1] m, the domain x [-0.1, 0.3] m, z [-0.1, 0.4] m"),
            std::string::npos)
      << msg;
}

TEST(SceneChecks, ParticleBoundHoldsTheGeneratedParticles) {
  // The bound from the boxes' extents is at least what generation makes, and close to it.
  const char* root = std::getenv("TSUNAGI_SOURCE_DIR");
  ASSERT_NE(root, nullptr);
  int scenes = 0;
  for (const auto& e : std::filesystem::directory_iterator(std::string(root) + "/input")) {
    if (e.path().extension() != ".yaml") continue;
    const SceneSpec s = loadScene(e.path().string());
    Particles p;
    generateParticles(s, 0, 1, p);
    const double bound = particleCountBound(s);
    EXPECT_GE(bound, static_cast<double>(p.size())) << e.path();
    // A sphere counts its bounding box (1.9 times its points), a thin box its faces' rows.
    EXPECT_LE(bound, 2.0 * static_cast<double>(p.size())) << e.path();
    std::printf("%-28s %8zu particles, bound %8.0f (%.3f)\n", e.path().filename().c_str(), p.size(), bound,
                bound / static_cast<double>(p.size()));
    ++scenes;
  }
  EXPECT_GT(scenes, 5);
}

TEST(SceneChecks, LatticeIndicesThatWouldOverflowAreRefused) {
  // A structure absurdly far away: few particles, but a lattice box beyond 64-bit ids.
  const SceneSpec s = parseScene(Config::fromString(
      tankWith("{name: far, center: [1e17, 0.05], size: [0.04, 0.02], motion: fixed}"), "s.yaml"));
  try {
    (void)latticeBounds(s);
    FAIL() << "no error";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("s.yaml:2:1: key 'spacing': the lattice of l0 = 0.01 m over the scene's "
                                         "extent x [-0.03, 1e+17] m"),
              std::string::npos)
        << e.what();
  }
  // A tiny spacing: the bound is a (huge) finite number or infinity, never an overflow.
  SceneSpec tiny = parseScene(Config::fromString(tankWith("{name: b, center: [0.1, 0.05], size: [0.04, 0.02], density: 500}")));
  tiny.spacing = 1e-300;
  EXPECT_GT(particleCountBound(tiny), 1e300);
}

// The Courant number's warnings (docs/numerics.md, "Time step"): none up to 0.3 under the
// default numerics; above it one that names the key; above 0.5 (0.25 under the plain gradient)
// one that says the run may break down.
TEST(SceneChecks, LargeCourantNumbersAreWarned) {
  auto courantScene = [](const std::string& courant, const std::string& mps = "") {
    return "dimension: 2\nspacing: 0.01\ntime: {end: 0.1, courant: " + courant + "}\n" + mps +
           "geometry:\n  - {type: tank,  min: [0, 0], max: [0.2, 0.2]}\n"
           "  - {type: fluid, min: [0, 0], max: [0.2, 0.1]}\n";
  };
  auto courantWarnings = [&](const std::string& courant, const std::string& mps = "") {
    std::vector<std::string> found;
    for (const auto& w : warningsOf(courantScene(courant, mps)))
      if (w.find("time.courant") != std::string::npos) found.push_back(w);
    return found;
  };
  EXPECT_TRUE(courantWarnings("0.2").empty());
  EXPECT_TRUE(courantWarnings("0.3").empty());
  const auto ahead = courantWarnings("0.4");
  ASSERT_EQ(ahead.size(), 1u);
  EXPECT_NE(ahead[0].find("s.yaml:3"), std::string::npos) << ahead[0];
  EXPECT_NE(ahead[0].find("exceeds 0.3"), std::string::npos) << ahead[0];
  EXPECT_EQ(ahead[0].find("break down"), std::string::npos) << ahead[0];
  const auto unstable = courantWarnings("0.5");
  ASSERT_EQ(unstable.size(), 1u);
  EXPECT_NE(unstable[0].find("exceeds 0.4"), std::string::npos) << unstable[0];
  EXPECT_NE(unstable[0].find("break down"), std::string::npos) << unstable[0];
  // The paper's scheme steps at 0.2 unless the scene says otherwise, without a warning.
  const SceneSpec paperDefault = parseScene(Config::fromString(
      "dimension: 2\nspacing: 0.01\ntime: {end: 0.1}\nmps: {scheme: paper}\ngeometry:\n"
      "  - {type: tank,  min: [0, 0], max: [0.2, 0.2]}\n  - {type: fluid, min: [0, 0], max: [0.2, 0.1]}\n",
      "s.yaml"));
  EXPECT_DOUBLE_EQ(paperDefault.time.courant, 0.2);
  EXPECT_TRUE(paperDefault.warnings.empty());
  const auto paper = courantWarnings("0.3", "mps: {scheme: paper}\n");
  ASSERT_EQ(paper.size(), 1u);
  EXPECT_NE(paper[0].find("exceeds 0.25"), std::string::npos) << paper[0];
  EXPECT_NE(paper[0].find("plain gradient"), std::string::npos) << paper[0];
}
