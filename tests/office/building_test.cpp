// The fixed building of Section 6 and its shortest paths.
#include "exsched/problem/office/building.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>

#include "building_lookup.hpp"

namespace exsched::office {
namespace {

using testing::B;
using testing::site_named;

TEST(Building, SizesMatchThePaper) {
  EXPECT_EQ(B().doors().size(), 203u);  // Section 6.1: "a total of 203 doors"
  std::map<int, int> per_floor;
  for (const Door& d : B().doors()) ++per_floor[d.floor];
  EXPECT_EQ(per_floor, (std::map<int, int>{{7, 68}, {8, 68}, {9, 67}}));
  EXPECT_EQ(B().hallways().size(), 30u);  // 10 per floor
  int lobbies = 0, junctions = 0;
  for (std::size_t i = 0; i < B().sites().size(); ++i) {
    lobbies += B().kind(site_id(i)) == SiteKind::lobby;
    junctions += B().kind(site_id(i)) == SiteKind::junction;
  }
  EXPECT_EQ(lobbies, Building::kFloors * Building::kElevators);
  EXPECT_EQ(junctions, 18);
  EXPECT_EQ(B().sites().size(), 203u + 9u + 18u);
  EXPECT_EQ(B().travel()->spec.kind, TravelSpec::Kind::graph);
  EXPECT_EQ(B().sites()[idx(B().home())].name, "L8-E1");
}

TEST(Building, DoorsAndHallwaysAreConsistent) {
  std::size_t doors_in_hallways = 0;
  for (std::size_t h = 0; h < B().hallways().size(); ++h) {
    const Hallway& hw = B().hallways()[h];
    EXPECT_FALSE(hw.doors.empty()) << hw.name;
    EXPECT_GT(hw.length_m, 0.0);
    EXPECT_EQ(B().hallway_between(hw.a, hw.b), hallway_id(h));
    EXPECT_EQ(B().hallway_between(hw.b, hw.a), hallway_id(h));
    double prev = 0.0;
    for (DoorId d : hw.doors) {
      const Door& door = B().door(d);
      EXPECT_EQ(door.hallway, hallway_id(h));
      EXPECT_EQ(door.floor, hw.floor);
      EXPECT_GT(door.position_m, prev);
      EXPECT_LT(door.position_m, hw.length_m);
      EXPECT_EQ(B().door_at(door.site), d);
      prev = door.position_m;
    }
    doors_in_hallways += hw.doors.size();
  }
  EXPECT_EQ(doors_in_hallways, 203u);
  EXPECT_FALSE(B().door_at(B().home()).has_value());
}

TEST(Building, EverySiteReachableAndTravelSymmetric) {
  const std::size_t n = B().sites().size();
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = 0; b < n; ++b) {
      const Time t = B().travel_time(site_id(a), site_id(b));
      ASSERT_TRUE(std::isfinite(t)) << a << " -> " << b;
      EXPECT_NEAR(t, B().travel_time(site_id(b), site_id(a)), 1e-9);
    }
}

TEST(Building, DocumentedTimes) {
  // docs/office.md: 0.75 m/s = 45 m/min; elevator 0.5 min wait + 1 min per floor.
  EXPECT_DOUBLE_EQ(B().speed_m_per_min(), 45.0);
  EXPECT_NEAR(B().travel_time(site_named("J8-SW"), site_named("J8-NE")), 130.0 / 45.0, 1e-9);
  EXPECT_NEAR(B().travel_time(B().lobby(7, 0), B().lobby(8, 0)), 1.5, 1e-9);
  EXPECT_NEAR(B().travel_time(B().lobby(7, 2), B().lobby(9, 2)), 2.5, 1e-9);
  // Every hallway is the shortest way between its ends.
  for (std::size_t h = 0; h < B().hallways().size(); ++h) {
    const Hallway& hw = B().hallways()[h];
    EXPECT_NEAR(B().traversal_time(hallway_id(h)), B().travel_time(hw.a, hw.b), 1e-9) << hw.name;
  }
  // The farthest two places are a few minutes apart, well inside 30 minutes.
  Time diameter = 0;
  for (Time t : B().travel()->matrix.data()) diameter = std::max(diameter, t);
  EXPECT_GT(diameter, 5.0);
  EXPECT_LT(diameter, 10.0);
}

TEST(Building, SameBuildingEveryTime) {
  const Building other;
  EXPECT_EQ(other.sites(), B().sites());
  EXPECT_EQ(other.travel()->matrix, B().travel()->matrix);
  EXPECT_EQ(other.travel()->spec, B().travel()->spec);
}

TEST(Building, PathsAddUpToTravelTimes) {
  const std::size_t n = B().sites().size();
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = 0; b < n; ++b) {
      const auto steps = B().path(site_id(a), site_id(b));
      ASSERT_FALSE(steps.empty());
      EXPECT_EQ(steps.front().site, site_id(a));
      EXPECT_EQ(steps.front().offset, 0.0);
      EXPECT_EQ(steps.back().site, site_id(b));
      EXPECT_NEAR(steps.back().offset, B().travel_time(site_id(a), site_id(b)), 1e-9);
      for (std::size_t i = 1; i < steps.size(); ++i) {
        // Each hop is a shortest hop, and the offsets add those hops up.
        const Time hop = B().travel_time(steps[i - 1].site, steps[i].site);
        EXPECT_NEAR(steps[i].offset - steps[i - 1].offset, hop, 1e-9);
        EXPECT_GT(hop, 0.0);
      }
      // doors_on_path: exactly the door sites strictly inside the path.
      const auto doors = B().doors_on_path(site_id(a), site_id(b));
      std::size_t k = 0;
      for (std::size_t i = 1; i + 1 < steps.size(); ++i)
        if (auto d = B().door_at(steps[i].site)) {
          ASSERT_LT(k, doors.size());
          EXPECT_EQ(doors[k].door, *d);
          EXPECT_EQ(doors[k].offset, steps[i].offset);
          ++k;
        }
      EXPECT_EQ(k, doors.size());
    }
}

TEST(Building, WalkingAlongAHallwayPassesTheDoorsBetween) {
  // D7-01 and D7-11 are the two ends' doors of hallway 7:SW-S (11 doors, 45 m).
  const auto doors = B().doors_on_path(site_named("D7-01"), site_named("D7-11"));
  ASSERT_EQ(doors.size(), 9u);
  for (std::size_t i = 0; i < doors.size(); ++i) {
    char name[8];
    std::snprintf(name, sizeof name, "D7-%02zu", i + 2);
    EXPECT_EQ(B().door(doors[i].door).name, name);
    EXPECT_NEAR(doors[i].offset, (45.0 / 12.0) * static_cast<double>(i + 1) / 45.0, 1e-12);
  }
}

TEST(Building, TraversalDoorsBothDirections) {
  for (std::size_t h = 0; h < B().hallways().size(); ++h) {
    const Hallway& hw = B().hallways()[h];
    const Time dur = B().traversal_time(hallway_id(h));
    const auto fwd = B().traversal_doors(hallway_id(h), hw.a);
    const auto back = B().traversal_doors(hallway_id(h), hw.b);
    ASSERT_EQ(fwd.size(), hw.doors.size());
    ASSERT_EQ(back.size(), hw.doors.size());
    for (std::size_t i = 0; i < fwd.size(); ++i) {
      EXPECT_EQ(fwd[i].door, hw.doors[i]);
      EXPECT_GT(fwd[i].offset, 0.0);
      EXPECT_LT(fwd[i].offset, dur);
      EXPECT_EQ(back[i].door, fwd[fwd.size() - 1 - i].door);
      EXPECT_NEAR(back[i].offset, dur - fwd[fwd.size() - 1 - i].offset, 1e-12);
      // The traversal passes each door when the shortest path from its start does.
      EXPECT_NEAR(fwd[i].offset, B().travel_time(hw.a, B().door(fwd[i].door).site), 1e-9);
    }
  }
  EXPECT_THROW(B().traversal_doors(hallway_id(0), B().home()), InputError);
}

}  // namespace
}  // namespace exsched::office
