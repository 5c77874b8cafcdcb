// More of the plan's transitions: the paper's order (CU, GL, CD), a girder-to-girder switch in
// place over a column, the girder's end, and a deck sweep that ends on structure ahead.

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "autonomy/event_log.hpp"
#include "autonomy/supervisor.hpp"
#include "scripted_world.hpp"

namespace bi::autonomy {
namespace {

using bridge::Routine;
using geometry::Vec3;
using test::ScriptedWorld;

constexpr double kDt = 0.2;

void fly(Supervisor& supervisor, ScriptedWorld& world, double max_s) {
  for (double t = 0.0; t < max_s && !supervisor.finished() && !supervisor.aborted(); t += kDt) {
    world.apply(supervisor.stepWith(world.frame(t), world.perceive(supervisor.expectedSurface())),
                kDt);
  }
}

TEST(Transitions, ThePapersOrderColumnUpGirderLeftColumnDown) {
  ScriptedWorld world({29.6, -4.8, 3.0});
  planning::Plan plan;
  plan.legs.push_back(test::surfaceLeg("K", Routine::CU, {30, -4.5, 3}, {30, -4.5, 16}));
  plan.legs.push_back(test::surfaceLeg("J", Routine::GL, {30, -4.5, 17.5}, {0, -4.5, 17.5}));
  plan.legs.push_back(test::surfaceLeg("I", Routine::CD, {0, -4.5, 16}, {0, -4.5, 3}));
  Supervisor supervisor(plan, defaultSupervisorConfig(), perception::defaultPerceptionConfig());
  fly(supervisor, world, 400.0);
  ASSERT_TRUE(supervisor.finished()) << toString(supervisor.state());
  const auto& sw = supervisor.switches();
  ASSERT_EQ(sw.size(), 3U);
  EXPECT_EQ(sw[0].from + ">" + sw[0].to + ":" + sw[0].cue, "CU K>GL J:girder_in_horizontal");
  EXPECT_EQ(sw[1].from + ">" + sw[1].to + ":" + sw[1].cue, "GL J>CD I:column_below");
  EXPECT_EQ(sw[2].from + ">" + sw[2].to + ":" + sw[2].cue, "CD I>end:ground_near");
  EXPECT_NEAR(world.position().x(), 0.0, 0.3);  // GL on the right face runs towards −x
}

TEST(Transitions, GirderToGirderOverAColumnSwitchesInPlaceThenEndsAtTheGirderEnd) {
  ScriptedWorld world({0.0, -4.5, 17.5});
  planning::Plan plan;
  plan.legs.push_back(test::surfaceLeg("B", Routine::GR, {0, -4.5, 17.5}, {30, -4.5, 17.5}));
  plan.legs.push_back(test::surfaceLeg("D", Routine::GR, {30, -4.5, 17.5}, {32, -4.5, 17.5}));
  Supervisor supervisor(plan, defaultSupervisorConfig(), perception::defaultPerceptionConfig());
  fly(supervisor, world, 200.0);
  ASSERT_TRUE(supervisor.finished()) << toString(supervisor.state());
  const auto& sw = supervisor.switches();
  ASSERT_EQ(sw.size(), 2U);
  EXPECT_EQ(sw[0].cue, "column_below");
  EXPECT_EQ(sw[0].to, "GR D");
  EXPECT_EQ(sw[1].cue, "surface_end_right");
  for (const auto& e : supervisor.events()) EXPECT_NE(e.decision, "pass_column");
  EXPECT_LT(world.position().x(), 31.0);
}

// Over the deck (z = 22, straight below in the vertical scan), from (0, −1, 26.5) facing +y:
// TL moves to world −x (body +y), TR to +x (body −y). A parapet-like obstacle stands ahead
// (on the side the drone moves to) once the drone is past `parapet_at_x`; with `deck_from_x`
// the deck only begins there (towards +x). Returns where the drone was at each switch and at
// the end.
struct DeckFlight {
  std::vector<double> switch_x;
  Vec3 end = Vec3::Zero();
};

struct DeckScene {
  double parapet_at_x = -12.0;
  bool moving_plus_x = false;  // TR; else TL
  double deck_from_x = -1e9;
  // Between deck_from_x and this the fix comes and goes (every third scan invalid): the scans
  // flick between the deck's end and what lies past it.
  double flicker_to_x = -1e9;
};

DeckFlight flyOverTheDeck(Supervisor& supervisor, const DeckScene& deck, double max_s) {
  test::Scene scene;
  test::KinematicPlant plant(scene, {{0, -1.0, 26.5}, 0.5 * geometry::kPi, Vec3::Zero()});
  DeckFlight flight;
  int step = 0;
  for (double t = 0.0; t < max_s && !supervisor.finished() && !supervisor.aborted(); t += kDt) {
    const bool flicker_out = ++step % 3 == 0;
    msg::SensorFrame f;
    f.stamp_s = t;
    f.horizontal = test::emptyScan(t);
    f.vertical = test::emptyScan(t);
    f.horizontal_fresh = f.vertical_fresh = true;
    const double x = plant.state().position.x();
    const bool over_deck = x >= deck.deck_from_x;
    const bool past_parapet = deck.moving_plus_x ? x > deck.parapet_at_x : x < deck.parapet_at_x;
    const double ahead = deck.moving_plus_x ? -0.5 * geometry::kPi : 0.5 * geometry::kPi;
    for (std::size_t i = 0; i < f.vertical.ranges.size(); ++i) {
      const double down = test::bearing(f.vertical, i) + 0.5 * geometry::kPi;
      if (over_deck && std::abs(down) < geometry::degToRad(40.0)) {
        f.vertical.ranges[i] = static_cast<float>((plant.state().position.z() - 22.0) / std::cos(down));
      }
      const double off = geometry::wrapAngle(test::bearing(f.horizontal, i) - ahead);
      if (past_parapet && std::abs(off) < geometry::degToRad(10.0)) f.horizontal.ranges[i] = 3.5f;
    }
    perception::PerceptionResult r;
    r.fix = plant.fix(perception::SurfaceKind::kTop);
    if (!over_deck || (x < deck.flicker_to_x && flicker_out)) {
      r.fix = perception::SurfaceFix{};
      r.fix.kind = perception::SurfaceKind::kTop;
      r.fix.status = perception::FixStatus::kNoSurface;
    }
    plant.apply(supervisor.stepWith(f, r), kDt);
    if (supervisor.switches().size() > flight.switch_x.size()) {
      flight.switch_x.push_back(plant.state().position.x());
    }
  }
  flight.end = plant.state().position;
  return flight;
}

// A hop flown blind may end past the deck's end: the sweep creeps along its way until the deck
// is below (slab_search_m), instead of hovering until the acquisition times out.
// A TR sweep along +x that starts 2.5 m before the deck begins, a parapet ahead at 15 m.
planning::Plan deckSweepAlongPlusX() {
  planning::Plan plan;
  plan.legs.push_back(test::surfaceLeg("T", Routine::TR, {0, -1, 26.5}, {20, -1, 26.5}));
  return plan;
}
DeckScene deckBeginningAhead() {
  DeckScene deck;
  deck.moving_plus_x = true;
  deck.deck_from_x = 2.5;
  deck.parapet_at_x = 15.0;
  return deck;
}

TEST(Transitions, ADeckSweepStartingPastTheDecksEndFindsTheDeckAlongItsWay) {
  const planning::Plan plan = deckSweepAlongPlusX();
  Supervisor supervisor(plan, defaultSupervisorConfig(), perception::defaultPerceptionConfig());
  const DeckScene deck = deckBeginningAhead();
  const DeckFlight flight = flyOverTheDeck(supervisor, deck, 200.0);
  ASSERT_TRUE(supervisor.finished()) << toString(supervisor.state());
  EXPECT_EQ(supervisor.switches().back().cue, "obstacle_ahead");
  EXPECT_GT(flight.end.x(), 15.0);
  // Without the search it hovers off the deck: 6 m is the most it may creep.
  SupervisorConfig no_search = defaultSupervisorConfig();
  no_search.slab_search_m = 0.0;
  Supervisor stuck(plan, no_search, perception::defaultPerceptionConfig());
  (void)flyOverTheDeck(stuck, deck, 200.0);
  EXPECT_TRUE(stuck.aborted());
}

// Past the deck's end the fix comes and goes before it holds (the scans flick between the deck
// and an abutment's seat): the search creeps on through the valid but unsettled fixes. Creeping
// only while the fix is invalid, it would cover the flickering 3 m at a third of the speed and
// time out first.
TEST(Transitions, ADeckSearchGoesOnThroughAFixThatComesAndGoes) {
  const planning::Plan plan = deckSweepAlongPlusX();
  Supervisor supervisor(plan, defaultSupervisorConfig(), perception::defaultPerceptionConfig());
  DeckScene deck = deckBeginningAhead();
  deck.flicker_to_x = 5.5;
  const DeckFlight flight = flyOverTheDeck(supervisor, deck, 200.0);
  ASSERT_TRUE(supervisor.finished()) << toString(supervisor.state());
  EXPECT_EQ(supervisor.switches().back().cue, "obstacle_ahead");
  EXPECT_GT(flight.end.x(), 15.0);
}

// A long blind hop drifts out of the face's region of interest: the girder sweep creeps towards
// where the face should be (face_search_m), instead of hovering until the acquisition times out.
TEST(Transitions, AGirderSweepStartingBeyondTheFacesRegionCreepsTowardsItAndFollowsIt) {
  planning::Plan plan;
  plan.legs.push_back(test::surfaceLeg("B", Routine::GL, {10, -4.5, 17.5}, {25, -4.5, 17.5}));
  auto flyFrom14m = [&](const SupervisorConfig& config) {
    ScriptedWorld world({10.0, -14.0, 17.5});
    world.setFaceRange(12.0);
    Supervisor supervisor(plan, config, perception::defaultPerceptionConfig());
    double nearest = 1e9;
    for (double t = 0.0; t < 300.0 && !supervisor.finished() && !supervisor.aborted(); t += kDt) {
      world.apply(supervisor.stepWith(world.frame(t), world.perceive(supervisor.expectedSurface())),
                  kDt);
      nearest = std::min(nearest, -world.position().y());
    }
    return std::make_pair(supervisor.finished(), nearest);
  };
  const auto [finished, nearest] = flyFrom14m(defaultSupervisorConfig());
  EXPECT_TRUE(finished);
  EXPECT_GT(nearest, 4.0);  // it approached to the standoff, not into the face
  SupervisorConfig no_search = defaultSupervisorConfig();
  no_search.face_search_m = 0.0;
  EXPECT_FALSE(flyFrom14m(no_search).first);
}

// A hop that ended high beside the deck sees the deck straight below, not the web ahead:
// creeping on towards the web would fly the drone in over the deck. It holds instead.
TEST(Transitions, NoFaceSearchWhileStructureIsStraightBelow) {
  planning::Plan plan;
  plan.legs.push_back(test::surfaceLeg("B", Routine::GL, {10, -4.5, 17.5}, {25, -4.5, 17.5}));
  auto closestAfter60s = [&](double deck_below_m, double floor_m = 6.0) {
    ScriptedWorld world({10.0, -14.0, 17.5});
    world.setFaceRange(12.0);
    world.setDeckBelow(deck_below_m);
    SupervisorConfig config = defaultSupervisorConfig();
    config.face_search_floor_m = floor_m;
    Supervisor supervisor(plan, config, perception::defaultPerceptionConfig());
    for (double t = 0.0; t < 60.0 && !supervisor.aborted(); t += kDt) {
      world.apply(supervisor.stepWith(world.frame(t), world.perceive(supervisor.expectedSurface())),
                  kDt);
    }
    return -world.position().y();
  };
  EXPECT_GT(closestAfter60s(2.0), 13.5);  // held where the hop left it
  EXPECT_LT(closestAfter60s(8.0), 12.5);  // farther below than face_search_floor_m: searched
  EXPECT_LT(closestAfter60s(2.0, 0.0), 12.5);  // without the floor it would creep on
}

TEST(Transitions, DeckSweepEndsOnStructureAhead) {
  planning::Plan plan;
  plan.legs.push_back(test::surfaceLeg("T", Routine::TL, {0, -1, 26.5}, {-20, -1, 26.5}));
  Supervisor supervisor(plan, defaultSupervisorConfig(), perception::defaultPerceptionConfig());
  const DeckFlight flight = flyOverTheDeck(supervisor, DeckScene{}, 120.0);
  ASSERT_TRUE(supervisor.finished());
  EXPECT_EQ(supervisor.switches().back().cue, "obstacle_ahead");
  EXPECT_LT(flight.end.x(), -12.0);
  EXPECT_GT(flight.end.x(), -13.5);
  EXPECT_NEAR(flight.end.z(), 26.5, 0.1);
}

// A girder sweep the plan ends short of the face's end (clear of an abutment seat) ends where
// the horizontal scan sees that end as far ahead as the plan says, whatever dead reckoning says.
TEST(Transitions, AGirderSweepEndingShortOfTheFacesEndStopsWhereTheLidarSeesItThatFarAhead) {
  ScriptedWorld world({0.0, -4.5, 17.5});
  planning::Plan plan;
  // The web runs to x = 31 (scripted_world.hpp); the sweep stops 6 m short of it.
  auto leg = test::surfaceLeg("B", Routine::GR, {0, -4.5, 17.5}, {25, -4.5, 17.5});
  leg.surface_beyond_exit_m = 6.0;
  plan.legs.push_back(leg);
  SupervisorConfig config = defaultSupervisorConfig();
  Supervisor supervisor(plan, config, perception::defaultPerceptionConfig());
  fly(supervisor, world, 200.0);
  ASSERT_TRUE(supervisor.finished()) << toString(supervisor.state());
  ASSERT_EQ(supervisor.switches().size(), 1U);
  EXPECT_EQ(supervisor.switches()[0].cue, "surface_end_right");
  EXPECT_NEAR(world.position().x(), 25.0, 1.0);
}

// Over a deck that runs on across its piers, nothing the LiDARs see marks where one span's
// sweep becomes the next one's: the first ends at its planned length, and the run of sweeps
// counts as one for the end cue (the parapet here stands only 4 m into the 20 m second sweep).
TEST(Transitions, DeckSweepsThatContinueEachOtherSwitchAtThePlannedLengthAndEndOnTheCue) {
  planning::Plan plan;
  plan.legs.push_back(test::surfaceLeg("T1", Routine::TL, {0, -1, 26.5}, {-20, -1, 26.5}));
  plan.legs.push_back(test::surfaceLeg("T2", Routine::TL, {-20, -1, 26.5}, {-40, -1, 26.5}));
  Supervisor supervisor(plan, defaultSupervisorConfig(), perception::defaultPerceptionConfig());
  DeckScene deck;
  deck.parapet_at_x = -24.0;
  const DeckFlight flight = flyOverTheDeck(supervisor, deck, 200.0);
  ASSERT_TRUE(supervisor.finished()) << toString(supervisor.state());
  const auto& sw = supervisor.switches();
  ASSERT_EQ(sw.size(), 2U);
  EXPECT_EQ(sw[0].from + ">" + sw[0].to + ":" + sw[0].cue, "TL T1>TL T2:planned_length");
  EXPECT_NEAR(flight.switch_x[0], -20.0, 0.5);
  EXPECT_EQ(sw[1].cue, "obstacle_ahead");
  EXPECT_LT(flight.end.x(), -24.0);
  EXPECT_GT(flight.end.x(), -25.5);
}

// The camera looks where the routine's surface is: tilted to the web's middle on a girder
// (its edges seen in the vertical scan), straight up under the soffit and straight down over
// the deck, turned a quarter so that the frame's wide side spans the slab.
TEST(Gimbal, PointsAtTheWebsMiddleOnAGirderUpUnderTheSoffitDownOverTheDeck) {
  ScriptedWorld world({0.0, -4.5, 17.5});
  planning::Plan girder;
  girder.legs.push_back(test::surfaceLeg("B", Routine::GR, {0, -4.5, 17.5}, {30, -4.5, 17.5}));
  Supervisor supervisor(girder, defaultSupervisorConfig(), perception::defaultPerceptionConfig());
  fly(supervisor, world, 20.0);  // following, a few metres along
  ASSERT_EQ(supervisor.state(), State::kFollow);
  // The web spans z 16..20 (scripted_world.hpp), 4.5 m ahead: the frame's middle goes
  // halfway between the angles to its edges (it fits in the frame: one aim).
  const double z = world.position().z();
  EXPECT_NEAR(supervisor.gimbal().pitch_rad,
              0.5 * (std::atan2(20.0 - z, 4.5) + std::atan2(16.0 - z, 4.5)), 0.01);
  EXPECT_GT(supervisor.gimbal().pitch_rad, 0.05);  // at 2.5 m below the top: tilted up
  EXPECT_EQ(supervisor.gimbal().yaw_rad, 0.0);

  for (const auto& [routine, pitch] : {std::pair{Routine::BR, 0.5 * geometry::kPi},
                                       std::pair{Routine::TL, -0.5 * geometry::kPi}}) {
    planning::Plan slab;
    slab.legs.push_back(test::surfaceLeg("S", routine, {0, -1, 15.5}, {-20, -1, 15.5}));
    Supervisor s(slab, defaultSupervisorConfig(), perception::defaultPerceptionConfig());
    ScriptedWorld here({0.0, -1.0, 15.5});
    (void)s.stepWith(here.frame(0.0), here.perceive(s.expectedSurface()));
    EXPECT_NEAR(s.gimbal().pitch_rad, pitch, 1e-12);
    EXPECT_NEAR(s.gimbal().yaw_rad, 0.5 * geometry::kPi, 1e-12);
  }
}

TEST(EventLog, OneCsvRowPerDecisionWithQuotedReasons) {
  ScriptedWorld world({0.4, -5.0, 3.0});
  planning::Plan plan;
  plan.legs.push_back(test::surfaceLeg("A", Routine::CU, {0, -4.5, 3.0}, {0, -4.5, 16.0}));
  plan.legs.push_back(test::surfaceLeg("B", Routine::GR, {0, -4.5, 17.5}, {30, -4.5, 17.5}));
  Supervisor supervisor(plan, defaultSupervisorConfig(), perception::defaultPerceptionConfig());
  fly(supervisor, world, 200.0);
  std::ostringstream out;
  writeEventsCsv(out, supervisor.events());
  std::istringstream in(out.str());
  std::string line;
  int rows = 0;
  const auto columns = [](const std::string& text) {
    int n = 1;
    bool quoted = false;
    for (const char c : text) {
      if (c == '"') quoted = !quoted;
      if (c == ',' && !quoted) ++n;
    }
    return n;
  };
  std::getline(in, line);
  const int header_columns = columns(line);
  EXPECT_EQ(header_columns, 19);
  while (std::getline(in, line)) {
    EXPECT_EQ(columns(line), header_columns) << line;
    ++rows;
  }
  EXPECT_EQ(rows, static_cast<int>(supervisor.events().size()));
  EXPECT_GT(rows, 4);
}

}  // namespace
}  // namespace bi::autonomy
